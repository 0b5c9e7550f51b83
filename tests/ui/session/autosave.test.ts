import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { parseScene, serializeScene } from '../../../src/scene';
import { Autosaver, type AutosaveStatus } from '../../../src/ui/session/autosave';
import { keyPose, poseObject, removeKey, setFps, setObjectMode, setPlayback, setSceneMode } from '../../../src/ui/session/edits';
import { readPlayback } from '../../../src/ui/session/playfields';
import { restoreSession, restoreStored } from '../../../src/ui/session/restore';
import { SessionStore } from '../../../src/ui/session/store';
import { MemoryStore } from './fakestore';

const T = (x: number) => [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, 0, 0, 1];
const TEXT = JSON.stringify({
  format: 'inbetween-scene', version: 1, name: 'Saved',
  timeline: { fps: 24, start: 0, end: 20, interpolation: 'polar-slerp' },
  objects: [
    { name: 'A', parent: null, mesh: 'Cube', matrix: T(0), keyframes: [{ frame: 0, matrix: T(0) }, { frame: 10, matrix: T(10) }] },
    { name: 'B', parent: 'A', mesh: 'Sphere', matrix: T(1) },
  ],
});

function setup(now = () => 1000) {
  const records = new MemoryStore();
  const store = new SessionStore();
  const statuses: AutosaveStatus[] = [];
  const saver = new Autosaver(records, 'tab-1', store, { delayMs: 100, retryMs: 1000, now, onStatus: (s) => statuses.push(s) });
  const r = parseScene(TEXT, 'saved.json');
  if (!r.ok) throw new Error('fixture');
  store.install(r.scene, 'saved.json', { text: TEXT, frame: 5, selection: 'A' });
  return { records, store, saver, statuses };
}

/** Restores what `records` holds into a fresh store (as a reload does). */
function reload(records: MemoryStore) {
  const r = restoreSession(records.sessions.get('tab-1')!);
  if (!r.ok) throw new Error(r.message);
  const store = new SessionStore();
  const s = store.install(r.session.scene, r.session.meta.source, { frame: r.session.frame, selection: r.session.selection });
  store.history.restore(r.session.done, r.session.undone);
  s.engine.update();
  for (const p of r.session.poses) s.engine.setPose(p.object, p.matrix);
  return { store, restored: r.session };
}

beforeEach(() => {
  vi.useFakeTimers();
});
afterEach(() => {
  vi.useRealTimers();
});

