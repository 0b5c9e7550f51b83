// What the viewport last drew, as attributes of the page, so users' tools and
// tests can wait for a drawing instead of guessing (design.md 3.5 and 5):
// `body[data-ready=true]` once the first frame is drawn and the page answers
// the pointer (kept from 3.5: the manipulator's pointer code loads at start),
// `canvas#viewport[data-frame]` the integer frame the canvas last showed, and
// `canvas#viewport[data-draws]` how many times it has drawn (only grows).
// Invariants: called once per drawn frame, after the draw; writes attributes
// only, never reads layout. Cost: O(1), two attribute writes (three the first time).

/** Marks `canvas` as having just drawn `frame`; `interactive` false holds back `data-ready`. */
export function markDrawn(canvas: HTMLCanvasElement, frame: number, interactive = true): void {
  const draws = Number(canvas.dataset.draws ?? 0) + 1;
  canvas.dataset.frame = String(frame);
  canvas.dataset.draws = String(draws);
  if (interactive && document.body.dataset.ready !== 'true') document.body.dataset.ready = 'true'; // once: a write to body's attributes restyles from the top
}
