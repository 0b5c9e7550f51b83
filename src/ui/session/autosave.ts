// The studio's autosave, written incrementally to a record store (IndexedDB in
// the page, a Map in tests). A session is stored as records: the text the
// scene was loaded from ('base': a string, or a Blob of the text), one record per object whose keys or mode
// changed since ('object/<i>'), the scene-wide fields ('scene'), one record
// per undo-history entry ('edit/<id>'), the view state ('state': frame,
// selection, unkeyed poses, the history's order) and 'meta'. An edit rewrites
// only the records it touched, so its cost is flat in the scene's size.
// Invariants: each flush is one atomic store write (all its records or none),
// so the stored session is always some moment of the user's work; flushes
// never overlap and a failed one keeps its records dirty for the next try;
// `status` says 'failed' from a failed write until a later write succeeds.
// Cost: per flush O(records touched since the last one); a load writes the
// base text once: a big file's is a Blob (the store keeps a reference, no
// copy or encoding on the page's thread), a small one's a string.
import type { Ease, LoopMode, Mode } from '../../anim';
import type { Edit, Session } from './edits';
import { type PlaybackFields, readPlayback } from './playfields';
import type { SessionStore } from './store';

/** The record store behind the autosave (an IndexedDB adapter in the page, a fake in tests). */
export interface AutosaveStore {
  /** Every record of one session, or null when the session does not exist. */
  read(session: string): Promise<Map<string, unknown> | null>;
  /** Writes one session's puts and deletes atomically (`clear` first drops every record of it). */
  write(session: string, batch: AutosaveBatch): Promise<void>;
  /** The stored sessions' meta records. */
  list(): Promise<AutosaveMeta[]>;
  /** Deletes one session. */
  remove(session: string): Promise<void>;
}

/** One atomic write. */
export interface AutosaveBatch {
  readonly clear: boolean;
  readonly puts: ReadonlyMap<string, unknown>;
  readonly deletes: readonly string[];
  /** The session's meta record (also kept where `list` finds it). */
  readonly meta: AutosaveMeta;
}

/** What `list` knows of a session. */
export interface AutosaveMeta {
  readonly session: string;
  readonly format: 'inbetween-autosave';
  readonly version: 1;
  /** Grows by one with every successful write. */
  readonly revision: number;
  /** When it was written (ms since the epoch, from the saver's clock). */
  readonly savedAt: number;
  readonly name: string;
  readonly source: string;
}

/** A stored object's keys and mode (written once the object differs from the base text). */
export interface ObjectRecord {
  readonly frames: Float64Array;
  /** 16 numbers per key, column-major. */
  readonly matrices: Float64Array;
  /** One ease per key (absent: all linear). */
  readonly eases?: readonly Ease[];
  readonly interpolation: Mode | null;
}

/** The scene-wide fields an edit can change. */
export interface SceneRecord {
  readonly fps: number;
  readonly interpolation: Mode;
  /** Range, play range, loop and speed. */
  readonly playback?: PlaybackFields;
  /** Older builds' timing fields (read on restore when `playback` is absent). */
  readonly loop?: LoopMode;
  readonly speed?: number;
  readonly playRange?: readonly [number, number] | null;
}

/** The view state and the history's order. */
export interface StateRecord {
  readonly frame: number;
  readonly selection: string | null;
  readonly poses: readonly { readonly object: number; readonly matrix: Float64Array }[];
  /** Ids of the 'edit/<id>' records: the undo stack, oldest first, and the redo stack. */
  readonly done: readonly number[];
  readonly undone: readonly number[];
}

/** Where the saver is. */
export type AutosaveStatus =
  | { readonly state: 'saved'; readonly revision: number }
  | { readonly state: 'pending' }
  | { readonly state: 'failed'; readonly message: string };

/** What the saver needs besides the store. */
export interface AutosaverOptions {
  /** Delay between a change and its write (coalescing bursts), ms. */
  readonly delayMs?: number;
  /** Delay before retrying a failed write, ms (doubles up to 30 s). */
  readonly retryMs?: number;
  /** Wall clock for `savedAt` (ms). */
  readonly now?: () => number;
  /** Told whenever the status changes. */
  readonly onStatus?: (status: AutosaveStatus) => void;
}