describe('Autosaver', () => {
  it('a load writes the base text, the scene fields, the state and the meta record in one clearing batch', async () => {
    const { records, statuses } = setup();
    expect(statuses.at(-1)).toEqual({ state: 'pending' });
    await vi.advanceTimersByTimeAsync(100);
    expect(records.batches).toHaveLength(1);
    expect(records.batches[0].batch.clear).toBe(true);
    expect(records.lastPuts()).toEqual(['base', 'meta', 'scene', 'state']);
    expect(records.sessions.get('tab-1')!.get('base')).toBe(TEXT);
    expect(records.metas.get('tab-1')).toMatchObject({ session: 'tab-1', revision: 1, savedAt: 1000, name: 'Saved', source: 'saved.json' });
    expect(statuses.at(-1)).toEqual({ state: 'saved', revision: 1 });
  });

  it('an edit rewrites only the object it touched, its history entry, the state and the meta', async () => {
    const { records, store } = setup();
    await vi.advanceTimersByTimeAsync(100);
    const s = store.session!;
    s.engine.setFrame(5);
    s.engine.update();
    store.commit(keyPose(s, 1));
    await vi.advanceTimersByTimeAsync(100);
    expect(records.lastPuts()).toEqual(['edit/1', 'meta', 'object/1', 'state']);
    expect(records.batches.at(-1)!.batch.clear).toBe(false);
    store.commit(setSceneMode(s, 'step'));
    await vi.advanceTimersByTimeAsync(100);
    expect(records.lastPuts()).toEqual(['edit/2', 'meta', 'scene', 'state']);
  });

  it('a selection or frame change is written quietly: the status stays saved, an edit still shows pending', async () => {
    const { records, store, saver, statuses } = setup();
    await vi.advanceTimersByTimeAsync(100);
    const s = store.session!;
    const seen = statuses.length;
    store.select(1);
    s.engine.setFrame(7);
    saver.viewChanged();
    expect(saver.unsaved).toBe(true); // the write is due, though the indicator does not say 'Saving…'
    expect(saver.status).toEqual({ state: 'saved', revision: 1 });
    expect(statuses.slice(seen).map((x) => x.state)).toEqual([]);
    await vi.advanceTimersByTimeAsync(100);
    expect(records.lastPuts()).toEqual(['meta', 'state']);
    expect(records.sessions.get('tab-1')!.get('state')).toMatchObject({ frame: 7, selection: 'B' });
    expect(saver.unsaved).toBe(false);
    expect(statuses.slice(seen)).toEqual([{ state: 'saved', revision: 2 }]);
    s.engine.update();
    store.commit(keyPose(s, 1));
    expect(statuses.at(-1)).toEqual({ state: 'pending' });
    await vi.advanceTimersByTimeAsync(100);
    expect(statuses.at(-1)).toEqual({ state: 'saved', revision: 3 });
  });

  it('an edit made while a quiet view write is due shows pending until both are stored', async () => {
    const { records, store, saver, statuses } = setup();
    await vi.advanceTimersByTimeAsync(100);
    const s = store.session!;
    s.engine.setFrame(7);
    saver.viewChanged();
    await vi.advanceTimersByTimeAsync(50); // the quiet write is due, not yet run
    s.engine.update();
    store.commit(keyPose(s, 1));
    expect(saver.status).toEqual({ state: 'pending' });
    await vi.advanceTimersByTimeAsync(100);
    expect(records.lastPuts()).toEqual(['edit/1', 'meta', 'object/1', 'state']);
    expect(records.sessions.get('tab-1')!.get('state')).toMatchObject({ frame: 7 });
    expect(statuses.at(-1)).toEqual({ state: 'saved', revision: 2 });
  });

  it('coalesces a burst of edits into one write', async () => {
    const { records, store } = setup();
    await vi.advanceTimersByTimeAsync(100);
    const s = store.session!;
    for (const f of [2, 3, 4]) {
      s.engine.setFrame(f);
      s.engine.update();
      store.commit(keyPose(s, 0));
    }
    await vi.advanceTimersByTimeAsync(100);
    expect(records.batches).toHaveLength(2);
    expect(records.lastPuts()).toEqual(['edit/1', 'edit/2', 'edit/3', 'meta', 'object/0', 'state']);
  });

  it('a reload gets back the scene, the frame, the selection and the undo history', async () => {
    const { records, store } = setup();
    const s = store.session!;
    s.engine.setFrame(5);
    s.engine.update();
    store.commit(keyPose(s, 0));
    store.commit(setObjectMode(s, 1, 'catmull-rom'));
    store.commit(setFps(s, 30));
    store.commit(removeKey(s, 0));
    store.undo(); // the removal is on the redo stack
    store.select(1);
    await vi.advanceTimersByTimeAsync(100);
    const before = serializeScene(s.scene);
    const { store: again } = reload(records);
    const s2 = again.session!;
    expect(serializeScene(s2.scene)).toBe(before);
    expect(s2.engine.frame).toBe(5);
    expect(again.selected).toBe(1);
    expect(again.history.entries().done.map((e) => e.label)).toEqual(['key A at 5', 'B interpolation catmull-rom', '30 fps']);
    expect(again.history.redoLabel).toBe('remove key of A at 5');
    // the restored history replays against the restored scene
    again.redo();
    expect(s2.engine.timelineOf(0).frames()).toEqual([0, 10]);
    again.undo();
    again.undo();
    expect(s2.scene.timeline.fps).toBe(24);
    again.undo();
    again.undo();
    expect(s2.engine.timelineOf(0).frames()).toEqual([0, 10]);
    expect(s2.scene.objects[1].interpolation).toBeNull();
  });

  it('a reload gets back an unkeyed pose, and undoing it works', async () => {
    const { records, store } = setup();
    const s = store.session!;
    s.engine.setFrame(7);
    s.engine.update();
    store.commit(poseObject(s, 1, T(42)));
    await vi.advanceTimersByTimeAsync(100);
    const { store: again } = reload(records);
    const s2 = again.session!;
    s2.engine.update();
    expect(s2.engine.frame).toBe(7);
    expect(s2.engine.isPosed(1)).toBe(true);
    expect(s2.engine.local(1)[12]).toBe(42);
    again.undo();
    s2.engine.update();
    expect(s2.engine.isPosed(1)).toBe(false);
    expect(s2.engine.local(1)[12]).toBe(1);
  });

  it('a new edit after undo deletes the undone entries from the store', async () => {
    const { records, store } = setup();
    const s = store.session!;
    store.commit(setSceneMode(s, 'step'));
    store.commit(setSceneMode(s, 'catmull-rom'));
    await vi.advanceTimersByTimeAsync(100);
    store.undo();
    await vi.advanceTimersByTimeAsync(100);
    expect(records.batches.at(-1)!.batch.deletes).toEqual([]);
    store.commit(setFps(s, 12));
    await vi.advanceTimersByTimeAsync(100);
    expect(records.batches.at(-1)!.batch.deletes).toEqual(['edit/2']);
    expect([...records.sessions.get('tab-1')!.keys()].filter((k) => k.startsWith('edit/')).sort()).toEqual(['edit/1', 'edit/3']);
  });

  it('a failed write says so, keeps its changes and writes them with the next success', async () => {
    const { records, store, statuses } = setup();
    await vi.advanceTimersByTimeAsync(100);
    const s = store.session!;
    records.failing = 'QuotaExceededError: the disk is full';
    store.commit(setObjectMode(s, 0, 'step'));
    await vi.advanceTimersByTimeAsync(100);
    expect(statuses.at(-1)).toEqual({ state: 'failed', message: 'QuotaExceededError: the disk is full' });
    expect(records.batches).toHaveLength(1);
    // a retry that fails again keeps the warning
    await vi.advanceTimersByTimeAsync(1000);
    expect(statuses.at(-1)?.state).toBe('failed');
    records.failing = null;
    store.commit(setFps(s, 30));
    await vi.advanceTimersByTimeAsync(2000);
    expect(statuses.at(-1)).toEqual({ state: 'saved', revision: 2 });
    expect(records.lastPuts()).toEqual(['edit/1', 'edit/2', 'meta', 'object/0', 'scene', 'state']);
    const { store: again } = reload(records);
    expect(again.session!.scene.objects[0].interpolation).toBe('step');
    expect(again.session!.scene.timeline.fps).toBe(30);
  });

  it('a failed first write after a load keeps the base for the retry', async () => {
    const { records, statuses } = setup();
    records.failing = 'blocked';
    await vi.advanceTimersByTimeAsync(100);
    expect(statuses.at(-1)?.state).toBe('failed');
    records.failing = null;
    await vi.advanceTimersByTimeAsync(1000);
    expect(statuses.at(-1)?.state).toBe('saved');
    expect(records.batches[0].batch.clear).toBe(true);
    expect(records.sessions.get('tab-1')!.get('base')).toBe(TEXT);
  });

  it('a new load replaces the stored session whole', async () => {
    const { records, store } = setup();
    store.commit(setFps(store.session!, 30));
    await vi.advanceTimersByTimeAsync(100);
    const r = parseScene(TEXT.replace('"Saved"', '"Other"'), 'other.json');
    if (!r.ok) throw new Error('fixture');
    store.install(r.scene, 'other.json', { text: 'OTHER' });
    await vi.advanceTimersByTimeAsync(100);
    expect(records.batches.at(-1)!.batch.clear).toBe(true);
    expect([...records.sessions.get('tab-1')!.keys()].sort()).toEqual(['base', 'meta', 'scene', 'state']);
  });

  it('a restored session continues without rewriting what is stored', async () => {
    const { records, store } = setup();
    store.commit(setFps(store.session!, 30));
    await vi.advanceTimersByTimeAsync(100);
    const { store: again, restored } = reload(records);
    const saver = new Autosaver(records, 'tab-1', again, { delayMs: 100 });
    saver.resume(restored.meta.revision, restored.edits);
    again.commit(setFps(again.session!, 12));
    await saver.flush();
    expect(records.lastPuts()).toEqual(['edit/2', 'meta', 'scene', 'state']);
    expect(records.metas.get('tab-1')!.revision).toBe(2);
  });
});

