// Polar decomposition and polar blending of 2x2 matrices (Written Problem 1,
// the 2D lab page). Layout: column-major like gl-matrix's mat2,
// [m00, m10, m01, m11]; the lab's row-major text "a b c d" is [a, c, b, d]
// (`mat2FromRows`).
// Closed form: R(θ)ᵀm is symmetric exactly when tan θ = (m10 − m01)/(m00 + m11);
// of the two solutions θ and θ + π, θ = atan2(m10 − m01, m00 + m11) gives S the
// positive trace, so S is positive semi-definite when det m ≥ 0 and, when
// det m < 0, has eigenvalues (σ1, −σ2) with σ1 ≥ σ2: the reflection sits on
// the least-stretched axis, as in the 3x3 contract (design.md 3.1).
// m00 + m11 = m10 − m01 = 0 (a traceless symmetric m, or zero) gives θ = 0.
// Invariants: R is a rotation, S symmetric, R·S = m to rounding; outputs may
// alias the input. Cost: one atan2, sin, cos; no allocation.
import type { mat2, ReadonlyMat2 } from 'gl-matrix';

/** out = the column-major 2x2 of the row-major entries [[a, b], [c, d]]. */
export function mat2FromRows<T extends mat2>(out: T, a: number, b: number, c: number, d: number): T {
  out[0] = a; out[1] = c; out[2] = b; out[3] = d;
  return out;
}

/** out = rotation by `angle` radians (counterclockwise), column-major. */
export function rotation2<T extends mat2>(out: T, angle: number): T {
  const c = Math.cos(angle), s = Math.sin(angle);
  out[0] = c; out[1] = s; out[2] = -s; out[3] = c;
  return out;
}

/**
 * Polar decomposition m = R·S of a column-major 2x2: writes the rotation into
 * `outR`, the symmetric stretch into `outS`, and returns R's angle in radians,
 * in (−π, π].
 */
export function polarDecompose2(outR: mat2, outS: mat2, m: ReadonlyMat2): number {
  const m00 = m[0], m10 = m[1], m01 = m[2], m11 = m[3];
  const theta = Math.atan2(m10 - m01, m00 + m11 + 0); // + 0 turns −0 into +0
  const c = Math.cos(theta), s = Math.sin(theta);
  // S = R(θ)ᵀ·m, its off-diagonal averaged (equal up to rounding).
  const s00 = c * m00 + s * m10;
  const s11 = -s * m01 + c * m11;
  const off = 0.5 * (c * m01 + s * m11 + (-s * m00 + c * m10));
  outR[0] = c; outR[1] = s; outR[2] = -s; outR[3] = c;
  outS[0] = s00; outS[1] = off; outS[2] = off; outS[3] = s11;
  return theta;
}

const R0 = new Float64Array(4), S0 = new Float64Array(4), R1 = new Float64Array(4), S1 = new Float64Array(4);

/**
 * Polar blend of two 2x2 poses: R(θ_t)·S_t with θ_t the angles interpolated
 * the short way round (a difference of exactly π turns counterclockwise) and
 * S_t = (1 − t)·S0 + t·S1. Writes `out` (column-major) and returns θ_t.
 */
export function polarInterpolate2(out: mat2, m0: ReadonlyMat2, m1: ReadonlyMat2, t: number): number {
  const a0 = polarDecompose2(R0, S0, m0);
  const a1 = polarDecompose2(R1, S1, m1);
  let d = a1 - a0;
  if (d > Math.PI) d -= 2 * Math.PI;
  else if (d <= -Math.PI) d += 2 * Math.PI;
  const theta = a0 + t * d;
  const c = Math.cos(theta), s = Math.sin(theta);
  const s00 = (1 - t) * S0[0] + t * S1[0];
  const s10 = (1 - t) * S0[1] + t * S1[1];
  const s11 = (1 - t) * S0[3] + t * S1[3];
  out[0] = c * s00 - s * s10; out[1] = s * s00 + c * s10;
  out[2] = c * s10 - s * s11; out[3] = s * s10 + c * s11;
  return theta;
}
