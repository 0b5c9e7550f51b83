// The scene's playback fields (design.md 3.6 / 3.9) as one value the studio
// edits: the timeline's start and end, the play range, the loop mode and the
// speed. They are read from and written to the scene's timeline (the version
// 2 fields `loop`, `speed`, `playRange`; absent means the defaults) and the
// engine's range, so an edit, its undo and the autosave see one record.
// Invariants: start < end (integers); a play range is [from, to] integers
// with start <= from < to <= end, or null; speed is finite and non-zero;
// loop is one of LOOP_MODES (playcheck.ts checks values from outside); `writePlayback` leaves the default fields
// absent, so a scene that never used them still saves as version 1.
// Cost: O(1).
import type { Engine } from '../../anim';
import { LOOP_MODES, type LoopMode, type PlaySpec, playBounds as bounds, playSpec } from '../../anim/clock';
import type { Scene } from '../../scene';

export { LOOP_MODES, type LoopMode };

/** The playback fields of a scene. */
export interface PlaybackFields {
  readonly start: number;
  readonly end: number;
  readonly loop: LoopMode;
  readonly speed: number;
  readonly playRange: readonly [number, number] | null;
}

/** The scene's playback fields, defaults filled in. */
export function readPlayback(scene: Scene): PlaybackFields {
  const t = scene.timeline;
  const r = t.playRange;
  return { start: t.start, end: t.end, loop: t.loop ?? 'loop', speed: t.speed ?? 1, playRange: r ? [r[0], r[1]] : null };
}

/** Writes playback fields to the scene's timeline (defaults left absent) and the engine's range. */
export function writePlayback(scene: Scene, engine: Engine, p: PlaybackFields): void {
  writeSceneTiming(scene, p);
  engine.setRange(p.start, p.end);
}

/** Writes playback fields to the scene's timeline only (before an engine exists). */
export function writeSceneTiming(scene: Scene, p: PlaybackFields): void {
  const t = scene.timeline;
  t.start = p.start;
  t.end = p.end;
  if (p.loop === 'loop') delete t.loop;
  else t.loop = p.loop;
  if (p.speed === 1) delete t.speed;
  else t.speed = p.speed;
  if (p.playRange) t.playRange = [p.playRange[0], p.playRange[1]];
  else delete t.playRange;
}

/** Whether two playback values are the same. */
export function samePlayback(a: PlaybackFields, b: PlaybackFields): boolean {
  return a.start === b.start && a.end === b.end && a.loop === b.loop && a.speed === b.speed
    && (a.playRange === b.playRange || (a.playRange !== null && b.playRange !== null && a.playRange[0] === b.playRange[0] && a.playRange[1] === b.playRange[1]));
}

/** The frames playback, `[` / `]` and Home / End use: the play range, else start..end (anim/clock.ts). */
export function playBounds(p: PlaybackFields): [number, number] {
  return bounds(p);
}

/** The sequencer's spec (anim/clock.ts) for these fields at `fps`. */
export function toPlaySpec(p: PlaybackFields, fps: number): PlaySpec {
  return playSpec({ ...p, fps });
}
