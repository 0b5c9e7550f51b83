// A tiny synchronous event emitter for the studio's few change topics
// (scene changes, selection, history). High-rate values (the current frame,
// engine output, drag previews) are not signals: the frame loop reads their
// version counters instead.
// Invariants: listeners run in subscription order; a listener added or removed
// during an emit takes effect from the next emit.
// Cost: O(listeners) per emit, no allocation.

/** Listeners of one topic with payload T. */
export class Emitter<T> {
  private listeners: ((value: T) => void)[] = [];

  /** Adds a listener; returns the function that removes it. */
  subscribe(listener: (value: T) => void): () => void {
    this.listeners = [...this.listeners, listener];
    return () => {
      this.listeners = this.listeners.filter((l) => l !== listener);
    };
  }

  /** Calls every listener with `value`. */
  emit(value: T): void {
    const current = this.listeners;
    for (let i = 0; i < current.length; i++) current[i](value);
  }
}
