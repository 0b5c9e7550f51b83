// What the dope sheet does to the scene's keys, each as one undoable Edit
// through the store: commit a previewed drag, scale by a typed factor, ease,
// delete, paste clipboard keys; and the snapshot / preview helpers the
// gestures use. Messages for the status line come back as text.
// Invariants: every edit is built from a snapshot by session/keyops.ts and
// is one Edit with 'keys' changes (undo, autosave and reload see one step);
// a drag's preview (session/retimer.ts) is never recorded and its release
// records the edit over the keys it shows; pasted text that is not Inbetween keys changes nothing.
// Cost: O(k log k) per affected object.
import type { Change, Session } from '../../session/edits';
import { readPlayback } from '../../session/playfields';
import { keyEdit } from '../../session/edits';
import type { Ease } from '../../../anim';
import { countSelected, deleteKeys, keyChanges, pasteKeys, scaleKeys, type KeyOpResult, type KeySelection, type KeySnapshot } from '../../session/keyops';
import { easeKeys, easeName } from '../../session/eases';
import { clipText, copyKeys, parseClip, pasteTargets } from '../../session/clipboard';
import type { SessionStore } from '../../session/store';

/** The keys of the selected objects now. */
export function snapshotKeys(s: Session, sel: KeySelection): KeySnapshot {
  const snap = new Map<number, ReturnType<ReturnType<Session['engine']['timelineOf']>['keys']>>();
  for (const i of sel.keys()) if (i >= 0 && i < s.engine.size) snap.set(i, s.engine.timelineOf(i).keys());
  return snap;
}

/** Writes a result live (null: the snapshot back), one replaceKeys per object. */
export function previewKeys(s: Session, snap: KeySnapshot, result: KeyOpResult | null): void {
  for (const [i, keys] of snap) s.engine.timelineOf(i).replaceKeys(result?.keys.get(i) ?? keys);
}

/**
 * Records a result as one edit; returns the status message (with
 * replacements and refusals). `shown`: the timelines already hold the result
 * (a drag's live preview, bit-identical to writing it), so the edit is
 * recorded without writing the keys again; otherwise the snapshot is put
 * back and the edit applied.
 */
export function commitKeys(store: SessionStore, snap: KeySnapshot, result: KeyOpResult, label: string, shown = false): string {
  const s = store.session!;
  const changes = keyChanges(snap, result.keys);
  if (shown) store.commit(changes.length > 0 ? { label, frame: null, changes } : null);
  else {
    previewKeys(s, snap, null);
    store.commit(keyEdit(s, label, null, changes));
  }
  return describe(s, label, result);
}

/** Scales the selection by `factor` about the current frame. */
export function scaleSelection(store: SessionStore, sel: KeySelection, factor: number): { message: string; result: KeyOpResult | null } {
  const s = store.session!;
  const n = countSelected(sel);
  if (n === 0) return { message: 'Select keys in the dope sheet first (click, Shift+click, drag a box, Ctrl+A).', result: null };
  const pivot = Math.round(s.engine.frame);
  const snap = snapshotKeys(s, sel);
  const result = scaleKeys(snap, sel, pivot, factor);
  return { message: commitKeys(store, snap, result, `scale ${n} key${n === 1 ? '' : 's'} by ${factor}x about ${pivot}`), result };
}

/** Gives the selected keys one ease preset (one edit). */
export function easeSelection(store: SessionStore, sel: KeySelection, ease: Ease): { message: string; result: KeyOpResult | null } {
  const s = store.session!;
  const n = countSelected(sel);
  if (n === 0) return { message: 'Select keys in the dope sheet first (click, Shift+click, drag a box, Ctrl+A).', result: null };
  const edit = easeKeys(s, sel, ease); // session/eases.ts: applied, null when nothing changes
  store.commit(edit);
  return { message: edit ? `Ease ${n} key${n === 1 ? '' : 's'} ${easeName(ease)}.` : `The selected keys already ease ${easeName(ease)}.`, result: null };
}

