// Pure key-set operations of the dope sheet (design.md 3.9): move and scale
// the selected keys in time, delete them, paste copied keys, and the edit
// that takes a set of timelines from one key list to another. Every function
// takes a snapshot (the keys at the press, per object) and returns new key
// lists, so a drag rebuilds from the snapshot on every pointer move and never
// sums small steps.
// Invariants: results are sorted by strictly increasing integer frame;
// collisions follow sorted-set semantics: a moved or pasted key replaces an
// unselected key at its landing frame (counted in `replaced`); two selected
// keys that round to one frame keep the one later in frame order; an object
// never ends with no key (delete keeps one and names the object in `kept`).
// Cost: O(k log k) per affected object (k its keys); no DOM.
import type { Ease } from '../../anim/ease';
import type { Change, KeySlot, KeyValue } from './edits';

/** One key as the operations see it. */
export interface KeyData {
  readonly frame: number;
  readonly matrix: ArrayLike<number>;
  readonly ease: Ease;
}

/** Keys per object index, each list sorted by frame. */
export type KeySnapshot = ReadonlyMap<number, readonly KeyData[]>;

/** Selected keys: per object index, the selected frames. */
export type KeySelection = ReadonlyMap<number, ReadonlySet<number>>;

/** What an operation produced. */
export interface KeyOpResult {
  /** New key lists of the objects that changed (sorted, never empty). */
  readonly keys: Map<number, KeyData[]>;
  /** The selection after the operation (the moved, scaled or pasted keys). */
  readonly selection: Map<number, Set<number>>;
  /** Unselected keys replaced by a key landing on their frame. */
  readonly replaced: number;
  /** Selected keys merged into another selected key (scale rounding onto one frame). */
  readonly merged: number;
  /** Objects that kept a key they were asked to lose (the last one), by index. */
  readonly kept: number[];
}

/** How many keys a selection holds. */
export function countSelected(sel: KeySelection): number {
  let n = 0;
  for (const frames of sel.values()) n += frames.size;
  return n;
}

/** A retiming of the selected keys: a move by whole frames, or a scale about a frame. */
export type RetimeOp = { readonly kind: 'move'; readonly delta: number } | { readonly kind: 'scale'; readonly pivot: number; readonly factor: number };

/**
 * Where a selected key at a frame lands under `op` (moveKeys, scaleKeys and
 * the drag preview, session/retimer.ts, share it). Throws RangeError for a
 * scale factor that is zero or not finite.
 */
export function landing(op: RetimeOp): (frame: number) => number {
  if (op.kind === 'move') {
    const d = Math.round(op.delta);
    return (f) => f + d;
  }
  const { pivot, factor } = op;
  if (!Number.isFinite(factor) || factor === 0) throw new RangeError(`a time scale is a non-zero number, got ${factor}`);
  return (f) => pivot + Math.round((f - pivot) * factor);
}

/** Moves every selected key by `delta` whole frames. */
export function moveKeys(snap: KeySnapshot, sel: KeySelection, delta: number): KeyOpResult {
  return retime(snap, sel, landing({ kind: 'move', delta }));
}

/**
 * Scales the selected keys in time about `pivot` by `factor` (non-zero,
 * negative mirrors): frame -> pivot + round((frame - pivot) * factor).
 */
export function scaleKeys(snap: KeySnapshot, sel: KeySelection, pivot: number, factor: number): KeyOpResult {
  return retime(snap, sel, landing({ kind: 'scale', pivot, factor }));
}

/** moveKeys or scaleKeys, as `op` says. */
export function retimeKeys(snap: KeySnapshot, sel: KeySelection, op: RetimeOp): KeyOpResult {
  return retime(snap, sel, landing(op));
}

/** Removes the selected keys; an object asked to lose every key keeps its first key. */
export function deleteKeys(snap: KeySnapshot, sel: KeySelection): KeyOpResult {
  const out = emptyResult();
  for (const [i, frames] of sel) {
    const keys = snap.get(i);
    if (!keys || frames.size === 0) continue;
    let left = keys.filter((k) => !frames.has(k.frame));
    if (left.length === 0) {
      left = [keys[0]];
      out.kept.push(i);
      out.selection.set(i, new Set([keys[0].frame]));
    }
    if (left.length !== keys.length) out.keys.set(i, left);
  }
  return out;
}

/** Keys to paste: per target object, frames relative to the paste frame. */
export type PasteSet = ReadonlyMap<number, readonly KeyData[]>;

