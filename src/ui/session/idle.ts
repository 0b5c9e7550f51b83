// Work for the page's idle time: requestIdleCallback where the browser has
// it, else a timer that grants an 8 ms slice. One place for the studio's
// deferred work (inspector fields, the first selection's warm-up, the MP4
// probe, tangent filling), so each runs only when nothing else waits.
// Invariants: `work` runs once per call, later, never inside the caller.
// Cost: one callback registration.

/** requestIdleCallback's deadline, as far as the studio reads it. */
export interface Deadline {
  timeRemaining(): number;
}

/** Runs `work` when the page is next idle, with how long it may take. */
export function atIdle(work: (deadline: Deadline) => void): void {
  const ric = (globalThis as { requestIdleCallback?: (f: (d: Deadline) => void) => void }).requestIdleCallback;
  if (ric) ric(work);
  else setTimeout(() => {
    const end = performance.now() + 8;
    work({ timeRemaining: () => end - performance.now() });
  }, 50);
}