describe('restoreSession', () => {
  async function saved() {
    const { records, store } = setup();
    const s = store.session!;
    s.engine.setFrame(5);
    s.engine.update();
    store.commit(keyPose(s, 0));
    await vi.advanceTimersByTimeAsync(100);
    return records.sessions.get('tab-1')!;
  }

  it('names the damaged record and restores nothing', async () => {
    const records = await saved();
    const broken = new Map(records);
    const obj = broken.get('object/0') as { frames: Float64Array; matrices: Float64Array };
    broken.set('object/0', { ...obj, matrices: obj.matrices.subarray(0, 20) });
    expect(restoreSession(broken)).toEqual({ ok: false, message: 'the autosave record "object/0" is damaged: expected 48 matrix numbers for 3 keys, got 20' });
    broken.set('object/0', { ...obj, frames: Float64Array.from([0, 10, 5]) });
    expect(restoreSession(broken)).toEqual({ ok: false, message: 'the autosave record "object/0" is damaged: key 2: frames must be increasing integers' });
    broken.set('object/9', obj);
    broken.delete('object/0');
    expect(restoreSession(broken)).toEqual({ ok: false, message: 'the autosave record "object/9" is damaged: the scene has 2 objects' });
    const noBase = new Map(records);
    noBase.delete('base');
    expect(restoreSession(noBase)).toEqual({ ok: false, message: 'the autosave is incomplete (no meta or base record)' });
    const badBase = new Map(records);
    badBase.set('base', '{"format":"inbetween-scene","version":1,"objects":[{}]}');
    const r = restoreSession(badBase);
    expect(r.ok).toBe(false);
    expect(!r.ok && r.message).toMatch(/^autosave: objects\[0\]\.name: /);
  });

  it('keeps the scene but drops a history with a damaged edit, and says so', async () => {
    const records = await saved();
    const broken = new Map(records);
    broken.set('edit/1', { label: 'key', frame: 5, changes: [{ kind: 'keys', object: 7, slots: [] }] });
    const r = restoreSession(broken);
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.session.done).toEqual([]);
    expect(r.session.warnings).toEqual(['the undo history could not be restored (a stored edit is damaged)']);
    expect(r.session.scene.objects[0].timeline.frames()).toEqual([0, 5, 10]);
  });
});

