// Page entry of the studio (index.html): styles, the Studio, the start scene
// (a `?scene=` URL fetched and parsed by the parse worker from the first moment).
// Start-up runs in two tasks: this one starts the worker, makes the viewport
// canvas's WebGL2 context (the page's first context waits for the GPU
// process, a wait that would otherwise lengthen the long task of building
// the studio) and issues its shader compiles; the next builds the studio on
// that canvas while the GPU process compiles.
// Invariants: a page without WebGL2 (or without storage) still explains
// itself in text instead of failing silently.
// Cost: one Studio per page.
import './styles/studio.css';
import { Studio } from './app';
import { openEarly } from './ui/files/early';
import { viewportCanvas } from './ui/panels/layout';
import { openContext } from './render/renderer';

// A `?scene=` file is fetched and parsed by the parse worker from now on,
// while the studio builds on this thread (early.ts).
const scene = new URLSearchParams(location.search).get('scene');
const early = scene ? openEarly(scene) : undefined;
const canvas = viewportCanvas();
openContext(canvas, true, true); // and its programs start compiling; null without WebGL2: the Renderer then says so

const channel = new MessageChannel(); // the next task, not a timer (a page clock cannot hold it back)
channel.port1.onmessage = () => {
  channel.port1.close();
  build();
};
channel.port2.postMessage(null);

function build(): void {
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
