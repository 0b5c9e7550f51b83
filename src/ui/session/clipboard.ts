// Copied keys as clipboard text (design.md 3.9): JSON that names each key's
// object, its frame relative to the earliest copied key, its matrix and ease,
// so keys travel between tabs and scenes through the system clipboard; the
// reader checks every field and names the first problem, so text that is
// not Inbetween keys changes nothing.
// Invariants: encode -> parse is lossless; parse never throws; a paste goes
// onto the objects of the same names, except that the keys of one object go
// onto the selected object when another one is selected.
// Cost: O(keys).
import { easeProblem, type Ease } from '../../anim/ease';
import type { KeyData, KeySelection, KeySnapshot, PasteSet } from './keyops';

/** The clipboard format's name. */
export const CLIP_FORMAT = 'inbetween-keys';

/** One copied key. */
export interface ClipKey {
  readonly object: string;
  readonly frame: number;
  readonly matrix: readonly number[];
  readonly ease: Ease;
}

/** Copied keys, frames relative to the earliest. */
export interface Clip {
  readonly keys: readonly ClipKey[];
}

/** The selected keys of `snap` as a Clip (names: object index -> name). */
export function copyKeys(snap: KeySnapshot, sel: KeySelection, nameOf: (i: number) => string): Clip {
  const picked: ClipKey[] = [];
  for (const [i, frames] of [...sel].sort((a, b) => a[0] - b[0])) {
    for (const k of snap.get(i) ?? []) {
      if (frames.has(k.frame)) picked.push({ object: nameOf(i), frame: k.frame, matrix: Array.from(k.matrix), ease: k.ease });
    }
  }
  const first = Math.min(...picked.map((k) => k.frame));
  return { keys: picked.map((k) => ({ ...k, frame: k.frame - first })) };
}

/** The clipboard text of a clip. */
export function clipText(clip: Clip): string {
  return JSON.stringify({ format: CLIP_FORMAT, version: 1, keys: clip.keys });
}

/** Reads clipboard text; a message naming the problem when it is not Inbetween keys. */
export function parseClip(text: string): { ok: true; clip: Clip } | { ok: false; message: string } {
  let v: unknown;
  try {
    v = JSON.parse(text);
  } catch {
    return { ok: false, message: 'The clipboard does not hold Inbetween keys (it is not JSON).' };
  }
  const o = v as { format?: unknown; version?: unknown; keys?: unknown };
  if (typeof o !== 'object' || o === null || o.format !== CLIP_FORMAT) {
    return { ok: false, message: `The clipboard does not hold Inbetween keys (no "format": "${CLIP_FORMAT}").` };
  }
  if (o.version !== 1) return { ok: false, message: `Clipboard keys: version: expected 1, got ${JSON.stringify(o.version)}` };
  if (!Array.isArray(o.keys) || o.keys.length === 0) return { ok: false, message: 'Clipboard keys: keys: expected a non-empty list' };
  const keys: ClipKey[] = [];
  for (let n = 0; n < o.keys.length; n++) {
    const problem = keyProblem(o.keys[n]);
    if (problem) return { ok: false, message: `Clipboard keys: keys[${n}].${problem}` };
    const k = o.keys[n] as ClipKey;
    keys.push({ object: k.object, frame: k.frame, matrix: k.matrix.slice(), ease: k.ease ?? 'linear' });
  }
  return { ok: true, clip: { keys } };
}

function keyProblem(k: unknown): string | null {
  const key = k as Partial<ClipKey>;
  if (typeof key !== 'object' || key === null) return 'object: expected a key';
  if (typeof key.object !== 'string') return 'object: expected an object name';
  if (!Number.isInteger(key.frame)) return `frame: expected an integer, got ${JSON.stringify(key.frame)}`;
  if (!Array.isArray(key.matrix) || key.matrix.length !== 16 || !key.matrix.every(Number.isFinite)) return 'matrix: expected 16 finite numbers';
  if (key.ease !== undefined) {
    const e = easeProblem(key.ease);
    if (e) return `ease: ${e}`;
  }
  return null;
}

/**
 * Where a clip's keys go: the objects of the same names, or the selected
 * object when the clip holds one object's keys and another is selected.
 * `skipped` lists names this scene does not have.
 */
export function pasteTargets(clip: Clip, indexOf: (name: string) => number, selected: number): { paste: PasteSet; skipped: string[] } {
  const names = [...new Set(clip.keys.map((k) => k.object))];
  const single = names.length === 1 && selected >= 0;
  const paste = new Map<number, KeyData[]>();
  const skipped: string[] = [];
  for (const name of names) {
    const i = single ? selected : indexOf(name);
    if (i < 0) {
      skipped.push(name);
      continue;
    }
    paste.set(i, clip.keys.filter((k) => k.object === name).map((k) => ({ frame: k.frame, matrix: k.matrix, ease: k.ease })));
  }
  return { paste, skipped };
}
