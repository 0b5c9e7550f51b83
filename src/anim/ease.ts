// Per-key easing (design.md 3.6): the values a key's `ease` may take, their
// checks, and what they mean as a timing curve. An ease shapes the segment
// that LEAVES its key: `linear` (the default) keeps u = (f - f0)/(f1 - f0);
// `hold` keeps the key's own matrix until the next key; the CSS presets and
// custom [x1, y1, x2, y2] curves (x in [0, 1], y in [-1, 2]) map u through
// cubic-bezier (math/bezier.ts). The spatial path of each mode is unchanged.
// Invariants: an Ease held by a Timeline is a string preset or a frozen
// 4-tuple of finite numbers in range (toEase copies and freezes).
// Packed eases (packEases): per key a marker (linear, hold) or the bezier's
// prepared curve (math/bezier.ts: coefficients, guess table, certified
// intervals), one shared array per distinct curve, so that evaluation is a
// table lookup and one Newton step in a few cache-hot arrays.
// Comparing eases and the eased parameter for drawing live in easeshape.ts
// (so the studio's first load, which needs neither, leaves them out).
// Cost: checks O(1); packing O(keys) plus 65 solves per curve not seen before.
import { BEZIER_PREPARED, bezierPrepare } from '../math';

/** The named eases. */
export type EasePreset = 'linear' | 'hold' | 'ease' | 'ease-in' | 'ease-out' | 'ease-in-out';
/** A custom cubic-bezier timing curve [x1, y1, x2, y2]. */
export type EaseCurve = readonly [number, number, number, number];
/** A key's ease: a preset name or a custom curve. */
export type Ease = EasePreset | EaseCurve;

/** Every preset, in the order the studio lists them (design.md 3.10). */
export const EASE_PRESETS: readonly EasePreset[] = ['linear', 'ease', 'ease-in', 'ease-out', 'ease-in-out', 'hold'];

/** The ease of a key that names none (version 1 behaviour). */
export const DEFAULT_EASE: Ease = 'linear';

/** The CSS presets' control points (CSS Easing Functions Level 1). */
export const CSS_EASES: Readonly<Record<'ease' | 'ease-in' | 'ease-out' | 'ease-in-out', EaseCurve>> = Object.freeze({
  'ease': Object.freeze([0.25, 0.1, 0.25, 1] as const),
  'ease-in': Object.freeze([0.42, 0, 1, 1] as const),
  'ease-out': Object.freeze([0, 0, 0.58, 1] as const),
  'ease-in-out': Object.freeze([0.42, 0, 0.58, 1] as const),
});

/** Allowed ranges of a curve's x1, x2 and y1, y2. */
export const EASE_X_RANGE: readonly [number, number] = [0, 1];
export const EASE_Y_RANGE: readonly [number, number] = [-1, 2];

/** What an ease may be, in words (for error messages). */
export const EASE_WHAT = `one of ${EASE_PRESETS.join(', ')}, or [x1, y1, x2, y2]`;
/** What a custom curve must be, in words. */
export const CURVE_WHAT = '[x1, y1, x2, y2] with x1, x2 in [0, 1] and y1, y2 in [-1, 2]';

const CURVE_NAMES = ['x1', 'y1', 'x2', 'y2'];

/**
 * Packed eases (packEases): one entry per key, LINEAR_CURVE, HOLD_CURVE (two
 * empty markers, told apart by identity) or the bezier's prepared curve
 * (math/bezier.ts bezierPrepare), shared by every key with the same curve.
 */
export const LINEAR_CURVE = new Float64Array(0);
export const HOLD_CURVE = new Float64Array(0);

/** Prepared curves of the CSS presets, made on first use and kept. */
const presetCurves = new Map<string, Float64Array>();
/** Prepared custom curves by their four numbers, at most CUSTOM_MEMO, oldest dropped first. */
const customCurves = new Map<string, Float64Array>();
const CUSTOM_MEMO = 256;

