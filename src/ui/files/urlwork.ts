// The parse worker's job for a URL (the `?scene=` start scene, early.ts):
// the worker fetches the body itself and reads it as it arrives, so neither
// the download nor the parse waits for the page's main thread (a body the
// page fetches is handed to it in tasks of the page's main thread, which is
// busy building the studio). Each chunk is decoded and fed to a ScenePacker
// (scene/packscene.ts); the raw bytes are kept and handed back as one Blob,
// the autosave's base (posting a Blob shares it, nothing is copied on the page).
// Invariants: never throws; a failed request, an HTTP error, an HTML page or
// a body that breaks off half way comes back as loader.ts's one-line message
// (naming the URL as the page was given it); otherwise the reply is the one
// parsework.ts gives for the body's text (the fast path, else parseReply on
// the whole text), with its typed arrays in `transfer`.
// Cost: the download plus O(body) on the worker's thread; the body's bytes
// are held once (the Blob); a file the fast path gives up on is decoded
// again from the Blob and parsed by parseReply.
import { ScenePacker } from '../../scene/packscene';
import { parseReply } from '../../scene/reply';
import { fetchAs, loadFailure } from './loader';
import type { UrlReply, UrlRequest } from './parser';

/** The reply to a URL request, and the buffers to transfer. */
export async function answerUrl(req: UrlRequest): Promise<{ reply: UrlReply; transfer: Transferable[] }> {
  const { id, url, label, name } = req;
  const t0 = performance.now();
  const got = await fetchAs(url, label);
  if (!got.ok) return { reply: { id, ok: false, load: got.message }, transfer: [] };
  const packer = new ScenePacker();
  let base: Blob;
  try {
    base = new Blob((await readBody(got.response, packer)) as BlobPart[], { type: 'application/json' });
  } catch (err) {
    return { reply: { id, ok: false, load: loadFailure(label, err).message }, transfer: [] };
  }
  const t1 = performance.now();
  const fast = packer.finish(name);
  let r: ReturnType<typeof parseReply>;
  try {
    r = fast ? { reply: { ok: true, wire: fast.wire }, transfer: fast.transfer } : parseReply(await base.text(), name, false);
  } catch (err) {
    return { reply: { id, ok: false, errors: [{ path: '(root)', message: `could not be read (${err instanceof Error ? err.message : String(err)})` }] }, transfer: [] };
  }
  const timing = { readMs: t1 - t0, parseMs: performance.now() - t1 };
  if (!r.reply.ok) return { reply: { id, ...r.reply }, transfer: [] };
  return { reply: { id, ...r.reply, base, timing }, transfer: r.transfer };
}

/** Reads the body chunk by chunk, each decoded as Blob.text() would (a byte-order mark dropped, bad bytes as U+FFFD) and fed to the packer; the raw chunks. */
async function readBody(response: Response, packer: ScenePacker): Promise<Uint8Array[]> {
  const bytes: Uint8Array[] = [];
  const decoder = new TextDecoder();
  const reader = response.body?.getReader();
  for (;;) {
    const { done, value } = reader ? await reader.read() : { done: true, value: undefined };
    if (value) bytes.push(value);
    const s = done ? decoder.decode() : decoder.decode(value, { stream: true });
    if (s.length > 0) packer.push(s);
    if (done) return bytes;
  }
}