/** Deletes the selected keys (each object keeps one). */
export function deleteSelection(store: SessionStore, sel: KeySelection): { message: string; result: KeyOpResult | null } {
  const s = store.session!;
  const n = countSelected(sel);
  if (n === 0) return { message: 'No keys selected.', result: null };
  const snap = snapshotKeys(s, sel);
  const result = deleteKeys(snap, sel);
  const removed = [...result.keys].reduce((sum, [i, keys]) => sum + snap.get(i)!.length - keys.length, 0);
  if (removed > 0) store.commit(keyEdit(s, `delete ${removed} key${removed === 1 ? '' : 's'}`, null, keyChanges(snap, result.keys)));
  const kept = result.kept.map((i) => s.engine.nameOf(i));
  const parts = removed > 0 ? [`Deleted ${removed} key${removed === 1 ? '' : 's'}.`] : [];
  if (kept.length > 0) parts.push(`${kept.join(', ')} kept ${kept.length === 1 ? 'its' : 'their'} last key: an object keeps at least one.`);
  return { message: parts.join(' '), result };
}

/** The clipboard text of the selected keys, or null when none are selected. */
export function copySelection(s: Session, sel: KeySelection): string | null {
  if (countSelected(sel) === 0) return null;
  return clipText(copyKeys(snapshotKeys(s, sel), sel, (i) => s.engine.nameOf(i)));
}

/** Pastes clipboard text at the current frame; an error message when it is not Inbetween keys. */
export function pasteText(store: SessionStore, text: string): { ok: boolean; message: string; result: KeyOpResult | null } {
  const s = store.session!;
  const parsed = parseClip(text);
  if (!parsed.ok) return { ok: false, message: parsed.message, result: null };
  const { paste, skipped } = pasteTargets(parsed.clip, (name) => s.engine.indexOf(name), store.selected);
  if (paste.size === 0) return { ok: false, message: `Nothing to paste onto: this scene has no ${skipped.join(', ')}.`, result: null };
  const frame = Math.round(s.engine.frame);
  const snap = snapshotKeys(s, new Map([...paste.keys()].map((i) => [i, new Set<number>()])));
  const result = pasteKeys(snap, paste, frame);
  const n = [...paste.values()].reduce((sum, keys) => sum + keys.length, 0);
  store.commit(keyEdit(s, `paste ${n} key${n === 1 ? '' : 's'} at ${frame}`, null, keyChanges(snap, result.keys)));
  const extra = skipped.length > 0 ? ` Skipped keys of ${skipped.join(', ')} (not in this scene).` : '';
  return { ok: true, message: describe(s, `paste ${n} key${n === 1 ? '' : 's'} at ${frame}`, result) + extra, result };
}

function describe(s: Session, label: string, r: KeyOpResult): string {
  const parts = [label[0].toUpperCase() + label.slice(1) + '.'];
  if (r.replaced > 0) parts.push(`Replaced ${r.replaced} key${r.replaced === 1 ? '' : 's'} at the landing frames.`);
  if (r.merged > 0) parts.push(`${r.merged} key${r.merged === 1 ? '' : 's'} merged (rounded onto one frame).`);
  void s;
  return parts.join(' ');
}

/**
 * Changes the fps keeping every key's time in seconds: one edit of the fps,
 * every object's keys (frames x newFps / oldFps, rounded) and the timeline's
 * range and play range scaled the same way.
 */
export function setFpsKeepingSeconds(store: SessionStore, fps: number): string | null {
  const s = store.session!;
  const old = s.scene.timeline.fps;
  if (old === fps) return null;
  const factor = fps / old;
  const all = new Map<number, Set<number>>();
  for (let i = 0; i < s.engine.size; i++) all.set(i, new Set(s.engine.timelineOf(i).frames()));
  const snap = snapshotKeys(s, all);
  const result = scaleKeys(snap, all, 0, factor);
  const before = readPlayback(s.scene);
  const at = (f: number) => Math.round(f * factor);
  const start = at(before.start), end = Math.max(at(before.end), start + 1);
  const r = before.playRange;
  const playRange: [number, number] | null = r ? [Math.max(start, at(r[0])), Math.min(end, Math.max(at(r[1]), at(r[0]) + 1))] : null;
  const after = { ...before, start, end, playRange: playRange && playRange[0] < playRange[1] ? playRange : null };
  const changes: Change[] = [{ kind: 'fps', before: old, after: fps }, ...keyChanges(snap, result.keys), { kind: 'playback', before, after }];
  store.commit(keyEdit(s, `${fps} fps, key times kept in seconds`, null, changes));
  return `${fps} fps: every key keeps its time in seconds (frames x ${Math.round(factor * 1000) / 1000}, rounded).`;
}
