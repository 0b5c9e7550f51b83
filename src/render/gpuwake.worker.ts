// Wakes the GPU process off the page's main thread: makes a WebGL2 context
// on an OffscreenCanvas (the first context of a page, or of a browser whose
// GPU process is still starting, waits for it, here instead of on the page),
// drops it and posts whether it got one. gpuwake.ts starts it.
// Invariants: posts exactly one message; never throws.
// Cost: one tiny context, lost at once.
let ok = false;
try {
  const gl = new OffscreenCanvas(1, 1).getContext('webgl2');
  ok = gl !== null;
  gl?.getExtension('WEBGL_lose_context')?.loseContext();
} catch {
  ok = false;
}
postMessage(ok);
