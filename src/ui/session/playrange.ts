// The play range's rules, shared by the timeline strip's handles
// (panels/timeline/rangedrag.ts) and the dope sheet's ruler and fields: moving
// one end, the stored form, the undo label and the one 'playback' edit that
// sets it (design.md 3.6, 3.9).
// Invariants: a dragged range is whole frames clamped to the scene's
// start..end with from < to; a range equal to start..end is stored as null
// (no play range); a commit that changes nothing records nothing.
// Cost: O(1).
import { setPlayback } from './edits';
import { readPlayback, type PlaybackFields } from './playfields';
import type { SessionStore } from './store';

/** Which end of the play range. */
export type RangeEnd = 'from' | 'to';

/**
 * The range after moving end `which` of `range` (the range at the press) to
 * the frame nearest `frame`, clamped to start..end and kept from < to.
 */
export function dragRangeEnd(bounds: Pick<PlaybackFields, 'start' | 'end'>, range: readonly [number, number], which: RangeEnd, frame: number): [number, number] {
  const f = Math.min(bounds.end, Math.max(bounds.start, Math.round(frame)));
  return which === 'from' ? [Math.min(f, range[1] - 1), range[1]] : [range[0], Math.max(f, range[0] + 1)];
}

/** A range as stored: null when it is the whole timeline. */
export function storedRange(bounds: Pick<PlaybackFields, 'start' | 'end'>, range: readonly [number, number]): readonly [number, number] | null {
  return range[0] === bounds.start && range[1] === bounds.end ? null : range;
}

/** The undo label of a play range edit. */
export function rangeLabel(range: readonly [number, number] | null): string {
  return range ? `play range ${range[0]}–${range[1]}` : 'play the whole timeline';
}

/** Sets the play range (null: the whole timeline) as one 'playback' edit; nothing when it is already so. */
export function commitPlayRange(store: SessionStore, range: readonly [number, number] | null): void {
  const s = store.session;
  if (!s) return;
  const before = readPlayback(s.scene);
  store.commit(setPlayback(s, before, { ...before, playRange: range }, rangeLabel(range)));
}
