// Hit testing of the manipulator's handles in screen space: which axis handle
// (arrow or scale shaft, rotate ring) is under the pointer.
// Invariants: pixel coordinates are CSS pixels inside a pane, origin top-left;
// a handle behind the camera is never hit; ties go to the lower axis. The
// handle proportions are manipulate.ts's HANDLE, the same the drawing uses.
// Cost: O(1) per call (3 x 48 ring samples for rotate); nothing allocated.
import type { Manipulator, Mat4Like } from './frame';
import { HANDLE, manipulatorScale } from './manipulate';
import { projectPoint, viewProjection } from './ray';

const vp = new Float64Array(16);
const pa = new Float64Array(3);
const pb = new Float64Array(3);

/** Distance from (px, py) to the segment a-b in 2D. */
function segmentDistance(px: number, py: number, ax: number, ay: number, bx: number, by: number): number {
  const dx = bx - ax, dy = by - ay;
  const len2 = dx * dx + dy * dy;
  const t = len2 > 0 ? Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / len2)) : 0;
  return Math.hypot(px - ax - t * dx, py - ay - t * dy);
}

/** Screen distance from the pointer to the segment between two world points; Infinity if either is behind the camera. */
function worldSegmentDistance(
  px: number, py: number, width: number, height: number,
  ax: number, ay: number, az: number, bx: number, by: number, bz: number,
): number {
  if (projectPoint(pa, vp, ax, ay, az, width, height) <= 0) return Infinity;
  if (projectPoint(pb, vp, bx, by, bz, width, height) <= 0) return Infinity;
  return segmentDistance(px, py, pa[0], pa[1], pb[0], pb[1]);
}

const RING_SAMPLES = 48;

/** Screen distance from the pointer to handle `i` of manipulator `m` whose world handle length is `s`. */
function handleDistance(m: Manipulator, i: number, s: number, px: number, py: number, width: number, height: number): number {
  const o = m.origin, b = m.basis;
  if (m.kind !== 'rotate') {
    const a = s * HANDLE.shaftStart;
    return worldSegmentDistance(px, py, width, height,
      o[0] + a * b[3 * i], o[1] + a * b[3 * i + 1], o[2] + a * b[3 * i + 2],
      o[0] + s * b[3 * i], o[1] + s * b[3 * i + 1], o[2] + s * b[3 * i + 2]);
  }
  const j = (i + 1) % 3, k = (i + 2) % 3, r = s * HANDLE.ringRadius;
  let best = Infinity;
  for (let n = 0; n < RING_SAMPLES; n++) {
    const t0 = (2 * Math.PI * n) / RING_SAMPLES, t1 = (2 * Math.PI * (n + 1)) / RING_SAMPLES;
    const c0 = r * Math.cos(t0), s0 = r * Math.sin(t0), c1 = r * Math.cos(t1), s1 = r * Math.sin(t1);
    best = Math.min(best, worldSegmentDistance(px, py, width, height,
      o[0] + c0 * b[3 * j] + s0 * b[3 * k], o[1] + c0 * b[3 * j + 1] + s0 * b[3 * k + 1], o[2] + c0 * b[3 * j + 2] + s0 * b[3 * k + 2],
      o[0] + c1 * b[3 * j] + s1 * b[3 * k], o[1] + c1 * b[3 * j + 1] + s1 * b[3 * k + 1], o[2] + c1 * b[3 * j + 2] + s1 * b[3 * k + 2]));
  }
  return best;
}

/**
 * The handle under the pointer: axis 0..2, or -1 when none is within
 * `tolerance` CSS pixels. (px, py) are CSS pixels inside a pane of width x height.
 */
export function hitManipulator(
  m: Manipulator, view: Mat4Like, proj: Mat4Like, width: number, height: number, px: number, py: number, tolerance = 8,
): number {
  viewProjection(vp, view, proj);
  const s = manipulatorScale(m.origin, view, proj, height, m.size);
  let best = -1;
  let bestDistance = tolerance;
  for (let i = 0; i < 3; i++) {
    const d = handleDistance(m, i, s, px, py, width, height);
    if (d <= bestDistance) {
      best = i;
      bestDistance = d;
    }
  }
  return best;
}
