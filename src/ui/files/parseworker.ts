// Starts the scene parse worker (parse.worker.ts): the one place it is made,
// for the start scene's early fetch (early.ts) and every later parse
// (parser.ts). Part of the first load: one function.
// Invariants: throws where workers cannot start (callers fall back to the page).
// Cost: one worker per call.

/** A new parse worker. */
export function startParseWorker(): Worker {
  return new Worker(new URL('./parse.worker.ts', import.meta.url), { type: 'module', name: 'scene-parser' });
}
