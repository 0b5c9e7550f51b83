// The parse worker's whole job as a function (parse.worker.ts posts what it
// returns; tests call it directly): read the request's text (a string; a
// Blob such as the chosen File, decoded here so the page never holds the
// string; or a stream of a body still downloading, decoded and read object
// by object as it arrives, scene/packscene.ts ScenePacker), validate it
// (scene/reply.ts parseReply) and, for a string request, hand back the text
// as a Blob for the autosave's base record, so the page never copies or
// encodes megabytes of text in one task.
// Invariants: never throws (a Blob or stream that cannot be read is an error
// at the root); the reply is the one parseReply gives for the whole text
// (a stream the fast path gives up on is parsed again as text); the reply's
// typed arrays are in `transfer`.
// The reply carries the read and parse times (WorkerTiming) for the page's
// performance measures (for a stream, reading includes the objects' parse).
// Cost: O(text) on the worker's thread.
import { ScenePacker } from '../../scene/packscene';
import { parseReply } from '../../scene/reply';
import type { ParseReply, ParseRequest } from './parser';

/** The reply to one request, and the buffers to transfer. */
export async function answer(req: ParseRequest): Promise<{ reply: ParseReply; transfer: Transferable[] }> {
  const { id, text, name } = req;
  const t0 = performance.now();
  let r: ReturnType<typeof parseReply>;
  let t1: number;
  try {
    if (typeof text !== 'string' && 'getReader' in text) {
      const packer = new ScenePacker();
      const source = await readStream(text, packer);
      t1 = performance.now();
      const fast = packer.finish(name);
      r = fast ? { reply: { ok: true, wire: fast.wire }, transfer: fast.transfer } : parseReply(source, name, false);
    } else {
      const source = typeof text === 'string' ? text : await text.text();
      t1 = performance.now();
      r = parseReply(source, name);
    }
  } catch (err) {
    return { reply: { id, ok: false, errors: [{ path: '(root)', message: `could not be read (${err instanceof Error ? err.message : String(err)})` }] }, transfer: [] };
  }
  const timing = { readMs: t1 - t0, parseMs: performance.now() - t1 };
  if (!r.reply.ok) return { reply: { id, ...r.reply }, transfer: [] };
  const base = typeof text === 'string' ? new Blob([text], { type: 'application/json' }) : undefined;
  return { reply: { id, ...r.reply, base, timing }, transfer: r.transfer };
}

/** Decodes a UTF-8 stream (as Blob.text() would: a byte-order mark dropped, bad bytes as U+FFFD), feeding the packer; the whole text. */
async function readStream(stream: ReadableStream<Uint8Array>, packer: ScenePacker): Promise<string> {
  const decoder = new TextDecoder();
  const reader = stream.getReader();
  const pieces: string[] = [];
  for (;;) {
    const { done, value } = await reader.read();
    const s = done ? decoder.decode() : decoder.decode(value, { stream: true });
    if (s.length > 0) {
      pieces.push(s);
      packer.push(s);
    }
    if (done) return pieces.join('');
  }
}
