// Readers for the timing fields of scene file version 2 (design.md 3.6): a
// keyframe's `ease`, the timeline's `loop`, `speed` and `playRange`. Each
// reads one JSON value and returns it typed, or records one error at its
// path saying what is allowed, in the Checker's two shapes ("expected X, got
// Y", "unknown KIND "v"; expected one of ...") plus range messages.
// Invariants: a version 1 file may use none of these fields (the Checker
// reports them as needing version 2); readers never throw.
// Cost: O(1) per value.
import { CURVE_WHAT, EASE_WHAT, type Ease, type EaseCurve, curveRangeProblem, isEasePreset } from '../anim/ease';
import { LOOP_MODES, type LoopMode } from '../anim/clock';
import type { Checker } from './check';
import type { Json, PathStep } from './json';

/** Timeline fields that exist only in version 2. */
export const V2_TIMELINE_KEYS: readonly string[] = ['loop', 'speed', 'playRange'];
/** Keyframe fields that exist only in version 2. */
export const V2_KEYFRAME_KEYS: readonly string[] = ['ease'];

/** What a play range must be. */
export const PLAY_RANGE_WHAT = '[from, to]: two integer frames with start <= from < to <= end';
/** What a speed must be. */
export const SPEED_WHAT = 'a non-zero number (negative plays backwards)';

/** A keyframe's ease: a preset name or [x1, y1, x2, y2] in range; undefined (error recorded) otherwise. */
export function readEase(c: Checker, v: Json | undefined, path: readonly PathStep[]): Ease | undefined {
  if (typeof v === 'string') {
    if (isEasePreset(v)) return v;
    c.add(path, `unknown ease "${v}"; expected ${EASE_WHAT}`);
    return undefined;
  }
  if (!Array.isArray(v)) return c.expected(path, EASE_WHAT, v);
  const values = c.numbers(v, path, CURVE_WHAT, 4);
  if (!values) return undefined;
  const problem = curveRangeProblem(values);
  if (problem !== null) {
    c.add(path, problem);
    return undefined;
  }
  return Object.freeze([values[0], values[1], values[2], values[3]]) as EaseCurve;
}

/** The timeline's loop mode, or undefined. */
export function readLoop(c: Checker, v: Json | undefined, path: readonly PathStep[]): LoopMode | undefined {
  return c.choice(v, path, 'loop mode', LOOP_MODES);
}

/** The timeline's speed: a finite non-zero number, or undefined. */
export function readSpeed(c: Checker, v: Json | undefined, path: readonly PathStep[]): number | undefined {
  return c.number(v, path, SPEED_WHAT, (x) => x !== 0);
}

/**
 * The play range [from, to] (integers, start <= from < to <= end), or
 * undefined. `start` / `end` are undefined when they were themselves invalid
 * (then only the shape and from < to are checked).
 */
export function readPlayRange(
  c: Checker, v: Json | undefined, path: readonly PathStep[], start: number | undefined, end: number | undefined,
): [number, number] | undefined {
  const values = c.numbers(v, path, PLAY_RANGE_WHAT, 2);
  if (!values) return undefined;
  const bad = values.findIndex((x) => !Number.isInteger(x));
  if (bad >= 0) {
    c.add(path, `expected ${PLAY_RANGE_WHAT}, element ${bad} is ${values[bad]}, not an integer`);
    return undefined;
  }
  const [from, to] = values;
  if (!(from < to)) {
    c.add(path, `from (${from}) must be less than to (${to})`);
    return undefined;
  }
  if (start !== undefined && end !== undefined && (from < start || to > end)) {
    c.add(path, `the play range ${from}..${to} must lie within the timeline's start..end (${start}..${end})`);
    return undefined;
  }
  return [from, to];
}