/** Writes one session of a SessionStore to an AutosaveStore as it changes. */
export class Autosaver {
  private readonly dirtyObjects = new Set<number>();
  private sceneDirty = false;
  private stateDirty = false;
  private reset = false;
  private baseText: string | Blob | null = null;
  private revision = 0;
  private readonly ids = new WeakMap<Edit, number>();
  private nextId = 1;
  private written = new Set<number>();
  private timer: ReturnType<typeof setTimeout> | null = null;
  private writing: Promise<void> | null = null;
  private retryDelay: number;
  private current: AutosaveStatus = { state: 'saved', revision: 0 };

  constructor(
    private readonly store: AutosaveStore,
    private readonly sessionId: string,
    private readonly source: SessionStore,
    private readonly options: AutosaverOptions = {},
  ) {
    this.retryDelay = options.retryMs ?? 2000;
    source.changed.subscribe((c) => {
      if (c.kind === 'load') this.loaded(c.text ?? null);
      else if (c.edit) this.touch(c.edit);
      this.stateDirty = true;
      this.schedule();
    });
    source.selection.subscribe(() => this.viewChanged());
  }

  /** The saver's status. */
  get status(): AutosaveStatus {
    return this.current;
  }

  /** Whether some change is not stored yet (pending, writing or failed). */
  get unsaved(): boolean {
    return this.current.state !== 'saved' || this.timer !== null || this.writing !== null;
  }

  /** Continues a restored session: its revision, written history ids and whether its base is stored. */
  resume(revision: number, edits: ReadonlyMap<number, Edit>): void {
    this.revision = revision;
    this.written = new Set(edits.keys());
    for (const [id, edit] of edits) this.ids.set(edit, id);
    this.nextId = Math.max(0, ...edits.keys()) + 1;
    this.reset = false;
    this.baseText = null;
  }

  /**
   * The frame, selection or a pose changed: rewrite the small state record
   * soon, quietly (the status stays 'saved': a step or a click is not work to
   * lose, and flipping the toolbar's indicator to 'Saving…' and back would
   * restyle and repaint the page twice per click; `unsaved` still says so).
   */
  viewChanged(): void {
    this.stateDirty = true;
    this.schedule(true);
  }

  /** Asks for a write within delayMs; unless `quiet`, a 'saved' status turns 'pending' until it is done. */
  schedule(quiet = false): void {
    // The status turns first: an edit that joins a quiet view write already due must still show pending.
    if (!quiet && this.current.state === 'saved') this.setStatus({ state: 'pending' });
    if (this.timer !== null) return;
    this.timer = setTimeout(() => void this.flush(), this.options.delayMs ?? 150);
  }

  /** Writes everything that changed now; resolves when stored (or failed). */
  async flush(): Promise<void> {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = null;
    while (this.writing) await this.writing;
    if (!this.hasWork()) return;
    this.writing = this.writeOnce();
    try {
      await this.writing;
    } finally {
      this.writing = null;
    }
  }

  private hasWork(): boolean {
    return this.reset || this.sceneDirty || this.stateDirty || this.dirtyObjects.size > 0;
  }

  private loaded(text: string | Blob | null): void {
    this.reset = true;
    // A scene without source text (built in code) is stored as its canonical text, made at the write (writeOnce).
    this.baseText = text;
    this.dirtyObjects.clear();
    this.sceneDirty = false;
    this.written = new Set();
  }

  private touch(edit: Edit): void {
    for (const c of edit.changes) {
      if (c.kind === 'keys' || c.kind === 'object-mode') this.dirtyObjects.add(c.object);
      else if (c.kind === 'scene-mode' || c.kind === 'fps' || c.kind === 'playback') this.sceneDirty = true;
    }
  }

