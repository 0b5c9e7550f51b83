// The two ways of Written Problem 1 to blend 2x2 poses: elementwise,
// (1-t)·M0 + t·M1, and polar, R(θ_t)·S_t with θ_t the rotation angle lerped the
// shortest way round and S_t = (1-t)·S0 + t·S1, where M_i = R(θ_i)·S_i.
// Invariants: matrices are column-major (see pose.ts); `out` may alias an input;
// the polar factors come from the math module's polarDecompose (3x3, with the
// 2x2 embedded so the reflection of a mirror pose stays in the plane); R is a
// proper rotation and R·S = M to rounding; a half turn (exactly 180° between
// the poses) goes counterclockwise. Cost: O(1), no allocation after create.
import { polarDecompose } from '../math';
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

const m3 = new Float64Array(9);
const r3 = new Float64Array(9);
const s3 = new Float64Array(9);
/** Tolerance (radians) within which a turn counts as exactly a half turn. */
const HALF_TURN_EPS = 1e-9;

/** det m. */
export function det2(m: Mat2): number {
  return m[0] * m[3] - m[2] * m[1];
}

/** out = rotation by `angle` radians (counterclockwise). */
export function rotation2(out: Mat2, angle: number): Mat2 {
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  out[0] = c; out[1] = s; out[2] = -s; out[3] = c;
  return out;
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

/**
 * Fills `out` with `m` and its polar factors. The 2x2 is embedded in a 3x3
 * whose z stretch exceeds every in-plane stretch, so polarDecompose puts any
 * reflection into an in-plane axis and R stays a turn of the plane.
 */
export function decompose2(out: Polar, m: Mat2): Polar {
  const a = m[0], c = m[1], b = m[2], d = m[3];
  m3.fill(0);
  m3[0] = a; m3[1] = c; m3[3] = b; m3[4] = d;
  m3[8] = 1 + Math.hypot(a, b, c, d);
  polarDecompose(r3, s3, m3);
  out.angle = Math.atan2(r3[1], r3[0]);
  const cs = Math.cos(out.angle), sn = Math.sin(out.angle);
  out.m[0] = a; out.m[1] = c; out.m[2] = b; out.m[3] = d;
  rotation2(out.r, out.angle);
  // S = Rᵀ·m, so R·S = m to rounding.
  out.s[0] = cs * a + sn * c; out.s[1] = -sn * a + cs * c;
  out.s[2] = cs * b + sn * d; out.s[3] = -sn * b + cs * d;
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
