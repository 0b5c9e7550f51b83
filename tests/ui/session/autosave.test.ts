import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { AUTOSAVE_KEY, AUTOSAVE_STATE_KEY, Autosaver, clearAutosave, readAutosave, type StorageLike } from '../../../src/ui/session/autosave';

function memory(): StorageLike & { map: Map<string, string>; writes: string[] } {
  const map = new Map<string, string>();
  const writes: string[] = [];
  return {
    map, writes,
    getItem: (k) => map.get(k) ?? null,
    setItem: (k, v) => { writes.push(k); map.set(k, v); },
    removeItem: (k) => void map.delete(k),
  };
}

describe('autosave', () => {
  beforeEach(() => vi.useFakeTimers());
  afterEach(() => vi.useRealTimers());

  it('writes a debounced snapshot and reads it back', () => {
    const store = memory();
    let frame = 3;
    const saver = new Autosaver(store, () => ({ scene: '{"x":1}', source: 'a.json', frame, selection: 'Arm' }), () => {});
    saver.schedule();
    frame = 7;
    saver.schedule();
    expect(store.map.size).toBe(0);
    vi.advanceTimersByTime(300);
    expect(readAutosave(store)).toEqual({ scene: '{"x":1}', source: 'a.json', frame: 7, selection: 'Arm' });
    clearAutosave(store);
    expect(readAutosave(store)).toBeNull();
  });

  it('rewrites the scene text only when it changed', () => {
    const store = memory();
    let scene = 'one';
    let frame = 0;
    const saver = new Autosaver(store, () => ({ scene, source: 's', frame, selection: null }), () => {});
    saver.flush();
    frame = 1;
    saver.flush();
    scene = 'two';
    saver.flush();
    expect(store.writes).toEqual([AUTOSAVE_KEY, AUTOSAVE_STATE_KEY, AUTOSAVE_STATE_KEY, AUTOSAVE_KEY, AUTOSAVE_STATE_KEY]);
  });

  it('reads junk state as no frame and no scene as no autosave', () => {
    const store = memory();
    expect(readAutosave(store)).toBeNull();
    store.setItem(AUTOSAVE_KEY, 'scene text');
    store.setItem(AUTOSAVE_STATE_KEY, 'not json');
    const snap = readAutosave(store)!;
    expect(snap.scene).toBe('scene text');
    expect(snap.frame).toBeNaN();
    expect(snap.selection).toBeNull();
    expect(readAutosave(null)).toBeNull();
  });

  it('reports a failing write once and does not throw', () => {
    const errors: string[] = [];
    const store: StorageLike = { getItem: () => null, removeItem: () => {}, setItem: () => { throw new Error('quota'); } };
    const saver = new Autosaver(store, () => ({ scene: 'x', source: '', frame: 0, selection: null }), (m) => errors.push(m));
    saver.flush();
    saver.flush();
    expect(errors).toEqual(['Autosave failed: quota']);
  });
});
