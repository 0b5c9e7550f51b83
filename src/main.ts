// Page entry of the studio (index.html): styles, the Studio, the start scene
// (a `?scene=` URL fetched and parsed by the parse worker from the first moment).
// Invariants: a page without WebGL2 (or without storage) still explains
// itself in text instead of failing silently.
// Cost: one Studio per page.
import './styles/studio.css';
import { Studio } from './app';
import { openEarly } from './ui/files/early';

// A `?scene=` file is fetched and parsed by the parse worker from now on,
// while the studio builds on this thread (early.ts).
const scene = new URLSearchParams(location.search).get('scene');
const early = scene ? openEarly(scene) : undefined;

try {
  const studio = new Studio(document.body);
  void studio.start(location.search, early);
} catch (err) {
  const message = document.createElement('p');
  message.className = 'fatal';
  message.setAttribute('role', 'alert');
  message.textContent = `The studio could not start: ${err instanceof Error ? err.message : String(err)}`;
  document.body.replaceChildren(message);
  throw err;
}
