// Where the unit square's corners travel as t runs from 0 to 1 under each blend:
// straight lines for the elementwise blend, arcs (and spirals) for the polar one.
// Invariants: a trail holds TRAIL_SAMPLES points per corner for the three
// corners that move, (1,0), (1,1), (0,1), as x,y pairs: corner k's sample j is
// at index 2·(k·TRAIL_SAMPLES + j). Cost: O(TRAIL_SAMPLES), run when a pose
// changes, never per animation frame; no allocation after createTrail.
import { blendLinear, blendPolar, createPolar, type Polar } from './blend';
import type { Mat2 } from './pose';

/** Samples per corner, t = 0, 1/(n-1), ..., 1. */
export const TRAIL_SAMPLES = 65;
/** The corners that move (the corner at the origin never does), as x,y pairs. */
export const MOVING_CORNERS: readonly number[] = [1, 0, 1, 1, 0, 1];

/** Allocates a trail buffer. */
export function createTrail(): Float64Array {
  return new Float64Array(2 * 3 * TRAIL_SAMPLES);
}

const lin = new Float64Array(4);
const pol: Polar = createPolar();

/** Fills `out` with the corner trails of the elementwise blend of m0 and m1. */
export function traceLinear(out: Float64Array, m0: Mat2, m1: Mat2): Float64Array {
  for (let j = 0; j < TRAIL_SAMPLES; j++) {
    writeCorners(out, j, blendLinear(lin, m0, m1, j / (TRAIL_SAMPLES - 1)));
  }
  return out;
}

/** Fills `out` with the corner trails of the polar blend of p0 and p1. */
export function tracePolar(out: Float64Array, p0: Polar, p1: Polar): Float64Array {
  for (let j = 0; j < TRAIL_SAMPLES; j++) {
    writeCorners(out, j, blendPolar(pol, p0, p1, j / (TRAIL_SAMPLES - 1)).m);
  }
  return out;
}

function writeCorners(out: Float64Array, j: number, m: Mat2): void {
  for (let k = 0; k < 3; k++) {
    const x = MOVING_CORNERS[2 * k], y = MOVING_CORNERS[2 * k + 1];
    const i = 2 * (k * TRAIL_SAMPLES + j);
    out[i] = m[0] * x + m[2] * y;
    out[i + 1] = m[1] * x + m[3] * y;
  }
}

/** The largest distance from the origin of any point in the trails. */
export function trailReach(...trails: Float64Array[]): number {
  let r = 0;
  for (const trail of trails) {
    for (let i = 0; i < trail.length; i += 2) r = Math.max(r, Math.hypot(trail[i], trail[i + 1]));
  }
  return r;
}