/**
 * The prepared curve of a bezier ease (shared: only the solver writes it, each
 * interval's flag on first use). Keys with the
 * same curve share one array, so playback of many eased keys touches a few
 * hot arrays, not one table per key. Custom curves are remembered up to
 * CUSTOM_MEMO at a time (timelines keep theirs alive; the memo only saves
 * preparing one again).
 */
export function preparedCurve(e: EasePreset | EaseCurve): Float64Array {
  const preset = typeof e === 'string';
  const c = preset ? CSS_EASES[e as keyof typeof CSS_EASES] : e;
  if (!c) throw new RangeError(`no curve for the ease ${String(e)}`);
  const memo = preset ? presetCurves : customCurves;
  const name = preset ? e : `${c[0]},${c[1]},${c[2]},${c[3]}`;
  let curve = memo.get(name);
  if (curve) return curve;
  curve = bezierPrepare(new Float64Array(BEZIER_PREPARED), 0, c[0], c[1], c[2], c[3]);
  if (!preset && customCurves.size >= CUSTOM_MEMO) customCurves.delete(customCurves.keys().next().value as string);
  memo.set(name, curve);
  return curve;
}

/**
 * Packs one entry per key into `out` (its length set to the keys') and
 * returns it: LINEAR_CURVE, HOLD_CURVE or the key's prepared curve.
 */
export function packEases(out: Float64Array[], eases: readonly Ease[]): Float64Array[] {
  const n = eases.length;
  out.length = n;
  for (let k = 0; k < n; k++) {
    const e = eases[k];
    out[k] = e === 'linear' ? LINEAR_CURVE : e === 'hold' ? HOLD_CURVE : preparedCurve(e);
  }
  return out;
}

/** Whether `v` is a preset name. */
export function isEasePreset(v: unknown): v is EasePreset {
  return typeof v === 'string' && (EASE_PRESETS as readonly string[]).includes(v);
}

/**
 * What is wrong with `v` as an ease, in words (no path), or null when it is
 * one. Covers strings and arrays; other values get "expected ..., got a TYPE".
 */
export function easeProblem(v: unknown): string | null {
  if (typeof v === 'string') return isEasePreset(v) ? null : `unknown ease "${v}"; expected ${EASE_WHAT}`;
  if (!Array.isArray(v)) return `expected ${EASE_WHAT}, got ${v === null ? 'null' : typeof v}`;
  if (v.length !== 4) return `expected ${CURVE_WHAT}, got ${v.length} numbers`;
  for (let i = 0; i < 4; i++) {
    const x = v[i];
    if (typeof x !== 'number' || !Number.isFinite(x)) return `expected ${CURVE_WHAT}, element ${i} is not a finite number`;
  }
  return curveRangeProblem(v as number[]);
}

/** The first coordinate of four finite numbers outside its range, in words, or null. */
export function curveRangeProblem(v: readonly number[]): string | null {
  for (let i = 0; i < 4; i++) {
    const [lo, hi] = i % 2 === 0 ? EASE_X_RANGE : EASE_Y_RANGE;
    if (!(v[i] >= lo && v[i] <= hi)) return `${CURVE_NAMES[i]} (element ${i}) must be between ${lo} and ${hi}, got ${v[i]}`;
  }
  return null;
}

/** Whether `v` is a valid ease. */
export function isEase(v: unknown): v is Ease {
  return easeProblem(v) === null;
}

/** A valid ease as a Timeline keeps it (curves copied and frozen); throws RangeError for an invalid one. */
export function toEase(v: Ease): Ease {
  const problem = easeProblem(v);
  if (problem !== null) throw new RangeError(`bad ease: ${problem}`);
  return typeof v === 'string' ? v : (Object.freeze([v[0], v[1], v[2], v[3]]) as EaseCurve);
}

/** The control points of a bezier ease (a CSS preset or a curve), or null for linear and hold. */
export function easeCurve(e: Ease): EaseCurve | null {
  if (typeof e !== 'string') return e;
  return e === 'linear' || e === 'hold' ? null : CSS_EASES[e];
}
