// The two load paths give one result: loadText (main thread) and
// loadTextAsync through the parse worker's protocol (a stand-in Worker that
// runs the worker's own answer and structured-clones the reply, as
// postMessage does) install identical scenes and report identical lines for
// every bad file; a failed load leaves the session untouched; an overtaken
// load installs nothing.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { serializeScene } from '../../../src/scene';
import { answer } from '../../../src/ui/files/parsework';
import type { ParseRequest } from '../../../src/ui/files/parser';
import { SceneFiles } from '../../../src/ui/files/open';
import { SessionStore } from '../../../src/ui/session/store';
import { F, cases, textOf } from '../../scene/badfiles';
import { base } from '../../scene/fixtures';

/** Answers like parse.worker.ts: one reply per message, cloned across the boundary. */
class FakeWorker {
  static messages = 0;
  onmessage: ((e: { data: unknown }) => void) | null = null;
  onerror: ((e: unknown) => void) | null = null;
  postMessage(m: ParseRequest): void {
    FakeWorker.messages++;
    void answer(m).then((r) => {
      const data = structuredClone(r.reply, { transfer: r.transfer as ArrayBuffer[] });
      setTimeout(() => this.onmessage?.({ data }), 0);
    });
  }
  terminate(): void {}
}

const g = globalThis as { Worker?: unknown };
let saved: unknown;
beforeAll(() => {
  saved = g.Worker;
  g.Worker = FakeWorker;
});
afterAll(() => {
  g.Worker = saved;
});

const quiet = { error: () => {}, status: () => {} };
/** A store and its files; `viaWorker` sends every async load to the worker. */
const files = (viaWorker: boolean) => {
  const store = new SessionStore();
  return { store, files: new SceneFiles(store, quiet, viaWorker ? 0 : Number.POSITIVE_INFINITY) };
};

describe('sync and worker loads', () => {
  it('install the same scene (serialized byte for byte, keys read back literally)', async () => {
    const text = JSON.stringify(base());
    const a = files(false), b = files(true);
    const before = FakeWorker.messages;
    expect(await a.files.loadText(text, 'scenes/good.json')).toBeNull();
    expect(await b.files.loadTextAsync(text, 'scenes/good.json')).toBeNull();
    expect(FakeWorker.messages).toBe(before + 1);
    expect(b.store.source).toBe('scenes/good.json');
    expect(serializeScene(b.store.session!.scene)).toBe(serializeScene(a.store.session!.scene));
    const ta = a.store.session!.scene.objects.map((o) => o.timeline.keys());
    const tb = b.store.session!.scene.objects.map((o) => o.timeline.keys());
    expect(tb).toEqual(ta);
  });

  for (const c of cases) {
    it(`report the same lines: ${c.name}`, async () => {
      const text = textOf(c);
      const a = files(false), b = files(true);
      expect(await a.files.loadText(JSON.stringify(base()), 'first.json')).toBeNull();
      expect(await b.files.loadText(JSON.stringify(base()), 'first.json')).toBeNull();
      const kept = serializeScene(b.store.session!.scene);
      expect(await a.files.loadText(text, F)).toEqual(c.expect);
      expect(await b.files.loadTextAsync(text, F)).toEqual(c.expect);
      expect(b.store.source).toBe('first.json');
      expect(serializeScene(b.store.session!.scene)).toBe(kept);
    });
  }

  it('drops a load overtaken by a later one', async () => {
    const b = files(true);
    const one = { ...base(), name: 'One' }, two = { ...base(), name: 'Two' };
    const first = b.files.loadTextAsync(JSON.stringify(one), 'one.json');
    const second = b.files.loadTextAsync(JSON.stringify(two), 'two.json');
    expect(await first).toBeNull();
    expect(await second).toBeNull();
    expect(b.store.session!.scene.name).toBe('Two');
    // A main-thread load started after a worker one wins too.
    const late = b.files.loadTextAsync(JSON.stringify(one), 'one.json');
    const main = b.files.loadText(JSON.stringify(two), 'two.json');
    expect(await late).toBeNull();
    expect(await main).toBeNull();
    expect(b.store.session!.scene.name).toBe('Two');
    // Two main-thread loads: the first, overtaken while the validator's chunk came in, installs nothing.
    const installed: string[] = [];
    b.store.changed.subscribe(() => installed.push(b.store.session!.scene.name));
    const x = b.files.loadText(JSON.stringify(one), 'one.json');
    const y = b.files.loadText(JSON.stringify({ ...two, name: 'Three' }), 'three.json');
    expect(await x).toBeNull();
    expect(await y).toBeNull();
    expect(installed).toEqual(['Three']);
  });

  it('read a Blob (a chosen file) on the worker, and hand the autosave a Blob of the text either way', async () => {
    const text = JSON.stringify({ ...base(), name: 'Blobbed' });
    const loads: (string | Blob | undefined)[] = [];
    const b = files(true), a = files(false);
    b.store.changed.subscribe((c) => loads.push(c.text));
    const file = new Blob([text]);
    expect(await b.files.loadTextAsync(file, 'blobbed.json')).toBeNull();
    expect(b.store.session!.scene.name).toBe('Blobbed');
    expect(loads.at(-1)).toBe(file);
    expect(await b.files.loadTextAsync(text, 'again.json')).toBeNull();
    const made = loads.at(-1);
    expect(made).toBeInstanceOf(Blob);
    expect(await (made as Blob).text()).toBe(text);
    // A small Blob stays on the main-thread path, with its text as the base.
    a.store.changed.subscribe((c) => loads.push(c.text));
    expect(await a.files.loadTextAsync(file, 'small.json')).toBeNull();
    expect(loads.at(-1)).toBe(text);
  });

  it('report a Blob that cannot be read as a problem at the root, and keep the scene', async () => {
    const b = files(true);
    expect(await b.files.loadText(JSON.stringify(base()), 'first.json')).toBeNull();
    const broken = { size: 10, text: () => Promise.reject(new Error('the file was changed on disk')) } as unknown as Blob;
    expect(await b.files.loadTextAsync(broken, 'gone.json')).toEqual(['gone.json: (root): could not be read (the file was changed on disk)']);
    expect(b.store.source).toBe('first.json');
  });
});

