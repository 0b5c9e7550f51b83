// The autosave's record store on IndexedDB: one database, a `records` store
// keyed by [session, record key] and a `sessions` store of meta records (so
// listing sessions never reads scene data). Values go through the structured
// clone, so typed arrays are stored as they are, with no text encoding.
// Invariants: a write is one readwrite transaction over both stores, so it
// lands whole or not at all; every failure (quota, an aborted transaction, a
// blocked or missing database) rejects with an Error whose message says what
// happened.
// Cost: a write costs the structured clone of its records; read is one
// getAll over the session's key range.
import type { AutosaveBatch, AutosaveMeta, AutosaveStore } from '../session/autosave';

const DB_NAME = 'inbetween';
const DB_VERSION = 1;
const RECORDS = 'records';
const SESSIONS = 'sessions';

/** IndexedDB behind the AutosaveStore interface. */
export class IdbAutosaveStore implements AutosaveStore {
  private db: Promise<IDBDatabase> | null = null;

  /** @param factory the IndexedDB factory (the page's `indexedDB`, or a fake in Node). */
  constructor(private readonly factory: IDBFactory, private readonly name = DB_NAME) {}

  async read(session: string): Promise<Map<string, unknown> | null> {
    const db = await this.open();
    const tx = db.transaction([RECORDS], 'readonly');
    const range = sessionRange(session);
    const [keys, values] = await Promise.all([
      request(tx.objectStore(RECORDS).getAllKeys(range)),
      request(tx.objectStore(RECORDS).getAll(range)),
    ]);
    if (keys.length === 0) return null;
    return new Map(keys.map((k, i) => [(k as [string, string])[1], values[i]]));
  }

  async write(session: string, batch: AutosaveBatch): Promise<void> {
    const db = await this.open();
    const tx = db.transaction([RECORDS, SESSIONS], 'readwrite');
    const done = completion(tx);
    try {
      const records = tx.objectStore(RECORDS);
      if (batch.clear) records.delete(sessionRange(session));
      for (const key of batch.deletes) records.delete([session, key]);
      for (const [key, value] of batch.puts) records.put(value, [session, key]);
      tx.objectStore(SESSIONS).put(batch.meta, session);
      tx.commit?.(); // sent now, not after the requests settle: a write started as the page goes away still lands
    } catch (err) {
      tx.abort();
      await done.catch(() => undefined);
      throw describe(err);
    }
    await done;
  }

  async list(): Promise<AutosaveMeta[]> {
    const db = await this.open();
    return request(db.transaction([SESSIONS], 'readonly').objectStore(SESSIONS).getAll()) as Promise<AutosaveMeta[]>;
  }

  async remove(session: string): Promise<void> {
    const db = await this.open();
    const tx = db.transaction([RECORDS, SESSIONS], 'readwrite');
    const done = completion(tx);
    tx.objectStore(RECORDS).delete(sessionRange(session));
    tx.objectStore(SESSIONS).delete(session);
    await done;
  }

  private open(): Promise<IDBDatabase> {
    this.db ??= new Promise<IDBDatabase>((resolve, reject) => {
      let req: IDBOpenDBRequest;
      try {
        req = this.factory.open(this.name, DB_VERSION);
      } catch (err) {
        reject(describe(err));
        return;
      }
      req.onupgradeneeded = () => {
        const db = req.result;
        if (!db.objectStoreNames.contains(RECORDS)) db.createObjectStore(RECORDS);
        if (!db.objectStoreNames.contains(SESSIONS)) db.createObjectStore(SESSIONS);
      };
      req.onsuccess = () => {
        req.result.onversionchange = () => req.result.close();
        resolve(req.result);
      };
      req.onerror = () => reject(describe(req.error, 'could not open the browser database'));
      req.onblocked = () => reject(new Error('the browser database is blocked by another tab of an older version'));
    });
    this.db.catch(() => {
      this.db = null; // try again on the next call
    });
    return this.db;
  }
}

function sessionRange(session: string): IDBKeyRange {
  return IDBKeyRange.bound([session, ''], [session, '\uffff']);
}

function request<T>(req: IDBRequest<T>): Promise<T> {
  return new Promise((resolve, reject) => {
    req.onsuccess = () => resolve(req.result);
    req.onerror = () => reject(describe(req.error));
  });
}

function completion(tx: IDBTransaction): Promise<void> {
  return new Promise((resolve, reject) => {
    tx.oncomplete = () => resolve();
    tx.onerror = () => reject(describe(tx.error));
    tx.onabort = () => reject(describe(tx.error, 'the write was aborted'));
  });
}

function describe(err: unknown, fallback = 'the browser database failed'): Error {
  if (err instanceof Error) {
    const quota = err.name === 'QuotaExceededError' ? ' (the browser ran out of storage for this site)' : '';
    return new Error(`${err.message || err.name || fallback}${quota}`);
  }
  return new Error(err ? String(err) : fallback);
}
