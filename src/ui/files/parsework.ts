// The parse worker's whole job as a function (parse.worker.ts posts what it
// returns; tests call it directly): read the request's text (a string; a
// Blob such as the chosen File, decoded here so the page never holds the
// string), validate it (scene/reply.ts parseReply) and, for a string
// request, hand back the text as a Blob for the autosave's base record, so
// the page never copies or encodes megabytes of text in one task. (A URL the
// worker fetches itself is urlwork.ts's job.)
// Invariants: never throws (a Blob that cannot be read is an error at the
// root); the reply is the one parseReply gives for the whole text; the
// reply's typed arrays are in `transfer`.
// The reply carries the read and parse times (WorkerTiming) for the page's
// performance measures.
// Cost: O(text) on the worker's thread.
import { parseReply } from '../../scene/reply';
import type { ParseReply, ParseRequest } from './parser';

/** The reply to one request, and the buffers to transfer. */
export async function answer(req: ParseRequest): Promise<{ reply: ParseReply; transfer: Transferable[] }> {
  const { id, text, name } = req;
  const t0 = performance.now();
  let r: ReturnType<typeof parseReply>;
  let t1: number;
  try {
    const source = typeof text === 'string' ? text : await text.text();
    t1 = performance.now();
    r = parseReply(source, name);
  } catch (err) {
    return { reply: { id, ok: false, errors: [{ path: '(root)', message: `could not be read (${err instanceof Error ? err.message : String(err)})` }] }, transfer: [] };
  }
  const timing = { readMs: t1 - t0, parseMs: performance.now() - t1 };
  if (!r.reply.ok) return { reply: { id, ...r.reply }, transfer: [] };
  const base = typeof text === 'string' ? new Blob([text], { type: 'application/json' }) : undefined;
  return { reply: { id, ...r.reply, base, timing }, transfer: r.transfer };
}
