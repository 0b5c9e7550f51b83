// The `?scene=` start scene fetched and parsed by the worker itself
// (early.ts -> urlwork.ts answerUrl -> parser.ts parseEarly ->
// open.ts loadEarly), run here without a worker: answerUrl against a fetch
// that serves the body in chunks, its reply structured-cloned as postMessage
// would. The installed scene, the autosave's base and every error line are
// what the page's own load gives; a failed load leaves the scene untouched;
// a worker that never answers makes the page load the URL itself.
import { afterEach, describe, expect, it } from 'vitest';
import { serializeScene } from '../../../src/scene';
import { parseReply } from '../../../src/scene/reply';
import type { EarlyReply, UrlReply } from '../../../src/ui/files/parser';
import { SceneFiles } from '../../../src/ui/files/open';
import { answerUrl } from '../../../src/ui/files/urlwork';
import { SessionStore } from '../../../src/ui/session/store';
import { F, cases, textOf } from '../../scene/badfiles';
import { base } from '../../scene/fixtures';

const g = globalThis as { fetch: typeof fetch };
const realFetch = g.fetch;
afterEach(() => {
  g.fetch = realFetch;
});

/** What the fake fetch was asked, in order. */
let asked: string[] = [];

/** Serves `body` for every URL in chunks of `size` bytes (breaking off after `failAfter` chunks when given); `init` sets status and type. */
function serve(body: string, size: number, init: { status?: number; statusText?: string; type?: string; failAfter?: number } = {}): void {
  const bytes = new TextEncoder().encode(body);
  asked = [];
  g.fetch = (async (url: string) => {
    asked.push(url);
    let at = 0, sent = 0;
    const stream = new ReadableStream<Uint8Array>({
      pull(c) {
        if (init.failAfter !== undefined && sent++ >= init.failAfter) return c.error(new Error('the connection was reset'));
        if (at >= bytes.length) return c.close();
        c.enqueue(bytes.slice(at, (at += size)));
      },
    });
    return new Response(stream, { status: init.status ?? 200, statusText: init.statusText ?? 'OK', headers: { 'content-type': init.type ?? 'application/json' } });
  }) as typeof fetch;
}

/** A fake worker that saw the URL request: the reply answerUrl gives, cloned across the boundary. */
class StandIn {
  onmessage: ((e: { data: unknown }) => void) | null = null;
  onerror: ((e: unknown) => void) | null = null;
  terminated = false;
  postMessage(): void {}
  terminate(): void {
    this.terminated = true;
  }
}

/** The EarlyReply main.ts would hold for `label` (resolved against a page at http://studio.test/app/). */
function early(label: string): EarlyReply & { worker: StandIn } {
  const url = new URL(label, 'http://studio.test/app/').href;
  const reply = answerUrl({ id: 0, url, label, name: label.slice(label.lastIndexOf('/') + 1) }).then((r) => structuredClone(r.reply, { transfer: r.transfer as ArrayBuffer[] }) as UrlReply);
  return { worker: new StandIn(), at: 0, reply } as unknown as EarlyReply & { worker: StandIn };
}

const quiet = { error: () => {}, status: () => {} };
function files() {
  const store = new SessionStore();
  const texts: (string | Blob | undefined)[] = [];
  store.changed.subscribe((c) => texts.push(c.text));
  return { store, files: new SceneFiles(store, quiet, 0), texts };
}

describe('answerUrl (the worker fetching a URL itself)', () => {
  it('fetches the absolute URL and replies what parseReply gives for the body, with the bytes as a Blob', async () => {
    const text = JSON.stringify({ ...base(), name: 'Fetched' });
    serve(text, 41);
    const r = await answerUrl({ id: 7, url: 'http://studio.test/app/scenes/f.json', label: 'scenes/f.json', name: 'f.json' });
    expect(asked).toEqual(['http://studio.test/app/scenes/f.json']);
    expect(r.reply.id).toBe(7);
    if (!r.reply.ok) throw new Error('not ok');
    const ref = parseReply(text, 'f.json');
    expect(r.reply.wire).toEqual(ref.reply.ok && ref.reply.wire);
    expect(r.transfer.length).toBe(ref.transfer.length);
    expect(r.reply.base).toBeInstanceOf(Blob);
    expect(await r.reply.base!.text()).toBe(text);
  });

  it('names the URL as given in an HTTP error, an HTML page and a body that breaks off', async () => {
    const ask = () => answerUrl({ id: 1, url: 'http://studio.test/app/scenes/x.json', label: 'scenes/x.json', name: 'x.json' }).then((r) => r.reply);
    serve('gone', 10, { status: 404, statusText: 'Not Found' });
    expect(await ask()).toEqual({ id: 1, ok: false, load: 'scenes/x.json: could not load (HTTP 404 Not Found)' });
    serve('<!doctype html><title>app</title>', 10, { type: 'text/html; charset=utf-8' });
    expect(await ask()).toEqual({ id: 1, ok: false, load: 'scenes/x.json: could not load (the server sent an HTML page, not a scene file; is the address right?)' });
    serve(JSON.stringify(base()), 30, { failAfter: 2 });
    expect(await ask()).toEqual({ id: 1, ok: false, load: 'scenes/x.json: could not load (the connection was reset)' });
  });

  it('parses again with parseScene what the fast path gives up on (a repeated key), with the same result', async () => {
    const text = JSON.stringify({ ...base(), name: 'First' }).replace('"name":"First"', '"name":"First","name":"Second"');
    serve(text, 17);
    const r = await answerUrl({ id: 2, url: 'http://studio.test/s.json', label: 's.json', name: 's.json' });
    const ref = parseReply(text, 's.json');
    expect(r.reply.ok).toBe(ref.reply.ok);
    if (r.reply.ok && ref.reply.ok) expect(r.reply.wire).toEqual(ref.reply.wire);
    else expect((r.reply as { errors: unknown }).errors).toEqual((ref.reply as { errors: unknown }).errors);
  });
});

