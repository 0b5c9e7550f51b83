// The parse worker's whole job as a pure function (text -> the reply it
// posts), so the protocol is tested without a worker: the packed scene
// (packscene.ts, the fast path, when it can; else parseScene then toWire)
// or every problem parseScene finds.
// Invariants: never throws; the reply is the one parseScene + toWire would
// give, bit for bit but for the fast path's left-out tangents (packscene.ts:
// filled in by the timelines; it gives up rather than differ); a failed
// parse transfers nothing.
// Cost: O(text); a file the fast path gives up on is read twice.
import type { SceneError } from './check';
import { parseScene } from './load';
import { packScene } from './packscene';
import { type SceneWire, toWire } from './wire';

/**
 * What the parse worker posts for a text: the packed scene or the errors,
 * and the buffers to transfer. `fast`: false when the caller already tried
 * the fast path on this text (a stream read by a ScenePacker).
 */
export function parseReply(text: string, name: string, fast = true): {
  reply: { ok: true; wire: SceneWire } | { ok: false; errors: SceneError[] };
  transfer: ArrayBuffer[];
} {
  try {
    const packed = fast ? packScene(text, name) : null;
    if (packed) return { reply: { ok: true, wire: packed.wire }, transfer: packed.transfer };
    const r = parseScene(text, name);
    if (!r.ok) return { reply: { ok: false, errors: r.errors }, transfer: [] };
    const { wire, transfer } = toWire(r.scene);
    return { reply: { ok: true, wire }, transfer };
  } catch (err) {
    return { reply: { ok: false, errors: [{ path: '(root)', message: `could not be read (${err instanceof Error ? err.message : String(err)})` }] }, transfer: [] };
  }
}
