// Page entry of the studio (index.html): styles, the Studio, the start scene
// (a `?scene=` URL fetched from the first moment).
// Invariants: a page without WebGL2 (or without storage) still explains
// itself in text instead of failing silently.
// Cost: one Studio per page.
import './styles/studio.css';
import { Studio } from './app';
import { download } from './ui/files/loader';

// A `?scene=` file starts downloading now, while the studio builds (a big
// scene's body takes longer to arrive than the studio takes to start).
const scene = new URLSearchParams(location.search).get('scene');
const fetched = scene ? download(scene) : undefined;

try {
  const studio = new Studio(document.body);
  void studio.start(location.search, fetched);
} catch (err) {
  const message = document.createElement('p');
  message.className = 'fatal';
  message.setAttribute('role', 'alert');
  message.textContent = `The studio could not start: ${err instanceof Error ? err.message : String(err)}`;
  document.body.replaceChildren(message);
  throw err;
}