describe('eases and timing fields through the autosave', () => {
  it('keying over an eased key keeps its ease; a reload keeps eases, loop, speed and play range', async () => {
    const text = JSON.stringify({
      format: 'inbetween-scene', version: 2, name: 'Eased',
      timeline: { fps: 24, start: 0, end: 20, interpolation: 'polar-slerp', loop: 'ping-pong', speed: -2, playRange: [2, 12] },
      objects: [{ name: 'A', parent: null, mesh: 'Cube', matrix: T(0), keyframes: [{ frame: 0, matrix: T(0), ease: 'ease-in' }, { frame: 10, matrix: T(10), ease: [0.1, -0.5, 0.9, 1.5] }] }],
    });
    const records = new MemoryStore();
    const store = new SessionStore();
    new Autosaver(records, 'tab-1', store, { delayMs: 100 });
    const r = parseScene(text, 'eased.json');
    if (!r.ok) throw new Error(JSON.stringify(r.errors));
    const s = store.install(r.scene, 'eased.json', { text });
    s.engine.setFrame(10);
    s.engine.update();
    store.commit(poseObject(s, 0, T(7)));
    store.commit(keyPose(s, 0));
    expect(s.engine.timelineOf(0).easeAt(10)).toEqual([0.1, -0.5, 0.9, 1.5]);
    await vi.advanceTimersByTimeAsync(100);
    const { store: again } = reload(records);
    const s2 = again.session!;
    expect(serializeScene(s2.scene)).toBe(serializeScene(s.scene));
    expect(s2.engine.timelineOf(0).easeAt(0)).toBe('ease-in');
    expect(s2.scene.timeline).toMatchObject({ loop: 'ping-pong', speed: -2, playRange: [2, 12] });
    again.undo(); // the key at 10 goes back to T(10), still eased
    expect(s2.engine.timelineOf(0).matrixAt(10)![12]).toBe(10);
    expect(s2.engine.timelineOf(0).easeAt(10)).toEqual([0.1, -0.5, 0.9, 1.5]);
  });
});

