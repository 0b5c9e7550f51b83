// The IndexedDB record store, on fake-indexeddb: atomic batches, clearing,
// deletes, listing and removing sessions, typed arrays stored as they are.
import 'fake-indexeddb/auto';
import { describe, expect, it } from 'vitest';
import type { AutosaveBatch, AutosaveMeta } from '../../../src/ui/session/autosave';
import { IdbAutosaveStore } from '../../../src/ui/storage/idb';

let dbCount = 0;
const fresh = () => new IdbAutosaveStore(indexedDB, `test-${++dbCount}`);
const meta = (session: string, revision: number): AutosaveMeta => ({ session, format: 'inbetween-autosave', version: 1, revision, savedAt: revision * 10, name: 'S', source: 's.json' });
const batch = (session: string, revision: number, puts: [string, unknown][], deletes: string[] = [], clear = false): AutosaveBatch =>
  ({ clear, puts: new Map(puts), deletes, meta: meta(session, revision) });

describe('IdbAutosaveStore', () => {
  it('writes, reads back (typed arrays intact), deletes and clears per session', async () => {
    const store = fresh();
    expect(await store.read('a')).toBeNull();
    await store.write('a', batch('a', 1, [['base', 'text'], ['object/0', { frames: Float64Array.from([0, 5]) }]], [], true));
    await store.write('b', batch('b', 1, [['base', 'other']]));
    await store.write('a', batch('a', 2, [['edit/1', { label: 'x' }]], ['object/0']));
    const a = await store.read('a');
    expect([...a!.keys()].sort()).toEqual(['base', 'edit/1']);
    await store.write('a', batch('a', 3, [['object/1', { frames: Float64Array.from([-0, 3]) }]]));
    const frames = (await store.read('a'))!.get('object/1') as { frames: Float64Array };
    expect(frames.frames).toBeInstanceOf(Float64Array);
    expect(Object.is(frames.frames[0], -0)).toBe(true);
    await store.write('a', batch('a', 4, [['base', 'new']], [], true));
    expect([...(await store.read('a'))!.entries()]).toEqual([['base', 'new']]);
    expect((await store.read('b'))!.get('base')).toBe('other');
    expect((await store.list()).map((m) => [m.session, m.revision]).sort()).toEqual([['a', 4], ['b', 1]]);
    await store.remove('a');
    expect(await store.read('a')).toBeNull();
    expect((await store.list()).map((m) => m.session)).toEqual(['b']);
  });

  it('a batch that cannot be stored rejects and leaves the session as it was', async () => {
    const store = fresh();
    await store.write('a', batch('a', 1, [['base', 'text']]));
    await expect(store.write('a', batch('a', 2, [['edit/1', { fn: () => 1 }], ['base', 'changed']]))).rejects.toThrow();
    expect([...(await store.read('a'))!.entries()]).toEqual([['base', 'text']]);
    expect((await store.list())[0].revision).toBe(1);
  });
});
