// Which session a tab works on: reload keeps it, a duplicated tab forks, a new
// tab reopens the newest session nobody holds, else starts fresh.
import { describe, expect, it } from 'vitest';
import { claimTab, type TabEnvironment } from '../../../src/ui/storage/tabs';
import { MemoryStore } from '../session/fakestore';

/** One browser: locks shared by its tabs; each tab has its own sessionStorage. */
function browser() {
  const held = new Set<string>();
  const locks = {
    request: async (name: string, _options: unknown, cb: (lock: unknown) => unknown) => {
      if (held.has(name)) return cb(null);
      held.add(name);
      return cb({ name });
    },
    query: async () => ({ held: [...held].map((name) => ({ name })), pending: [] }),
  } as unknown as LockManager;
  let ids = 0;
  const tab = (storage = new Map<string, string>()): TabEnvironment & { storage: Map<string, string> } => ({
    storage,
    sessionStorage: { getItem: (k) => storage.get(k) ?? null, setItem: (k, v) => void storage.set(k, v) },
    locks, now: () => 1000, newId: () => `id${++ids}`,
  });
  const close = (id: string) => held.delete(`inbetween-session-${id}`);
  return { tab, close };
}

async function stored(store: MemoryStore, session: string, savedAt: number) {
  await store.write(session, { clear: true, puts: new Map([['base', session]]), deletes: [], meta: { session, format: 'inbetween-autosave', version: 1, revision: 1, savedAt, name: session, source: '' } });
}

describe('claimTab', () => {
  it('a new tab with nothing stored starts a new session; its reload keeps it', async () => {
    const store = new MemoryStore();
    const b = browser();
    const t = b.tab();
    expect(await claimTab(store, t)).toEqual({ id: 'id1', restoreFrom: null, reason: 'new' });
    b.close('id1'); // the reload lets go of the lock, then takes it again
    expect(await claimTab(store, t)).toEqual({ id: 'id1', restoreFrom: 'id1', reason: 'reload' });
  });

  it('a duplicated tab continues from a copy under a new id', async () => {
    const store = new MemoryStore();
    const b = browser();
    const first = b.tab();
    await claimTab(store, first);
    const copy = b.tab(new Map(first.storage));
    expect(await claimTab(store, copy)).toEqual({ id: 'id2', restoreFrom: 'id1', reason: 'duplicate' });
    expect(copy.storage.get('inbetween.tab')).toBe('id2');
  });

  it('a new tab reopens the newest session no open tab holds, else starts fresh', async () => {
    const store = new MemoryStore();
    const b = browser();
    await stored(store, 'old', 100);
    await stored(store, 'newest', 300);
    await stored(store, 'open', 500);
    await claimTab(store, b.tab(new Map([['inbetween.tab', 'open']]))); // a tab holds 'open'
    expect(await claimTab(store, b.tab())).toEqual({ id: 'newest', restoreFrom: 'newest', reason: 'reopen' });
    expect(await claimTab(store, b.tab())).toEqual({ id: 'old', restoreFrom: 'old', reason: 'reopen' });
    expect(await claimTab(store, b.tab())).toMatchObject({ restoreFrom: null, reason: 'new' });
  });

  it('forgets sessions nobody holds beyond the newest twelve and those older than 30 days', async () => {
    const store = new MemoryStore();
    const b = browser();
    const day = 24 * 3600 * 1000;
    for (let i = 0; i < 15; i++) await stored(store, `s${i}`, 40 * day + i);
    await stored(store, 'ancient', 0);
    const t = { ...b.tab(), now: () => 40 * day + 100 };
    const claim = await claimTab(store, t);
    expect(claim.id).toBe('s14');
    await new Promise((r) => setTimeout(r, 0));
    expect((await store.list()).map((m) => m.session).sort()).toEqual(['s10', 's11', 's12', 's13', 's14', 's2', 's3', 's4', 's5', 's6', 's7', 's8', 's9'].sort());
  });

  it('without Web Locks a new tab always starts a new session', async () => {
    const store = new MemoryStore();
    await stored(store, 'x', 100);
    const t = { ...browser().tab(), locks: null };
    expect(await claimTab(store, t)).toMatchObject({ restoreFrom: null, reason: 'new' });
  });
});