describe('playback edits through the autosave', () => {
  it('a play range, loop and speed edit comes back after a reload, with its undo', async () => {
    const { records, store } = setup();
    const s = store.session!;
    const before = readPlayback(s.scene);
    store.commit(setPlayback(s, before, { ...before, loop: 'once', speed: 0.5, playRange: [3, 9] }, 'play range 3–9'));
    await vi.advanceTimersByTimeAsync(100);
    expect(records.sessions.get('tab-1')!.get('scene')).toMatchObject({ playback: { start: 0, end: 20, loop: 'once', speed: 0.5, playRange: [3, 9] } });
    const { store: again } = reload(records);
    expect(again.session!.scene.timeline).toMatchObject({ loop: 'once', speed: 0.5, playRange: [3, 9] });
    expect(again.history.undoLabel).toBe('play range 3–9');
    again.undo();
    expect(readPlayback(again.session!.scene)).toEqual({ start: 0, end: 20, loop: 'loop', speed: 1, playRange: null });
    expect(serializeScene(again.session!.scene)).toContain('"version": 1');
  });

  it('reads the timing fields of an older build\'s scene record; a damaged playback record names the problem', async () => {
    const { records } = setup();
    await vi.advanceTimersByTimeAsync(100);
    const stored = records.sessions.get('tab-1')!;
    stored.set('scene', { fps: 24, interpolation: 'polar-slerp', loop: 'ping-pong', speed: 2, playRange: [1, 5] });
    expect(reload(records).store.session!.scene.timeline).toMatchObject({ loop: 'ping-pong', speed: 2, playRange: [1, 5] });
    stored.set('scene', { fps: 24, interpolation: 'polar-slerp', playback: { start: 0, end: 20, loop: 'bounce', speed: 1, playRange: null } });
    const r = restoreSession(stored);
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.message).toBe('the autosave record "scene" is damaged: loop must be one of loop, once, ping-pong');
  });
});

describe('a base stored as a Blob', () => {
  it('is written as the same Blob (no copy) and restores like a string base', async () => {
    const records = new MemoryStore();
    const store = new SessionStore();
    new Autosaver(records, 'tab-1', store, { delayMs: 100, now: () => 1000 });
    const r = parseScene(TEXT, 'saved.json');
    if (!r.ok) throw new Error('fixture');
    const blob = new Blob([TEXT], { type: 'application/json' });
    const puts: unknown[] = [];
    const write = records.write.bind(records);
    records.write = (session, batch) => (puts.push(batch.puts.get('base')), write(session, batch));
    store.install(r.scene, 'saved.json', { text: blob, frame: 5 });
    await vi.advanceTimersByTimeAsync(100);
    expect(puts).toEqual([blob]);
    const stored = records.sessions.get('tab-1')!;
    expect(stored.get('base')).toBeInstanceOf(Blob);
    vi.useRealTimers();
    const back = await restoreStored(new Map(stored));
    expect(back.ok && serializeScene(back.session.scene)).toBe(serializeScene(r.scene));
    expect(back.ok && back.session.frame).toBe(5);
    const old = new Map(stored).set('base', TEXT); // a record of an older build: a string
    const again = await restoreStored(old);
    expect(again.ok && serializeScene(again.session.scene)).toBe(serializeScene(r.scene));
  });

  it('that cannot be read makes the restore reject (the keeper reports it)', async () => {
    const records = new Map<string, unknown>([['meta', { session: 'tab-1' }], ['base', { text: () => Promise.reject(new Error('gone')) }]]);
    Object.setPrototypeOf(records.get('base'), Blob.prototype);
    await expect(restoreStored(records)).rejects.toThrow('gone');
  });
});
