// Which autosaved session this tab works on. A tab keeps its session id in
// sessionStorage (it survives a reload of that tab, and only that tab) and
// holds a Web Lock named after it while open, so other tabs can tell which
// sessions are in use.
// - A reload finds its id and its own session again.
// - A duplicated tab finds its original's id but not its lock: it continues
//   from a copy of that session under a new id, so the two never overwrite
//   each other.
// - A new tab takes the most recently saved session that no open tab holds
//   (the work of a tab that was closed), else it starts a new session.
// Invariants: two open tabs never hold the same id (where Web Locks exist;
// without them a new tab always starts a new session).
// Cost: one list of the stored sessions' meta records at start.
import type { AutosaveMeta, AutosaveStore } from '../session/autosave';

const TAB_KEY = 'inbetween.tab';
const LOCK_PREFIX = 'inbetween-session-';
/** Sessions kept besides the ones in use: the newest ones, and none older than this. */
const KEEP_SESSIONS = 12;
const KEEP_MS = 30 * 24 * 3600 * 1000;

/** This tab's session. */
export interface TabClaim {
  /** The id this tab writes to. */
  readonly id: string;
  /** The stored session to restore (this id, or the one it continues), or null for none. */
  readonly restoreFrom: string | null;
  /** Why: 'reload', 'duplicate', 'reopen' (a closed tab's work) or 'new'. */
  readonly reason: 'reload' | 'duplicate' | 'reopen' | 'new';
}

/** The browser parts used (injectable for tests). */
export interface TabEnvironment {
  readonly sessionStorage: Pick<Storage, 'getItem' | 'setItem'> | null;
  readonly locks: LockManager | null;
  readonly now: () => number;
  readonly newId: () => string;
}

/** The page's environment. */
export function browserTabEnvironment(): TabEnvironment {
  let storage: Storage | null = null;
  try {
    storage = window.sessionStorage;
  } catch {
    storage = null;
  }
  return {
    sessionStorage: storage,
    locks: 'locks' in navigator ? navigator.locks : null,
    now: () => Date.now(),
    newId: () => (crypto.randomUUID ? crypto.randomUUID() : `${Date.now().toString(36)}-${Math.random().toString(36).slice(2)}`),
  };
}

/** Finds (and locks) this tab's session id; forgets old sessions nobody holds. */
export async function claimTab(store: AutosaveStore, env: TabEnvironment): Promise<TabClaim> {
  const own = safeGet(env, TAB_KEY);
  let claim: TabClaim;
  if (own && (await tryLock(env, own))) claim = { id: own, restoreFrom: own, reason: 'reload' };
  else if (own) claim = await fresh(env, own, 'duplicate');
  else {
    const metas = await store.list().catch(() => [] as AutosaveMeta[]);
    const held = await heldSessions(env);
    const candidates = env.locks ? metas.filter((m) => !held.has(m.session)).sort((a, b) => b.savedAt - a.savedAt) : [];
    let adopted: TabClaim | null = null;
    for (const m of candidates) {
      if (await tryLock(env, m.session)) {
        adopted = { id: m.session, restoreFrom: m.session, reason: 'reopen' };
        break;
      }
    }
    claim = adopted ?? (await fresh(env, null, 'new'));
    void forgetOld(store, metas, held, claim.id, env.now());
  }
  try {
    env.sessionStorage?.setItem(TAB_KEY, claim.id);
  } catch {
    /* no sessionStorage: a reload starts like a new tab */
  }
  return claim;
}

async function fresh(env: TabEnvironment, from: string | null, reason: 'duplicate' | 'new'): Promise<TabClaim> {
  const id = env.newId();
  await tryLock(env, id);
  return { id, restoreFrom: from, reason };
}

/** Takes the session's lock for the life of the page if nobody holds it; true when taken. */
function tryLock(env: TabEnvironment, id: string): Promise<boolean> {
  const locks = env.locks;
  if (!locks) return Promise.resolve(true);
  return new Promise<boolean>((resolve) => {
    locks.request(LOCK_PREFIX + id, { ifAvailable: true }, (lock) => {
      resolve(lock !== null);
      return lock ? new Promise<void>(() => {}) : undefined; // held until the page goes away
    }).catch(() => resolve(false));
  });
}

async function heldSessions(env: TabEnvironment): Promise<Set<string>> {
  if (!env.locks) return new Set();
  const snapshot = await env.locks.query().catch(() => ({ held: [] as LockInfo[] }));
  return new Set((snapshot.held ?? []).map((l) => l.name ?? '').filter((n) => n.startsWith(LOCK_PREFIX)).map((n) => n.slice(LOCK_PREFIX.length)));
}

async function forgetOld(store: AutosaveStore, metas: readonly AutosaveMeta[], held: Set<string>, keep: string, now: number): Promise<void> {
  const idle = metas.filter((m) => !held.has(m.session) && m.session !== keep).sort((a, b) => b.savedAt - a.savedAt);
  for (const [i, m] of idle.entries()) {
    if (i >= KEEP_SESSIONS || now - m.savedAt > KEEP_MS) await store.remove(m.session).catch(() => undefined);
  }
}

function safeGet(env: TabEnvironment, key: string): string | null {
  try {
    return env.sessionStorage?.getItem(key) ?? null;
  } catch {
    return null;
  }
}