  private async writeOnce(): Promise<void> {
    if (this.reset && this.baseText === null && this.source.session) {
      const { serializeScene } = await import('../../scene/serialize'); // the saver loads only for a scene without text
      if (this.baseText === null && this.source.session) this.baseText = serializeScene(this.source.session.scene);
    }
    const s = this.source.session;
    if (!s) return;
    const taken = { objects: [...this.dirtyObjects], scene: this.sceneDirty, reset: this.reset, base: this.baseText };
    this.dirtyObjects.clear();
    this.sceneDirty = false;
    this.stateDirty = false;
    this.reset = false;
    const { batch, ids } = this.batch(s, taken);
    try {
      await this.store.write(this.sessionId, batch);
      this.revision = batch.meta.revision;
      this.written = ids;
      this.baseText = null;
      this.retryDelay = this.options.retryMs ?? 2000;
      if (!this.hasWork() && this.timer === null) this.setStatus({ state: 'saved', revision: this.revision });
    } catch (err) {
      for (const i of taken.objects) this.dirtyObjects.add(i);
      this.sceneDirty ||= taken.scene;
      this.reset ||= taken.reset;
      this.baseText ??= taken.base;
      this.stateDirty = true;
      this.setStatus({ state: 'failed', message: err instanceof Error ? err.message : String(err) });
      this.retry();
    }
  }

  private batch(s: Session, taken: { objects: number[]; scene: boolean; reset: boolean; base: string | Blob | null }) {
    const puts = new Map<string, unknown>();
    if (taken.reset) puts.set('base', taken.base ?? '');
    for (const i of taken.objects) puts.set(`object/${i}`, objectRecord(s, i));
    if (taken.scene || taken.reset) puts.set('scene', sceneRecord(s));
    const { done, undone } = this.source.history.entries();
    const ids = new Set<number>();
    const idOf = (e: Edit) => {
      let id = this.ids.get(e);
      if (id === undefined) this.ids.set(e, (id = this.nextId++));
      ids.add(id);
      if (!this.written.has(id) || taken.reset) puts.set(`edit/${id}`, e);
      return id;
    };
    const state: StateRecord = {
      frame: s.engine.frame,
      selection: this.source.selectedName,
      poses: poses(s),
      done: done.map(idOf),
      undone: undone.map(idOf),
    };
    puts.set('state', state);
    const deletes = taken.reset ? [] : [...this.written].filter((id) => !ids.has(id)).map((id) => `edit/${id}`);
    const meta: AutosaveMeta = {
      session: this.sessionId, format: 'inbetween-autosave', version: 1, revision: this.revision + 1,
      savedAt: (this.options.now ?? Date.now)(), name: s.scene.name, source: this.source.source,
    };
    puts.set('meta', meta);
    return { batch: { clear: taken.reset, puts, deletes, meta } satisfies AutosaveBatch, ids };
  }

  private retry(): void {
    if (this.timer !== null) return;
    const delay = this.retryDelay;
    this.retryDelay = Math.min(30_000, delay * 2);
    this.timer = setTimeout(() => void this.flush(), delay);
  }

  private setStatus(status: AutosaveStatus): void {
    this.current = status;
    this.options.onStatus?.(status);
  }
}

/** Object i's keys and mode as a record. */
export function objectRecord(s: Session, i: number): ObjectRecord {
  const t = s.engine.timelineOf(i);
  const keys = t.keys();
  const matrices = new Float64Array(16 * keys.length);
  keys.forEach((k, j) => matrices.set(k.matrix, 16 * j));
  const frames = Float64Array.from(keys, (k) => k.frame);
  const interpolation = s.scene.objects[i].interpolation;
  return t.eased ? { frames, matrices, eases: keys.map((k) => k.ease), interpolation } : { frames, matrices, interpolation };
}

/** The scene-wide fields as a record. */
export function sceneRecord(s: Session): SceneRecord {
  const t = s.scene.timeline;
  return { fps: t.fps, interpolation: t.interpolation, playback: readPlayback(s.scene) };
}

function poses(s: Session): { object: number; matrix: Float64Array }[] {
  const out: { object: number; matrix: Float64Array }[] = [];
  for (let i = 0; i < s.engine.size; i++) {
    const pose = s.engine.poseOf(i);
    if (pose) out.push({ object: i, matrix: Float64Array.from(pose) });
  }
  return out;
}
