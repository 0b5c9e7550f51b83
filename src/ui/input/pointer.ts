// Pointer gestures on the viewport canvas, turned into intents: pick
// (right-click or Ctrl+click, as the original), drag a manipulator handle,
// orbit / look (left drag elsewhere), pan (middle drag), zoom (wheel), hover
// (for handle highlighting). Coordinates are CSS pixels from the canvas's
// top-left corner.
// Invariants: a gesture is captured from press to release, so a drag that
// leaves the canvas keeps going; the context menu never opens on the canvas;
// at most one gesture runs at a time; pressing the canvas takes the focus out
// of any field (committing it), so the keys work on the viewport again.
// Cost: O(1) per event.
import { isTypingTarget } from '../widgets/dom';

/** What the viewport asks of the studio. */
export interface PointerCallbacks {
  onPick(x: number, y: number): void;
  /** Left press: return true when it grabbed a manipulator handle. */
  onPress(x: number, y: number): boolean;
  onHandleDrag(x: number, y: number): void;
  onHandleRelease(): void;
  onOrbit(dx: number, dy: number): void;
  onPan(dx: number, dy: number): void;
  onZoom(steps: number): void;
  onHover(x: number, y: number): void;
}

type Gesture = 'none' | 'handle' | 'orbit' | 'pan';

/** Blurs a focused field (preventDefault on pointerdown would otherwise keep the focus there). */
export function releaseFocus(): void {
  const active = document.activeElement;
  if (active instanceof HTMLElement && isTypingTarget(active)) active.blur();
}

/** Attaches the gestures to `canvas`. */
export function attachPointer(canvas: HTMLElement, cb: PointerCallbacks): void {
  let gesture: Gesture = 'none';
  let lastX = 0, lastY = 0;
  const local = (e: PointerEvent | WheelEvent) => {
    const box = canvas.getBoundingClientRect();
    return [e.clientX - box.left, e.clientY - box.top] as const;
  };
  canvas.addEventListener('contextmenu', (e) => e.preventDefault());
  canvas.addEventListener('pointerdown', (e) => {
    releaseFocus();
    if (gesture !== 'none') return;
    const [x, y] = local(e);
    if (e.button === 2 || (e.button === 0 && (e.ctrlKey || e.metaKey))) {
      cb.onPick(x, y);
      return;
    }
    if (e.button === 0) gesture = cb.onPress(x, y) ? 'handle' : 'orbit';
    else if (e.button === 1) gesture = 'pan';
    else return;
    e.preventDefault();
    canvas.setPointerCapture(e.pointerId);
    lastX = e.clientX;
    lastY = e.clientY;
  });
  canvas.addEventListener('pointermove', (e) => {
    const dx = e.clientX - lastX, dy = e.clientY - lastY;
    lastX = e.clientX;
    lastY = e.clientY;
    const [x, y] = local(e);
    if (gesture === 'handle') cb.onHandleDrag(x, y);
    else if (gesture === 'orbit') cb.onOrbit(dx, dy);
    else if (gesture === 'pan') cb.onPan(dx, dy);
    else cb.onHover(x, y);
  });
  const release = () => {
    if (gesture === 'handle') cb.onHandleRelease();
    gesture = 'none';
  };
  canvas.addEventListener('pointerup', release);
  canvas.addEventListener('pointercancel', release);
  canvas.addEventListener('wheel', (e) => {
    e.preventDefault();
    const pixels = e.deltaMode === 1 ? e.deltaY * 16 : e.deltaMode === 2 ? e.deltaY * 400 : e.deltaY;
    cb.onZoom(pixels / 100);
  }, { passive: false });
}
