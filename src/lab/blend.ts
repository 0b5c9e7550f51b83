// The two ways of Written Problem 1 to blend 2x2 poses: elementwise,
// (1-t)·M0 + t·M1, and polar, R(θ_t)·S_t with θ_t the rotation angle lerped the
// shortest way round and S_t = (1-t)·S0 + t·S1, where M_i = R(θ_i)·S_i.
// Invariants: matrices are column-major (see pose.ts); `out` may alias an input;
// the polar factors come from the math module's polarDecompose2 (a mirror's
// reflection sits in S on the least-stretched axis); R is a proper rotation
// and R·S = M to rounding; a half turn (exactly 180° between the poses, within
// 1e-9 rad) goes counterclockwise, as the math module's polarInterpolate2 does.
// Cost: O(1), no allocation after create.
import { polarDecompose2, rotation2 } from '../math';
import type { Mat2 } from './pose';

/** A 2x2 pose with its polar factors: `m = r·s`, `r` the rotation by `angle`. */
export interface Polar {
  /** The matrix (column-major). */
  readonly m: Mat2;
  /** The rotation factor R(angle). */
  readonly r: Mat2;
  /** The symmetric factor S. */
  readonly s: Mat2;
  /** R's angle in radians, in (-π, π] after decompose; any real after blendPolar. */
  angle: number;
}

/** Allocates an identity pose. */
export function createPolar(): Polar {
  return { m: Float64Array.of(1, 0, 0, 1), r: Float64Array.of(1, 0, 0, 1), s: Float64Array.of(1, 0, 0, 1), angle: 0 };
}

/** Tolerance (radians) within which a turn counts as exactly a half turn. */
const HALF_TURN_EPS = 1e-9;

/** det m. */
export function det2(m: Mat2): number {
  return m[0] * m[3] - m[2] * m[1];
}

/** out = a·b. */
export function multiply2(out: Mat2, a: Mat2, b: Mat2): Mat2 {
  const a0 = a[0], a1 = a[1], a2 = a[2], a3 = a[3];
  const b0 = b[0], b1 = b[1], b2 = b[2], b3 = b[3];
  out[0] = a0 * b0 + a2 * b1; out[1] = a1 * b0 + a3 * b1;
  out[2] = a0 * b2 + a2 * b3; out[3] = a1 * b2 + a3 * b3;
  return out;
}

/** out = (1-t)·a + t·b, elementwise. */
export function blendLinear(out: Mat2, a: Mat2, b: Mat2, t: number): Mat2 {
  for (let i = 0; i < 4; i++) out[i] = (1 - t) * a[i] + t * b[i];
  return out;
}

/** Fills `out` with `m` and its polar factors m = R(angle)·S, angle in (-π, π]. */
export function decompose2(out: Polar, m: Mat2): Polar {
  const a = m[0], c = m[1], b = m[2], d = m[3];
  out.angle = polarDecompose2(out.r, out.s, m);
  out.m[0] = a; out.m[1] = c; out.m[2] = b; out.m[3] = d;
  return out;
}

/** The signed turn from angle a0 to a1 the shortest way, in (-π, π]. */
export function shortestTurn(a0: number, a1: number): number {
  let d = (a1 - a0) % (2 * Math.PI);
  if (d > Math.PI) d -= 2 * Math.PI;
  if (d <= -Math.PI) d += 2 * Math.PI;
  return Math.abs(Math.abs(d) - Math.PI) <= HALF_TURN_EPS ? Math.PI : d;
}

/** out = R(θ_t)·S_t between two decomposed poses; fills out's factors too. */
export function blendPolar(out: Polar, p0: Polar, p1: Polar, t: number): Polar {
  out.angle = p0.angle + t * shortestTurn(p0.angle, p1.angle);
  blendLinear(out.s, p0.s, p1.s, t);
  rotation2(out.r, out.angle);
  multiply2(out.m, out.r, out.s);
  return out;
}