/** A fetch answering every URL with `text` in chunks of `size` bytes (the stream errors after `failAfter` chunks when given). */
function serve(text: string, size: number, failAfter?: number): () => void {
  const bytes = new TextEncoder().encode(text);
  const g2 = globalThis as { fetch: typeof fetch };
  const was = g2.fetch;
  g2.fetch = (async () => {
    let at = 0, sent = 0;
    const body = new ReadableStream<Uint8Array>({
      pull(c) {
        if (failAfter !== undefined && sent++ >= failAfter) return c.error(new Error('the connection was reset'));
        if (at >= bytes.length) return c.close();
        c.enqueue(bytes.slice(at, (at += size)));
      },
    });
    return new Response(body, { headers: { 'content-type': 'application/json' } });
  }) as typeof fetch;
  return () => {
    g2.fetch = was;
  };
}

describe('URL loads (the body fetched as a Blob, read on the worker)', () => {
  it('install the scene a main-thread load gives, with the body as the autosave Blob', async () => {
    const text = JSON.stringify({ ...base(), name: 'Streamed' });
    const a = files(false), b = files(true);
    const loads: (string | Blob | undefined)[] = [];
    b.store.changed.subscribe((c) => loads.push(c.text));
    expect(await a.files.loadText(text, 'scenes/s.json')).toBeNull();
    const done = serve(text, 37);
    try {
      const before = FakeWorker.messages;
      expect(await b.files.loadUrl('scenes/s.json')).toBeNull();
      expect(FakeWorker.messages).toBe(before + 1);
    } finally {
      done();
    }
    expect(serializeScene(b.store.session!.scene)).toBe(serializeScene(a.store.session!.scene));
    expect(b.store.session!.scene.objects.map((o) => o.timeline.keys())).toEqual(a.store.session!.scene.objects.map((o) => o.timeline.keys()));
    expect(await (loads.at(-1) as Blob).text()).toBe(text);
  });

  for (const c of cases) {
    it(`report the same lines: ${c.name}`, async () => {
      const b = files(true);
      expect(await b.files.loadText(JSON.stringify(base()), 'first.json')).toBeNull();
      const done = serve(textOf(c), 23);
      try {
        expect(await b.files.loadUrl(`scenes/${F}`)).toEqual(c.expect);
      } finally {
        done();
      }
      expect(b.store.source).toBe('first.json');
    });
  }

  it('report a download that fails half way as a load failure naming the URL, and keep the scene', async () => {
    const b = files(true);
    expect(await b.files.loadText(JSON.stringify(base()), 'first.json')).toBeNull();
    const done = serve(JSON.stringify(base()), 50, 3);
    try {
      expect(await b.files.loadUrl('scenes/cut.json')).toEqual(['scenes/cut.json: could not load (the connection was reset)']);
    } finally {
      done();
    }
    expect(b.store.source).toBe('first.json');
  });
});
