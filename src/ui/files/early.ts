// The `?scene=` start scene from the page's first moment: main.ts calls
// openEarly before building the studio; the parse worker is started at once
// and fetches and parses the URL itself (urlwork.ts), so the download and
// the parse run while the page's main thread builds the studio, and the body
// never passes through the page (the autosave gets the worker's Blob).
// parser.ts parseEarly reads the reply and then keeps the worker for every
// later parse. Part of the first load: kept to a few lines.
// Invariants: never throws; `reply` resolves to null when the worker cannot
// start or breaks (then the page fetches and parses the URL itself, so the
// outcome never depends on the worker); the worker gets the URL resolved
// against the page, messages name it as given.
// Cost: one worker, one message.
import { baseName } from './loader';
import { startParseWorker } from './parseworker';
import type { EarlyReply, UrlReply, UrlRequest } from './parser';

/** The start scene's load under way on the worker. */
export interface EarlyOpen extends EarlyReply {
  /** The URL as given (`?scene=`). */
  readonly url: string;
}

/** Starts the worker on `url` (see the header). */
export function openEarly(url: string): EarlyOpen {
  const at = performance.now();
  let worker: Worker | null = null;
  const reply = new Promise<UrlReply | null>((done) => {
    try {
      worker = startParseWorker();
      worker.onmessage = (e: MessageEvent<UrlReply>) => done(e.data);
      worker.onerror = (e) => {
        e.preventDefault();
        done(null);
      };
      worker.postMessage({ id: 0, url: new URL(url, location.href).href, label: url, name: baseName(url) } satisfies UrlRequest);
    } catch {
      done(null);
    }
  });
  return { url, at, worker, reply };
}
