// Manipulator layout, pure: the handle proportions (shared by the drawing in
// manipulator.ts and the hit test in handlehit.ts), the handle length on
// screen and the handle axes of a space. What the pointer does with the
// handles (handlehit.ts, handledrag.ts) loads with the first pointer use.
// Invariants: a space is 'world' (axes e0, e1, e2) or 'parent' (the parent's
// world axes, normalized); the basis is column-major 3x3. Double precision.
// Cost: O(1) per call; nothing allocated.
import type { Mat4Like } from './frame';

/** Handle layout in units of the handle length (the manipulator's `size`). */
export const HANDLE = {
  /** Where arrow and scale shafts start. */
  shaftStart: 0.15,
  /** Where the translate shaft meets its cone. */
  coneStart: 0.78,
  /** Cone base radius. */
  coneRadius: 0.06,
  /** Where the scale shaft meets its box. */
  boxStart: 0.88,
  /** Shaft radius. */
  shaftRadius: 0.012,
  /** Rotate ring radius and tube radius. */
  ringRadius: 0.9,
  ringTube: 0.014,
} as const;

/** Which axes a drag measures against. */
export type ManipulateSpace = 'world' | 'parent';

/**
 * World length of one handle (`sizePx` CSS pixels) at `origin`, for a pane
 * `height` CSS pixels tall. Works for perspective and orthographic `proj`.
 */
export function manipulatorScale(origin: ArrayLike<number>, view: Mat4Like, proj: Mat4Like, height: number, sizePx: number): number {
  // Clip w of the origin: view row 3 then proj row 3 (w = -z_view for perspective, 1 for ortho).
  const x = origin[0], y = origin[1], z = origin[2];
  const vx = view[0] * x + view[4] * y + view[8] * z + view[12];
  const vy = view[1] * x + view[5] * y + view[9] * z + view[13];
  const vz = view[2] * x + view[6] * y + view[10] * z + view[14];
  const w = proj[3] * vx + proj[7] * vy + proj[11] * vz + proj[15];
  return (sizePx * 2 * Math.abs(w)) / (Math.abs(proj[5]) * height);
}

/**
 * The handle directions for a space: identity for 'world'; for 'parent' the
 * parent's axes (columns of its world matrix), each normalized (a zero column
 * falls back to the world axis). Writes a column-major 3x3.
 */
export function manipulatorBasis(out: Float64Array, space: ManipulateSpace, parentWorld: Mat4Like): Float64Array {
  for (let c = 0; c < 3; c++) {
    const x = space === 'parent' ? parentWorld[4 * c] : c === 0 ? 1 : 0;
    const y = space === 'parent' ? parentWorld[4 * c + 1] : c === 1 ? 1 : 0;
    const z = space === 'parent' ? parentWorld[4 * c + 2] : c === 2 ? 1 : 0;
    const len = Math.hypot(x, y, z);
    out[3 * c] = len > 0 ? x / len : c === 0 ? 1 : 0;
    out[3 * c + 1] = len > 0 ? y / len : c === 1 ? 1 : 0;
    out[3 * c + 2] = len > 0 ? z / len : c === 2 ? 1 : 0;
  }
  return out;
}
