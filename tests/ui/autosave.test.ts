import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { AUTOSAVE_KEY, Autosaver, clearAutosave, readAutosave, type StorageLike } from '../../src/ui/autosave';

function memory(): StorageLike & { map: Map<string, string> } {
  const map = new Map<string, string>();
  return { map, getItem: (k) => map.get(k) ?? null, setItem: (k, v) => void map.set(k, v), removeItem: (k) => void map.delete(k) };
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

  it('reads junk as no autosave', () => {
    const store = memory();
    store.setItem(AUTOSAVE_KEY, 'not json');
    expect(readAutosave(store)).toBeNull();
    store.setItem(AUTOSAVE_KEY, JSON.stringify({ scene: 1, frame: 2 }));
    expect(readAutosave(store)).toBeNull();
    expect(readAutosave(null)).toBeNull();
  });

  it('reports a failing write once and does not throw', () => {
    const errors: string[] = [];
    const store: StorageLike = { getItem: () => null, removeItem: () => {}, setItem: () => { throw new Error('quota'); } };
    const saver = new Autosaver(store, () => ({ scene: '', source: '', frame: 0, selection: null }), (m) => errors.push(m));
    saver.flush();
    saver.flush();
    expect(errors).toEqual(['Autosave failed: quota']);
  });
});