/** Pastes `clip` at `frame` (each key at frame + its relative frame), replacing keys at those frames. */
export function pasteKeys(snap: KeySnapshot, clip: PasteSet, frame: number): KeyOpResult {
  const out = emptyResult();
  for (const [i, pasted] of clip) {
    const landing = new Map<number, KeyData>();
    for (const k of pasted) landing.set(frame + k.frame, { frame: frame + k.frame, matrix: k.matrix, ease: k.ease });
    const keys = snap.get(i) ?? [];
    const kept = keys.filter((k) => !landing.has(k.frame));
    out.keys.set(i, sortKeys([...kept, ...landing.values()]));
    out.selection.set(i, new Set(landing.keys()));
    (out as { replaced: number }).replaced += keys.length - kept.length;
  }
  return out;
}

/**
 * The 'keys' changes that take the snapshot's objects to `after` (one
 * KeySlot per frame whose key differs), for one undoable Edit.
 */
export function keyChanges(snap: KeySnapshot, after: ReadonlyMap<number, readonly KeyData[]>): Change[] {
  const changes: Change[] = [];
  for (const [i, next] of after) {
    const before = new Map((snap.get(i) ?? []).map((k) => [k.frame, k]));
    const now = new Map(next.map((k) => [k.frame, k]));
    const slots: KeySlot[] = [];
    for (const f of [...new Set([...before.keys(), ...now.keys()])].sort((a, b) => a - b)) {
      const b = before.get(f), a = now.get(f);
      if (b && a && sameKey(a, b)) continue;
      slots.push({ frame: f, before: b ? value(b) : null, after: a ? value(a) : null });
    }
    if (slots.length > 0) changes.push({ kind: 'keys', object: i, slots });
  }
  return changes;
}

/** A key as an edit stores it (a plain copy). */
export function value(k: KeyData): KeyValue {
  return { matrix: Array.from(k.matrix), ease: k.ease };
}

/**
 * Box selection: the keys of rows rowA..rowB (indices into `order`, the
 * objects in outliner order) whose frames lie in [frameA, frameB].
 * O(rows x log keys + keys picked).
 */
export function boxSelect(framesOf: (i: number) => readonly number[], order: readonly number[], rowA: number, rowB: number, frameA: number, frameB: number): Map<number, Set<number>> {
  const out = new Map<number, Set<number>>();
  for (let r = Math.max(0, rowA); r <= Math.min(order.length - 1, rowB); r++) {
    const i = order[r];
    const frames = framesOf(i);
    const picked = new Set<number>();
    for (let k = lowerBound(frames, frameA); k < frames.length && frames[k] <= frameB; k++) picked.add(frames[k]);
    if (picked.size > 0) out.set(i, picked);
  }
  return out;
}

/** First index with frames[k] >= f (binary search). */
export function lowerBound(frames: readonly number[], f: number): number {
  let lo = 0, hi = frames.length;
  while (lo < hi) {
    const mid = (lo + hi) >>> 1;
    if (frames[mid] < f) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

function retime(snap: KeySnapshot, sel: KeySelection, to: (frame: number) => number): KeyOpResult {
  const out = emptyResult();
  let replaced = 0, merged = 0;
  for (const [i, frames] of sel) {
    const keys = snap.get(i);
    if (!keys || frames.size === 0) continue;
    const moved = new Map<number, KeyData>();
    let present = 0;
    for (const k of keys) {
      if (!frames.has(k.frame)) continue;
      present++;
      const f = to(k.frame);
      if (moved.has(f)) merged++;
      moved.set(f, { frame: f, matrix: k.matrix, ease: k.ease });
    }
    const kept = keys.filter((k) => !frames.has(k.frame) && !moved.has(k.frame));
    replaced += keys.length - present - kept.length;
    out.keys.set(i, sortKeys([...kept, ...moved.values()]));
    out.selection.set(i, new Set(moved.keys()));
  }
  return { ...out, replaced, merged };
}

function emptyResult(): KeyOpResult {
  return { keys: new Map(), selection: new Map(), replaced: 0, merged: 0, kept: [] };
}

function sortKeys(keys: KeyData[]): KeyData[] {
  return keys.sort((a, b) => a.frame - b.frame);
}

function sameKey(a: KeyData, b: KeyData): boolean {
  if (a.ease !== b.ease && (typeof a.ease === 'string' || typeof b.ease === 'string' || JSON.stringify(a.ease) !== JSON.stringify(b.ease))) return false;
  for (let k = 0; k < 16; k++) if (a.matrix[k] !== b.matrix[k]) return false;
  return true;
}
