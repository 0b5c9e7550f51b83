// Autosave of the studio session to localStorage: the scene's canonical text,
// the current frame and the selected object's name, written shortly after each
// change, so a reload or a crash loses nothing.
// Invariants: a snapshot is written whole (one setItem of one JSON string) so it
// is never half-updated; a stored value that does not parse as a snapshot reads
// as "no autosave"; storage failures (quota, private mode) are reported once to
// the caller and never thrown.
// Cost: the scene text is re-serialised by the caller only when the scene
// changed; frame-only changes rewrite the stored string (debounced).

/** What an autosave holds. */
export interface Snapshot {
  /** The scene file text (canonical v1). */
  readonly scene: string;
  /** The file name or URL it came from, for messages. */
  readonly source: string;
  readonly frame: number;
  readonly selection: string | null;
}

/** The localStorage key. */
export const AUTOSAVE_KEY = 'inbetween.autosave.v1';

/** The minimal Storage surface used (so tests can pass a Map-backed fake). */
export type StorageLike = Pick<Storage, 'getItem' | 'setItem' | 'removeItem'>;

/** Reads the autosave, or null when there is none or it is unreadable. */
export function readAutosave(storage: StorageLike | null): Snapshot | null {
  let text: string | null = null;
  try {
    text = storage?.getItem(AUTOSAVE_KEY) ?? null;
  } catch {
    return null;
  }
  if (!text) return null;
  try {
    const v = JSON.parse(text) as Partial<Snapshot>;
    if (typeof v.scene !== 'string' || typeof v.frame !== 'number' || !Number.isFinite(v.frame)) return null;
    const selection = typeof v.selection === 'string' ? v.selection : null;
    return { scene: v.scene, source: typeof v.source === 'string' ? v.source : 'autosave', frame: v.frame, selection };
  } catch {
    return null;
  }
}

/** Removes the autosave. */
export function clearAutosave(storage: StorageLike | null): void {
  try {
    storage?.removeItem(AUTOSAVE_KEY);
  } catch {
    /* nothing stored or storage unavailable: nothing to clear */
  }
}

/** Debounced writer: schedule() after each change, flush() on page hide. */
export class Autosaver {
  private timer: ReturnType<typeof setTimeout> | null = null;
  private failed = false;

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
      this.storage.setItem(AUTOSAVE_KEY, JSON.stringify(snap));
      this.failed = false;
    } catch (err) {
      if (!this.failed) this.onError(`Autosave failed: ${err instanceof Error ? err.message : String(err)}`);
      this.failed = true;
    }
  }
}
