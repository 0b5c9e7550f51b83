// Autosave of the studio session to localStorage: the scene's canonical text,
// the current frame and the selected object's name, written shortly after each
// change, so a reload or a crash loses nothing.
// Invariants: the scene text and the small state record (frame, selection,
// source) live under two keys; the scene key is rewritten only when the text
// changed, so playback (frame changes) writes a few bytes, not the scene; a
// stored value that does not parse reads as "no autosave"; storage failures
// (quota, private mode) are reported once to the caller and never thrown.
// Cost: debounced; O(scene size) only when the scene changed.

/** What an autosave holds. */
export interface Snapshot {
  /** The scene file text (canonical v1). */
  readonly scene: string;
  /** The file name or URL it came from, for messages. */
  readonly source: string;
  /** The current frame (NaN when the stored state was unreadable). */
  readonly frame: number;
  readonly selection: string | null;
}

/** The localStorage key of the scene text. */
export const AUTOSAVE_KEY = 'inbetween.autosave.v1';
/** The localStorage key of the frame, selection and source. */
export const AUTOSAVE_STATE_KEY = 'inbetween.autosave.v1.state';

/** The minimal Storage surface used (so tests can pass a Map-backed fake). */
export type StorageLike = Pick<Storage, 'getItem' | 'setItem' | 'removeItem'>;

/** Reads the autosave, or null when there is none or it is unreadable. */
export function readAutosave(storage: StorageLike | null): Snapshot | null {
  const scene = read(storage, AUTOSAVE_KEY);
  if (!scene) return null;
  let state: Partial<Snapshot> = {};
  try {
    const v = JSON.parse(read(storage, AUTOSAVE_STATE_KEY) ?? '{}') as unknown;
    if (typeof v === 'object' && v !== null) state = v as Partial<Snapshot>;
  } catch {
    /* a broken state record loses only the frame and the selection */
  }
  return {
    scene,
    source: typeof state.source === 'string' ? state.source : 'autosave',
    frame: typeof state.frame === 'number' && Number.isFinite(state.frame) ? state.frame : Number.NaN,
    selection: typeof state.selection === 'string' ? state.selection : null,
  };
}

function read(storage: StorageLike | null, key: string): string | null {
  try {
    return storage?.getItem(key) ?? null;
  } catch {
    return null;
  }
}

/** Removes the autosave. */
export function clearAutosave(storage: StorageLike | null): void {
  try {
    storage?.removeItem(AUTOSAVE_KEY);
    storage?.removeItem(AUTOSAVE_STATE_KEY);
  } catch {
    /* nothing stored or storage unavailable: nothing to clear */
  }
}

/** Debounced writer: schedule() after each change, flush() on page hide. */
export class Autosaver {
  private timer: ReturnType<typeof setTimeout> | null = null;
  private failed = false;
  private written: string | null = null;

  /**
   * @param storage where to write (null disables autosave)
   * @param snapshot produces the current state when a write happens
   * @param onError told once when a write fails
   */
  constructor(
    private readonly storage: StorageLike | null,
    private readonly snapshot: () => Snapshot | null,
    private readonly onError: (message: string) => void,
    private readonly delayMs = 250,
  ) {}

  /** Asks for a write within delayMs (coalescing bursts of changes). */
  schedule(): void {
    if (this.timer !== null || !this.storage) return;
    this.timer = setTimeout(() => this.flush(), this.delayMs);
  }

  /** Writes now. */
  flush(): void {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = null;
    const snap = this.snapshot();
    if (!snap || !this.storage) return;
    try {
      if (snap.scene !== this.written) {
        this.storage.setItem(AUTOSAVE_KEY, snap.scene);
        this.written = snap.scene;
      }
      this.storage.setItem(AUTOSAVE_STATE_KEY, JSON.stringify({ source: snap.source, frame: snap.frame, selection: snap.selection }));
      this.failed = false;
    } catch (err) {
      if (!this.failed) this.onError(`Autosave failed: ${err instanceof Error ? err.message : String(err)}`);
      this.failed = true;
    }
  }
}
