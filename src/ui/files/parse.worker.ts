// The scene parse worker: validates scene text off the page's main thread
// (parsework.ts: the text or Blob read, parseScene, every error with its
// path) and posts back either the errors or the scene packed for transfer
// (scene/wire.ts), so a 24 MB file never blocks the page. One message in,
// one message out, matched by `id`.
// Invariants: never throws to the page (an exception is reported as an error
// at the root); the posted key arrays are transferred, not copied.
// Cost: O(file size) per message, on the worker's thread.
import { answer } from './parsework';
import type { ParseReply, ParseRequest } from './parser';

const port = self as unknown as { onmessage: ((e: MessageEvent<ParseRequest>) => void) | null; postMessage(m: ParseReply, transfer?: Transferable[]): void };

port.onmessage = (e) => {
  void answer(e.data).then((r) => port.postMessage(r.reply, r.transfer));
};
