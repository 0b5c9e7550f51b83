// The scene parse worker: validates scene text off the page's main thread
// (parsework.ts: the text or Blob read, parseScene, every error with its
// path) and posts back either the errors or the scene packed for transfer
// (scene/wire.ts), so a 24 MB file never blocks the page. A URL request
// (early.ts) is fetched and parsed here (urlwork.ts). One message in, one
// message out, matched by `id`.
// Invariants: never throws to the page (an exception is reported as an error
// at the root); the posted key arrays are transferred, not copied.
// Cost: O(file size) per message, on the worker's thread.
import { answer } from './parsework';
import type { ParseRequest, UrlReply, UrlRequest } from './parser';
import { answerUrl } from './urlwork';

const port = self as unknown as { onmessage: ((e: MessageEvent<ParseRequest | UrlRequest>) => void) | null; postMessage(m: UrlReply, transfer?: Transferable[]): void };

port.onmessage = (e) => {
  const m = e.data;
  void ('url' in m ? answerUrl(m) : answer(m)).then((r) => port.postMessage(r.reply, r.transfer));
};
