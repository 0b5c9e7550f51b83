// Parsing big scene texts without blocking the page: the text goes to a
// module worker (parse.worker.ts) that validates it with the same parseScene
// and sends the scene back packed in typed arrays (scene/wire.ts); the
// timelines are then rebuilt here in slices that yield to the event loop.
// The `?scene=` start scene is fetched by the worker itself, from the page's
// first moment (early.ts, urlwork.ts), and read here by parseEarly. Small
// texts, a legacy autosave and glTF / XML interchange never come here: they
// stay on the synchronous main-thread path (open.ts loadText).
// Invariants: the result is the same Scene (or the same errors) parseScene
// gives for the text; when no worker can run (no Worker, a worker that fails
// to start or crashes) the text is parsed here by parseScene, so the outcome
// never depends on the worker; nothing here touches the session; one worker
// serves every request (ids match replies).
// Cost: O(text) on the worker plus O(keys) here, in tasks of about TASK_MS.
import type { Scene, SceneError } from '../../scene';
import { parseScene } from '../../scene/load';
import { fromWire, type SceneWire } from '../../scene/wire';
import type { FetchFailure } from './loader';
import { startParseWorker } from './parseworker';

/** A message to the worker. */
export interface ParseRequest {
  readonly id: number;
  /** The scene text, or a Blob of it (a chosen File, a fetched body) that the worker reads. */
  readonly text: string | Blob;
  readonly name: string;
}

/** A message to the worker: fetch a URL and parse its body (early.ts, urlwork.ts). */
export interface UrlRequest {
  readonly id: number;
  /** The absolute URL to fetch (resolved against the page). */
  readonly url: string;
  /** The URL as the page was given it, for messages. */
  readonly label: string;
  /** The file name for parse errors. */
  readonly name: string;
}

/** The worker's answer to a UrlRequest: a parse reply, or the one-line message of a load that failed (loader.ts). */
export type UrlReply = ParseReply | { readonly id: number; readonly ok: false; readonly load: string };

/** A URL request posted to a worker of its own (early.ts EarlyOpen): the worker, when it was asked (page clock, ms), and its reply (null: no answer). */
export interface EarlyReply {
  readonly worker: Worker | null;
  readonly at: number;
  readonly reply: Promise<UrlReply | null>;
}

/** Where the worker's time went, ms on its own clock (for the open's performance measures). */
export interface WorkerTiming {
  readonly readMs: number;
  readonly parseMs: number;
}

/** The worker's answer. */
export type ParseReply =
  | { readonly id: number; readonly ok: true; readonly wire: SceneWire; readonly base?: Blob; readonly timing?: WorkerTiming }
  | { readonly id: number; readonly ok: false; readonly errors: SceneError[] };

/**
 * What a parse gives: the scene and its text for the autosave's base record
 * (a Blob unless the text was parsed here from a string), or every problem found.
 */
export type ParseOutcome = { ok: true; scene: Scene; base: string | Blob } | { ok: false; errors: SceneError[] };

/**
 * Objects rebuilt between two looks at the clock. An object's timeline adopts
 * views of the wire's arrays (the worker packed the keys), so a slice is
 * cheap; the page yields only
 * once TASK_MS have passed since the last yield (a time budget, not a fixed
 * count: 10,000 objects take a handful of tasks, not 100 round trips).
 */
const SLICE_OBJECTS = 250;
/** Main-thread time per task while rebuilding, ms (well under a 50 ms long task). */
const TASK_MS = 12;

let worker: Worker | null = null;
let nextId = 1;
const waiting = new Map<number, (reply: ParseReply | null) => void>();

/** Parses scene text like parseScene, on the worker when one can run (else here, synchronously). */
export async function parseSceneText(text: string | Blob, name: string): Promise<ParseOutcome> {
  const asked = performance.now();
  const reply = await ask(text, name);
  const answered = performance.now();
  if (reply?.ok && reply.timing) measure('scene-open: worker round trip (post, read, parse, transfer)', asked, answered, reply.timing);
  if (!reply) {
    const own = typeof text === 'string' ? text : await text.text();
    const r = parseScene(own, name);
    return r.ok ? { ...r, base: text } : r;
  }
  const out = await readReply(reply, yieldToPage, text);
  measure('scene-open: rebuild on the page (fromWire, in slices)', answered, performance.now());
  return out;
}

