// Waits for the GPU process without blocking the page: a worker
// (gpuwake.worker.ts) makes the first WebGL2 context, whose creation waits
// for the GPU process to start and set up (seconds on a loaded machine the
// first time); once it answers, a context made on the page is quick. main.ts
// builds the studio after it, so that wait is never a long task of the page.
// Invariants: `done` runs exactly once, also when no worker or no
// OffscreenCanvas WebGL2 is available (then at once, or when the worker fails);
// never a timer (a page clock cannot hold it back); the worker is stopped.
// Cost: one short-lived worker and one tiny context.

/** Calls `done` once the GPU process has answered a worker's WebGL2 context (see the header). */
export function whenGpuAwake(done: () => void): void {
  let worker: Worker;
  try {
    if (typeof OffscreenCanvas === 'undefined') throw new Error('no OffscreenCanvas');
    worker = new Worker(new URL('./gpuwake.worker.ts', import.meta.url), { type: 'module', name: 'gpu-wake' });
  } catch {
    done();
    return;
  }
  let called = false;
  const finish = () => {
    if (called) return;
    called = true;
    worker.terminate();
    done();
  };
  worker.onmessage = finish;
  worker.onerror = (e) => {
    e.preventDefault();
    finish();
  };
}
