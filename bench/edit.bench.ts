// Edit benchmark: what one edit costs the main thread on scenes of 5,000 and
// 50,000 keys (50 and 500 objects x 100 keys), autosave included. Each edit
// goes through the studio's own path: SessionStore.commit (or undo / redo),
// which applies the edit and tells its listeners, then engine.update() (which
// re-packs the edited timeline), then the Autosaver's write of what the edit
// touched to the real IndexedDB adapter (src/ui/storage/idb.ts) running on
// fake-indexeddb, whose structured clone and bookkeeping all run on this one
// thread (in a browser part of that work leaves the main thread, so this is
// an upper bound). Time is the process's CPU time (user + system), not the
// wall clock, so a busy machine that deschedules the benchmark does not count
// against the edit; V8's GC threads do count. Reported: p50 / p95 / max ms per
// edit kind and overall.
import 'fake-indexeddb/auto';
import { parseScene } from '../src/scene';
import { Autosaver } from '../src/ui/session/autosave';
import { keyPose, poseObject, removeKey, setObjectMode, setSceneMode } from '../src/ui/session/edits';
import { SessionStore } from '../src/ui/session/store';
import { IdbAutosaveStore } from '../src/ui/storage/idb';
import type { BenchReport } from './report';

const KEYS_PER_OBJECT = 100;
const ROUNDS = 60;

function sceneText(objects: number): string {
  const objs = [];
  for (let i = 0; i < objects; i++) {
    const keyframes = [];
    for (let k = 0; k < KEYS_PER_OBJECT; k++) {
      const a = (k * 7.3 + i) * (Math.PI / 180), c = Math.cos(a), s = Math.sin(a);
      keyframes.push({ frame: 2 * k, matrix: [c, 0, -s, 0, 0, 1, 0, 0, s, 0, c, 0, i % 20, 0.5, -(k % 9) * 0.37, 1] });
    }
    objs.push({ name: `Cube ${i}`, parent: i % 10 === 0 ? null : `Cube ${i - (i % 10)}`, mesh: 'Cube', matrix: keyframes[0].matrix, keyframes });
  }
  return JSON.stringify({
    format: 'inbetween-scene', version: 1, name: `Bench ${objects}`,
    timeline: { fps: 24, start: 0, end: 2 * KEYS_PER_OBJECT, interpolation: 'polar-slerp' }, objects: objs,
  });
}

function percentile(sorted: number[], p: number): number {
  return sorted[Math.min(sorted.length - 1, Math.floor(p * sorted.length))];
}

async function measure(objects: number): Promise<{ rows: Record<string, string | number>[]; all: number[] }> {
  const text = sceneText(objects);
  const parsed = parseScene(text, 'bench.json');
  if (!parsed.ok) throw new Error('bench scene is invalid');
  const store = new SessionStore();
  const saver = new Autosaver(new IdbAutosaveStore(indexedDB, `bench-${objects}-${Date.now()}`), 'bench', store, { delayMs: 1e9 });
  const session = store.install(parsed.scene, 'bench.json', { text });
  await saver.flush(); // the base text, once
  const { engine } = session;
  const times = new Map<string, number[]>();
  const time = async (kind: string, edit: () => void) => {
    const t0 = process.cpuUsage();
    edit();
    engine.update();
    await saver.flush();
    const used = process.cpuUsage(t0);
    const dt = (used.user + used.system) / 1000;
    times.set(kind, [...(times.get(kind) ?? []), dt]);
  };
  for (let r = 0; r < ROUNDS; r++) {
    const i = (r * 37) % objects;
    engine.setFrame(2 * (r % KEYS_PER_OBJECT) + 1);
    engine.update();
    await time('key', () => store.commit(keyPose(session, i)));
    await time('unkey', () => store.commit(removeKey(session, i)));
    await time('pose', () => store.commit(poseObject(session, i, engine.local(i))));
    await time('object mode', () => store.commit(setObjectMode(session, i, r % 2 ? 'catmull-rom' : null)));
    await time('scene mode', () => store.commit(setSceneMode(session, r % 2 ? 'step' : 'polar-slerp')));
    await time('undo', () => void store.undo());
    await time('redo', () => void store.redo());
  }
  const rows: Record<string, string | number>[] = [];
  const all: number[] = [];
  for (const [kind, list] of times) {
    const sorted = [...list].sort((a, b) => a - b);
    all.push(...list);
    rows.push({ keys: objects * KEYS_PER_OBJECT, edit: kind, 'p50 ms': percentile(sorted, 0.5), 'p95 ms': percentile(sorted, 0.95), 'max ms': sorted.at(-1)! });
  }
  return { rows, all: all.sort((a, b) => a - b) };
}

export async function run(): Promise<BenchReport> {
  const rows: Record<string, string | number>[] = [];
  const json: Record<string, { p50Ms: number; p95Ms: number; maxMs: number }> = {};
  for (const [objects, label] of [[50, 'keys5k'], [500, 'keys50k']] as const) {
    const r = await measure(objects);
    rows.push(...r.rows, { keys: objects * KEYS_PER_OBJECT, edit: 'all', 'p50 ms': percentile(r.all, 0.5), 'p95 ms': percentile(r.all, 0.95), 'max ms': r.all.at(-1)! });
    json[label] = { p50Ms: percentile(r.all, 0.5), p95Ms: percentile(r.all, 0.95), maxMs: r.all.at(-1)! };
  }
  return {
    title: 'Edits: CPU ms per edit, autosave included (goal: at most 16 ms at 50,000 keys)',
    rows,
    notes: [
      `${ROUNDS} rounds of each edit on objects spread over the scene; each edit = commit + engine.update() + the autosave write to IndexedDB (fake-indexeddb in Node, all on this thread).`,
      'The autosave rewrites only what an edit touched (one object record, one history entry, the view state), so the cost is flat in the scene size.',
    ],
    json: { edit: json },
  };
}