/**
 * The outcome of the start scene the worker fetched and parsed itself
 * (early.ts): the scene rebuilt in slices, its errors, the download's
 * failure message, or null when no worker answered (then the page loads
 * the URL itself). The early worker then serves every later parse.
 */
export async function parseEarly(early: EarlyReply): Promise<ParseOutcome | FetchFailure | null> {
  const reply = await early.reply;
  const answered = performance.now();
  if (!reply) {
    early.worker?.terminate();
    return null;
  }
  adopt(early.worker!);
  if (reply.ok && reply.timing) measure('scene-open: worker fetch from the first moment (read while downloading, parse, transfer)', early.at, answered, reply.timing);
  if (!reply.ok && 'load' in reply) return { ok: false, message: reply.load };
  const out = await readReply(reply as ParseReply, yieldToPage, '');
  measure('scene-open: rebuild on the page (fromWire, in slices)', answered, performance.now());
  return out;
}

/** A performance measure (visible in DevTools and to bench/scale.bench.ts); never throws. */
function measure(name: string, start: number, end: number, detail?: WorkerTiming): void {
  try {
    performance.measure(name, { start, end, detail });
  } catch {
    /* no User Timing Level 3 here */
  }
}

/** The outcome a reply to a request for `text` carries; the scene rebuilt in slices, awaiting `pause` between them. */
export async function readReply(reply: ParseReply, pause: () => Promise<void>, text: string | Blob): Promise<ParseOutcome> {
  if (!reply.ok) return { ok: false, errors: reply.errors };
  return { ok: true, scene: await fromWire(reply.wire, budgeted(pause), SLICE_OBJECTS), base: reply.base ?? text };
}

/** `pause`, but only once TASK_MS have passed since the last one (else at once). */
function budgeted(pause: () => Promise<void>): () => Promise<void> {
  let since = performance.now();
  return async () => {
    if (performance.now() - since < TASK_MS) return;
    await pause();
    since = performance.now();
  };
}

/**
 * Lets input, rendering and other tasks run between slices of work: a new
 * task through a MessageChannel (not a timer, so a page clock that fakes
 * timers cannot stall a load).
 */
export function yieldToPage(): Promise<void> {
  return new Promise((done) => {
    const channel = new MessageChannel();
    channel.port1.onmessage = () => {
      channel.port1.close();
      done();
    };
    channel.port2.postMessage(null);
  });
}

/** The worker's reply, or null when no worker could answer (or the request could not be posted, e.g. a stream where streams cannot be transferred). */
function ask(text: ParseRequest['text'], name: string, transfer: Transferable[] = []): Promise<ParseReply | null> {
  const w = getWorker();
  if (!w) return Promise.resolve(null);
  const id = nextId++;
  return new Promise((done) => {
    waiting.set(id, done);
    try {
      w.postMessage({ id, text, name } satisfies ParseRequest, transfer);
    } catch {
      waiting.delete(id);
      done(null);
    }
  });
}

function getWorker(): Worker | null {
  if (worker) return worker;
  if (typeof Worker === 'undefined') return null;
  try {
    adopt(startParseWorker());
  } catch {
    return null;
  }
  return worker;
}

/** Makes `w` the worker every request goes to (a second one is stopped). */
function adopt(w: Worker): void {
  if (worker) {
    if (worker !== w) w.terminate();
    return;
  }
  worker = w;
  worker.onmessage = (e: MessageEvent<ParseReply>) => {
    const done = waiting.get(e.data.id);
    waiting.delete(e.data.id);
    done?.(e.data);
  };
  worker.onerror = (e) => {
    e.preventDefault();
    drop();
  };
}

/** Forgets a broken worker; its pending requests are parsed on the main thread instead. */
function drop(): void {
  worker?.terminate();
  worker = null;
  for (const done of waiting.values()) done(null);
  waiting.clear();
}
