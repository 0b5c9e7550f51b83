// Checks of playback values that come from outside the studio's own edits:
// stored edits and records of the autosave, typed speeds. Apart from
// playfields.ts so that only the code that reads such values (the restore,
// the dope sheet's controls, both loaded on demand) carries it.
// Invariants: the rules are design.md 3.6's (start < end integers; a play
// range of integers with start <= from < to <= end; speed finite, non-zero).
// Cost: O(1).
import { LOOP_MODES } from '../../anim/clock';
import type { PlaybackFields } from './playfields';

/** The speeds the studio offers (the speed input accepts these magnitudes, either sign). */
export const SPEED_LIMITS: readonly [number, number] = [0.25, 4];

/** What is wrong with playback fields, or null (used for stored edits and typed values). */
export function playbackProblem(p: PlaybackFields): string | null {
  if (!p || !Number.isInteger(p.start) || !Number.isInteger(p.end) || p.start >= p.end) return 'start and end must be integers with start < end';
  if (!LOOP_MODES.includes(p.loop)) return `loop must be one of ${LOOP_MODES.join(', ')}`;
  if (!Number.isFinite(p.speed) || p.speed === 0) return 'speed must be a non-zero number';
  const r = p.playRange;
  if (r !== null) {
    if (!Array.isArray(r) || r.length !== 2 || !r.every(Number.isInteger)) return 'the play range must be two integers';
    if (!(p.start <= r[0] && r[0] < r[1] && r[1] <= p.end)) return `the play range must satisfy ${p.start} <= from < to <= ${p.end}`;
  }
  return null;
}
