// Dragging the poses by hand: each pose M0, M1 has a handle at the tip of each
// column (where the square's corners (1,0) and (0,1) go), drawn on its faint
// outline; dragging one moves that column and so edits the pose.
// Invariants: uses the same world-to-canvas mapping as draw.ts (origin at the
// canvas centre, y up, a disc of radius `reach()` fitted); a dragged column
// snaps to multiples of 0.05 unless Shift is held; only a pointer that went
// down within GRAB_PX of a handle drags. Cost: O(1) per pointer event.
import type { Mat2 } from './pose';

/** How near (CSS px) a pointer must go down to grab a handle. */
export const GRAB_PX = 12;
/** The snapping step of a dragged column, in world units. */
export const SNAP = 0.05;

/** Called when a drag changed pose `which`; `done` on release. */
export type HandleListener = (which: 0 | 1, done: boolean) => void;

interface Grab { pose: 0 | 1; column: 0 | 1 }

function toWorld(canvas: HTMLCanvasElement, reach: number, e: PointerEvent, out: number[]): void {
  const rect = canvas.getBoundingClientRect();
  const k = Math.min(rect.width, rect.height) / (2 * reach);
  out[0] = (e.clientX - rect.left - rect.width / 2) / k;
  out[1] = -(e.clientY - rect.top - rect.height / 2) / k;
}

function nearest(canvas: HTMLCanvasElement, reach: number, poses: readonly Mat2[], p: number[]): Grab | null {
  const rect = canvas.getBoundingClientRect();
  const k = Math.min(rect.width, rect.height) / (2 * reach);
  let best: Grab | null = null;
  let bestD = GRAB_PX;
  for (let i = 0; i < 2; i++) {
    for (let c = 0; c < 2; c++) {
      const m = poses[i];
      const d = k * Math.hypot(m[2 * c] - p[0], m[2 * c + 1] - p[1]);
      if (d <= bestD) { bestD = d; best = { pose: i as 0 | 1, column: c as 0 | 1 }; }
    }
  }
  return best;
}

function snap(v: number, free: boolean): number {
  return free ? v : Math.round(v / SNAP) * SNAP;
}

/**
 * Lets the pointer drag the column tips of `poses` (M0, M1) on `canvas`;
 * `reach` reports the world radius the canvas currently shows.
 */
export function attachHandles(canvas: HTMLCanvasElement, poses: readonly Mat2[], onChange: HandleListener,
  reach: () => number): void {
  const p = [0, 0];
  let grab: Grab | null = null;
  canvas.addEventListener('pointerdown', (e) => {
    toWorld(canvas, reach(), e, p);
    grab = nearest(canvas, reach(), poses, p);
    if (!grab) return;
    canvas.setPointerCapture(e.pointerId);
    e.preventDefault();
  });
  canvas.addEventListener('pointermove', (e) => {
    toWorld(canvas, reach(), e, p);
    if (!grab) {
      canvas.style.cursor = nearest(canvas, reach(), poses, p) ? 'grab' : '';
      return;
    }
    const m = poses[grab.pose];
    m[2 * grab.column] = snap(p[0], e.shiftKey);
    m[2 * grab.column + 1] = snap(p[1], e.shiftKey);
    onChange(grab.pose, false);
  });
  const release = (): void => {
    if (grab) onChange(grab.pose, true);
    grab = null;
  };
  canvas.addEventListener('pointerup', release);
  canvas.addEventListener('pointercancel', release);
}