describe('loadEarly (the start scene from the worker)', () => {
  it('installs the scene the main-thread load gives, with the body as the autosave Blob, and keeps the worker', async () => {
    const text = JSON.stringify({ ...base(), name: 'Early' });
    const a = files(), b = files();
    expect(await a.files.loadText(text, 'scenes/e.json')).toBeNull();
    serve(text, 64);
    const e = early('scenes/e.json');
    expect(await b.files.loadEarly('scenes/e.json', b.files.prepareEarly(e))).toBeNull();
    expect(b.store.source).toBe('scenes/e.json');
    expect(serializeScene(b.store.session!.scene)).toBe(serializeScene(a.store.session!.scene));
    expect(b.store.session!.scene.objects.map((o) => o.timeline.keys())).toEqual(a.store.session!.scene.objects.map((o) => o.timeline.keys()));
    const saved = b.texts.at(-1);
    expect(saved).toBeInstanceOf(Blob);
    expect(await (saved as Blob).text()).toBe(text);
    expect(e.worker.terminated).toBe(false);
    expect(e.worker.onmessage).not.toBeNull(); // adopted for later parses
  });

  for (const c of cases) {
    it(`reports the page's lines and keeps the scene: ${c.name}`, async () => {
      const b = files();
      expect(await b.files.loadText(JSON.stringify(base()), 'first.json')).toBeNull();
      const kept = serializeScene(b.store.session!.scene);
      serve(textOf(c), 29);
      expect(await b.files.loadEarly(`scenes/${F}`, b.files.prepareEarly(early(`scenes/${F}`)))).toEqual(c.expect);
      expect(b.store.source).toBe('first.json');
      expect(serializeScene(b.store.session!.scene)).toBe(kept);
    });
  }

  it('reports a failed download naming the URL and keeps the scene', async () => {
    const b = files();
    expect(await b.files.loadText(JSON.stringify(base()), 'first.json')).toBeNull();
    serve('nope', 10, { status: 404, statusText: 'Not Found' });
    expect(await b.files.loadEarly('scenes/nope.json', b.files.prepareEarly(early('scenes/nope.json')))).toEqual(['scenes/nope.json: could not load (HTTP 404 Not Found)']);
    expect(b.store.source).toBe('first.json');
  });

  it('loads the URL on the page when the worker could not answer', async () => {
    const text = JSON.stringify({ ...base(), name: 'Fallback' });
    serve(text, 50);
    const worker = new StandIn();
    const store = new SessionStore();
    const b = { store, files: new SceneFiles(store, quiet, Number.POSITIVE_INFINITY) }; // parsed here (the stand-in adopted above never answers)
    const none = { worker, at: 0, reply: Promise.resolve(null) } as unknown as EarlyReply;
    expect(await b.files.loadEarly('scenes/fb.json', b.files.prepareEarly(none))).toBeNull();
    expect(worker.terminated).toBe(true);
    expect(asked).toEqual(['scenes/fb.json']); // the page's own fetch, relative to the page
    expect(b.store.session!.scene.name).toBe('Fallback');
  });

  it('installs nothing when a later load overtook it', async () => {
    const b = files();
    serve(JSON.stringify({ ...base(), name: 'Slow' }), 50);
    const slow = b.files.loadEarly('scenes/slow.json', b.files.prepareEarly(early('scenes/slow.json')));
    const later = b.files.loadText(JSON.stringify({ ...base(), name: 'Later' }), 'later.json'); // the latest load from the call on
    expect(await slow).toBeNull();
    expect(await later).toBeNull();
    expect(b.store.session!.scene.name).toBe('Later');
  });
});
