// The ground grid on the XZ plane (y = 0): unit lines, brighter every tenth,
// with the X axis drawn red and the Z axis blue through the origin. Pure data:
// the overlay clips and draws it each pane (overlay.ts), fading it out with
// distance from the eye.
// Invariants: spans [-GRID_HALF, GRID_HALF] in X and Z; the axis lines replace
// the grid lines through zero; vertices are in the overlay's line layout,
// two per line. Cost: built once (module scope).
import { LINE_FLOATS } from './overlay';

/** Half the grid's extent in world units. */
export const GRID_HALF = 50;

const MINOR = [0.42, 0.43, 0.46, 0.32];
const MAJOR = [0.55, 0.56, 0.6, 0.55];
const X_AXIS = [0.9, 0.27, 0.27, 0.95];
const Z_AXIS = [0.27, 0.45, 0.95, 0.95];

/** Grid line pairs (xyz, rgba, size per vertex). */
export function gridVertices(half = GRID_HALF): Float32Array {
  const lines = 2 * (2 * half + 1);
  const out = new Float32Array(lines * 2 * LINE_FLOATS);
  let o = 0;
  const vertex = (x: number, z: number, c: readonly number[]) => {
    out.set([x, 0, z, c[0], c[1], c[2], c[3], 1], o);
    o += LINE_FLOATS;
  };
  for (let i = -half; i <= half; i++) {
    const along = i === 0 ? Z_AXIS : i % 10 === 0 ? MAJOR : MINOR;
    vertex(i, -half, along); // parallel to Z at x = i
    vertex(i, half, along);
    const across = i === 0 ? X_AXIS : i % 10 === 0 ? MAJOR : MINOR;
    vertex(-half, i, across); // parallel to X at z = i
    vertex(half, i, across);
  }
  return out;
}

/** The grid, built once. */
export const GRID = gridVertices();

/** Fade distances from the eye: full strength within the first, gone beyond the second. */
export function gridFade(out: Float32Array, eye: ArrayLike<number>): Float32Array {
  const far = Math.hypot(eye[0], eye[1], eye[2]);
  out[0] = 0.5 * GRID_HALF + far;
  out[1] = GRID_HALF + 1.5 * far;
  return out;
}
