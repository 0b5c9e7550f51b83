// Fidelity notes: what an import or export could not carry exactly, one note
// per approximation or dropped feature (design.md 3.7). An object that
// converted exactly is never named. Also the error type of a failed read.
// Invariants: notes are plain data (JSON-ready); messages are one line.
// Cost: data only.

/** One approximation or dropped feature. `maxError` is the largest matrix-entry deviation, when measured. */
export interface Note {
  /** The object (or camera, light, mesh) the note is about, or null for the file as a whole. */
  object: string | null;
  /** A short machine-readable kind, e.g. `resampled`, `nested-trs`, `texture`, `skin`. */
  kind: string;
  /** One line for people. */
  message: string;
  maxError?: number;
}

/** Thrown inside io when a file cannot be read; caught at the io entry points and turned into `FILE: path: problem` lines. */
export class InputError extends Error {
  constructor(readonly file: string, readonly path: string, readonly problem: string) {
    super(`${file}: ${path}: ${problem}`);
  }
}

/** Collects notes; `add` skips exact duplicates. */
export class NoteList {
  readonly notes: Note[] = [];
  private readonly seen = new Set<string>();

  add(object: string | null, kind: string, message: string, maxError?: number): void {
    const key = `${object}\u0000${kind}\u0000${message}`;
    if (this.seen.has(key)) return;
    this.seen.add(key);
    this.notes.push(maxError === undefined ? { object, kind, message } : { object, kind, message, maxError });
  }
}

/** A note as one stderr line: `object: kind: message (max error e)`. */
export function formatNote(n: Note): string {
  const err = n.maxError === undefined ? '' : ` (max error ${n.maxError.toPrecision(3)})`;
  return `${n.object ?? '(file)'}: ${n.kind}: ${n.message}${err}`;
}
