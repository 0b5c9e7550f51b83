// A Map-backed AutosaveStore for unit tests: records are structured-cloned
// like IndexedDB does, writes are atomic, and `failNext` / `failing` make
// writes reject like a full or broken store.
import type { AutosaveBatch, AutosaveMeta, AutosaveStore } from '../../../src/ui/session/autosave';

export class MemoryStore implements AutosaveStore {
  readonly sessions = new Map<string, Map<string, unknown>>();
  readonly metas = new Map<string, AutosaveMeta>();
  readonly batches: { session: string; batch: AutosaveBatch }[] = [];
  failing: string | null = null;

  async read(session: string): Promise<Map<string, unknown> | null> {
    const s = this.sessions.get(session);
    return s ? structuredClone(s) : null;
  }

  async write(session: string, batch: AutosaveBatch): Promise<void> {
    if (this.failing) throw new Error(this.failing);
    this.batches.push({ session, batch });
    const next = batch.clear ? new Map<string, unknown>() : new Map(this.sessions.get(session) ?? []);
    for (const key of batch.deletes) next.delete(key);
    for (const [key, value] of batch.puts) next.set(key, structuredClone(value));
    this.sessions.set(session, next);
    this.metas.set(session, structuredClone(batch.meta));
  }

  async list(): Promise<AutosaveMeta[]> {
    return [...this.metas.values()];
  }

  async remove(session: string): Promise<void> {
    this.sessions.delete(session);
    this.metas.delete(session);
  }

  /** Keys written by the last batch. */
  lastPuts(): string[] {
    return [...(this.batches.at(-1)?.batch.puts.keys() ?? [])].sort();
  }
}
