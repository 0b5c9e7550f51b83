// Page entry of the studio (index.html): styles, the Studio, the start scene
// (a `?scene=` URL fetched and parsed by the parse worker from the first moment).
// Start-up: this task starts the parse worker and a worker that wakes the GPU
// process (gpuwake.ts: the page's first WebGL2 context waits for it, seconds
// on a loaded machine the first time, which would be a long task here); once
// it answers, one task makes the viewport canvas's context (quick now) and
// issues its shader compiles, and the next builds the studio on that canvas
// while the GPU process compiles.
// Invariants: a page without WebGL2 (or without storage) still explains
// itself in text instead of failing silently.
// Cost: one Studio per page.
import './styles/studio.css';
import { Studio } from './app';
import { openEarly } from './ui/files/early';
import { viewportCanvas } from './ui/panels/layout';
import { openContext } from './render/renderer';
import { whenGpuAwake } from './render/gpuwake';

// A `?scene=` file is fetched and parsed by the parse worker from now on,
// while the studio builds on this thread (early.ts).
const scene = new URLSearchParams(location.search).get('scene');
const early = scene ? openEarly(scene) : undefined;
whenGpuAwake(() => {
  const canvas = viewportCanvas();
  openContext(canvas, true, true); // and its programs start compiling; null without WebGL2: the Renderer then says so
  const channel = new MessageChannel(); // the next task, not a timer (a page clock cannot hold it back)
  channel.port1.onmessage = () => {
    channel.port1.close();
    build(canvas);
  };
  channel.port2.postMessage(null);
});

function build(canvas: HTMLCanvasElement): void {
  try {
    const studio = new Studio(document.body, canvas);
    void studio.start(location.search, early);
  } catch (err) {
    const message = document.createElement('p');
    message.className = 'fatal';
    message.setAttribute('role', 'alert');
    message.textContent = `The studio could not start: ${err instanceof Error ? err.message : String(err)}`;
    document.body.replaceChildren(message);
    throw err;
  }
}
