// Page entry of the studio (index.html): styles, the Studio, the start scene.
// Invariants: a page without WebGL2 (or without storage) still explains
// itself in text instead of failing silently.
// Cost: one Studio per page.
import './styles/studio.css';
import { Studio } from './app';

try {
  const studio = new Studio(document.body);
  void studio.start(location.search);
} catch (err) {
  const message = document.createElement('p');
  message.className = 'fatal';
  message.setAttribute('role', 'alert');
  message.textContent = `The studio could not start: ${err instanceof Error ? err.message : String(err)}`;
  document.body.replaceChildren(message);
  throw err;
}
