// Setting the ease of keys as one undoable edit (design.md 3.6, 3.10): the
// graph editor's presets, typed curves and handle drags, and the dope sheet's
// selection, all become a 'keys' change per object whose slots keep each
// key's matrix and swap its ease.
// Invariants: only existing keys whose ease differs are touched; the edit is
// applied when built (as edits.ts's builders are) and null when nothing would
// change; an invalid ease throws RangeError before anything changes.
// Cost: O(targets · log keys) lookups plus one Timeline.set per changed key.
import { sameEase, toEase, type Ease } from '../../anim';
import { applyEdit, keyAt, type Change, type Edit, type Session } from './edits';

/** Which keys an edit reaches: object index -> key frames. */
export type KeyTargets = ReadonlyMap<number, ReadonlySet<number>>;

/** A short name of an ease for labels and messages: the preset, or the four numbers. */
export function easeName(e: Ease): string {
  return typeof e === 'string' ? e : `cubic-bezier(${e.map((v) => Math.round(v * 1000) / 1000).join(', ')})`;
}

/**
 * Sets `ease` on every key of `targets` that exists and has another ease, as
 * one edit (applied, made at the current frame); null when nothing changes.
 */
export function easeKeys(s: Session, targets: KeyTargets, ease: Ease): Edit | null {
  const e = toEase(ease);
  const { engine } = s;
  const changes: Change[] = [];
  let count = 0;
  let only = '';
  for (const object of [...targets.keys()].sort((a, b) => a - b)) {
    if (object < 0 || object >= engine.size) continue;
    const slots = [...targets.get(object)!].sort((a, b) => a - b).flatMap((frame) => {
      const before = keyAt(engine, object, frame);
      if (!before || sameEase(before.ease ?? 'linear', e)) return [];
      only = `${engine.nameOf(object)} at ${frame}`;
      return [{ frame, before, after: { matrix: before.matrix, ease: e } }];
    });
    count += slots.length;
    if (slots.length > 0) changes.push({ kind: 'keys', object, slots });
  }
  if (count === 0) return null;
  const edit: Edit = { label: `ease ${easeName(e)} on ${count === 1 ? only : `${count} keys`}`, frame: engine.frame, changes };
  applyEdit(s, edit, 'redo');
  return edit;
}

/** One object's keys as targets. */
export function targetKeys(object: number, frames: Iterable<number>): KeyTargets {
  return new Map([[object, new Set(frames)]]);
}
