// Polar decomposition m = R·S of a 3x3 matrix into a proper rotation R and a
// symmetric stretch S (design.md 3.1).
// Method: Newton's iteration X ← (γX + (γX)⁻ᵀ)/2 on the orthogonal polar factor
// with Higham's Frobenius-norm scaling γ = (‖X⁻¹‖F/‖X‖F)^½, dropped once the
// iterate is close; it stops at a relative change ≤ 1e-12 and needs ≤ 8
// iterations up to condition number 1e8 (the unscaled iteration, kept as
// `polarDecomposeUnscaled` for the benchmark, needs 20-40 there).
// Invariants: det R = +1; S is exactly symmetric (its two halves averaged);
// det m < 0 puts the reflection into S through the least-stretched axis:
// R = U(I − 2vvᵀ), v the unit eigenvector of Uᵀm with the least eigenvalue.
// Newton's first inverse of an ill-conditioned m carries an unstructured error
// of ~κ·ε, so a final correction step on the rotation alone (`polish`) brings
// ‖m − R·S‖F/‖m‖F back to ~1e-15.
// Singular or numerically rank-deficient m (Frobenius condition > 1e10, or a
// Newton result whose residual exceeds 1e-13‖m‖) goes through a rotation-only
// SVD instead (./svd), so R is still a proper rotation and R·S = m to ~1e-15;
// the all-zero m gives R = I, S = 0.
// Cost: ~60 flops per Newton iteration plus ~150 to finish; no allocation.
import type { mat3, ReadonlyMat3 } from 'gl-matrix';
import { symmetricEigen3 } from './eigen';
import { polarRotationBySvd } from './svd';
import { mat3FromQuat, sinc } from './quat';

/** Relative change (Frobenius) at which the Newton iteration stops. */
export const POLAR_TOLERANCE = 1e-12;
/** Frobenius condition number above which the SVD fallback takes over. */
export const POLAR_NEWTON_MAX_CONDITION = 1e10;
/** Relative residual ‖m − R·S‖F/‖m‖F above which Newton's answer is rejected. */
export const POLAR_RESIDUAL_TOLERANCE = 1e-13;
const MAX_SCALED_ITERATIONS = 20;
const MAX_UNSCALED_ITERATIONS = 100;
const UNSCALE_BELOW = 1e-2;

const M = new Float64Array(9);
const X = new Float64Array(9);
const C = new Float64Array(9);
const H = new Float64Array(9);
const Q = new Float64Array(9);
const EIG = new Float64Array(3);
const DQ = new Float64Array(4);

/**
 * Polar decomposition with scaled Newton iteration: writes the proper rotation
 * into `outR` and the symmetric stretch into `outS` so that `outR·outS = m`.
 * Returns the iteration count: Newton steps (≤ 8 up to condition number 1e8),
 * plus the Jacobi sweeps of the SVD fallback when that ran (singular or
 * numerically rank-deficient m); 0 for the zero matrix. Non-finite m gives
 * R = I and a non-finite S. Outputs may alias `m` (and must differ from each other).
 */
export function polarDecompose(outR: mat3, outS: mat3, m: ReadonlyMat3): number {
  return decompose(outR, outS, m, true);
}

/**
 * The original framework's unscaled Newton iteration X ← (X + X⁻ᵀ)/2 with the
 * same stopping rule, polishing step, reflection handling and singular
 * fallback as `polarDecompose`; kept as the benchmark's peer (20-40
 * iterations at condition numbers 1e4-1e8). Returns the iteration count.
 */
export function polarDecomposeUnscaled(outR: mat3, outS: mat3, m: ReadonlyMat3): number {
  return decompose(outR, outS, m, false);
}

function decompose(outR: mat3, outS: mat3, m: ReadonlyMat3, scaled: boolean): number {
  for (let i = 0; i < 9; i++) M[i] = X[i] = m[i];
  const norm = frobenius(M);
  if (!(norm > 0) || !Number.isFinite(norm)) {
    identityInto(X);
    finish(outR, outS);
    return 0;
  }
  let iterations = 0;
  const det = cofactor(C, X);
  if (Math.abs(det) * POLAR_NEWTON_MAX_CONDITION > norm * frobenius(C)) {
    iterations = newton(det, scaled);
    polish();
    if (cofactor(C, X) < 0) reflectLeastStretched();
    // A-posteriori check: the computed det of a nearly singular m can be
    // noise that passed the test above; then XᵀM is visibly unsymmetric.
    if (asymmetry() <= POLAR_RESIDUAL_TOLERANCE * norm) {
      finish(outR, outS);
      return iterations;
    }
  }
  iterations += polarRotationBySvd(X, M);
  finish(outR, outS);
  return iterations;
}

/** ‖(H − Hᵀ)/2‖F for H = XᵀM, which is ‖M − X·sym(XᵀM)‖F for orthogonal X. */
function asymmetry(): number {
  multiplyTransposeA(H, X, M);
  const a = H[1] - H[3], b = H[2] - H[6], c = H[5] - H[7];
  return Math.sqrt(0.5 * (a * a + b * b + c * c));
}

/** Runs Newton on X (C holds cof(X), `det` its determinant). */
function newton(det: number, scaled: boolean): number {
  const limit = scaled ? MAX_SCALED_ITERATIONS : MAX_UNSCALED_ITERATIONS;
  let change = Infinity;
  let k = 0;
  while (k < limit) {
    if (k > 0) det = cofactor(C, X);
    const xNorm = frobenius(X);
    const gamma = scaled && change > UNSCALE_BELOW ? Math.sqrt(frobenius(C) / (Math.abs(det) * xNorm)) : 1;
    // X⁻ᵀ = cof(X) / det(X).
    const a = 0.5 * gamma;
    const b = 0.5 / (gamma * det);
    let diff = 0, next = 0;
    for (let i = 0; i < 9; i++) {
      const v = a * X[i] + b * C[i];
      diff += (v - X[i]) * (v - X[i]);
      next += v * v;
      X[i] = v;
    }
    k++;
    change = Math.sqrt(diff / next);
    if (change <= POLAR_TOLERANCE) break;
  }
  return k;
}

/** X is orthogonal with det −1: X ← X(I − 2vvᵀ), v least eigenvector of XᵀM. */
function reflectLeastStretched(): void {
  multiplyTransposeA(H, X, M);
  symmetricEigen3(EIG, Q, H);
  const v0 = Q[0], v1 = Q[1], v2 = Q[2];
  // X ← X − 2 (Xv) vᵀ, column by column.
  const xv0 = X[0] * v0 + X[3] * v1 + X[6] * v2;
  const xv1 = X[1] * v0 + X[4] * v1 + X[7] * v2;
  const xv2 = X[2] * v0 + X[5] * v1 + X[8] * v2;
  for (let c = 0; c < 3; c++) {
    const vc = c === 0 ? v0 : c === 1 ? v1 : v2;
    X[c * 3] -= 2 * xv0 * vc;
    X[c * 3 + 1] -= 2 * xv1 * vc;
    X[c * 3 + 2] -= 2 * xv2 * vc;
  }
}

/**
 * One Newton correction of the orthogonal factor alone (before any reflection,
 * so S is positive definite and the system below well posed): with H = XᵀM = S + K (K the
 * antisymmetric residual), X ← X·exp([ω]×) where ((tr S)I − S)ω = k, [k]× = 2K,
 * makes (X e^[ω]×)ᵀM symmetric to first order. Newton's first inverse of an
 * ill-conditioned M carries an unstructured error of ~κ·ε; this step restores
 * the well-conditioned components of R, bringing ‖M − R·S‖/‖M‖ back to ~ε.
 * Skipped when the correction is not small (R genuinely ambiguous there).
 */
function polish(): void {
  multiplyTransposeA(H, X, M);
  const k0 = H[5] - H[7], k1 = H[6] - H[2], k2 = H[1] - H[3];
  if (k0 === 0 && k1 === 0 && k2 === 0) return;
  const tr = H[0] + H[4] + H[8];
  // Q = (tr S)I − S, symmetric; solved by cofactors (Q⁻¹ = cof(Q)ᵀ/det = cof(Q)/det).
  Q[0] = tr - H[0]; Q[4] = tr - H[4]; Q[8] = tr - H[8];
  Q[1] = Q[3] = -0.5 * (H[1] + H[3]);
  Q[2] = Q[6] = -0.5 * (H[2] + H[6]);
  Q[5] = Q[7] = -0.5 * (H[5] + H[7]);
  const d = cofactor(C, Q);
  const w0 = (C[0] * k0 + C[3] * k1 + C[6] * k2) / d;
  const w1 = (C[1] * k0 + C[4] * k1 + C[7] * k2) / d;
  const w2 = (C[2] * k0 + C[5] * k1 + C[8] * k2) / d;
  const theta = Math.hypot(w0, w1, w2);
  if (!(theta < 1e-2)) return;
  // Rotation matrix of ω via the quaternion (sin(θ/2)·ω/θ, cos(θ/2)).
  const hs = 0.5 * sinc(0.5 * theta);
  DQ[0] = w0 * hs; DQ[1] = w1 * hs; DQ[2] = w2 * hs; DQ[3] = Math.cos(0.5 * theta);
  mat3FromQuat(Q, DQ);
  multiplyInto(H, X, Q);
  for (let i = 0; i < 9; i++) X[i] = H[i];
}

/** outR = X; outS = sym(Xᵀ M). */
function finish(outR: mat3, outS: mat3): void {
  multiplyTransposeA(H, X, M);
  for (let i = 0; i < 9; i++) outR[i] = X[i];
  for (let c = 0; c < 3; c++) {
    outS[c * 4] = H[c * 4];
    for (let r = c + 1; r < 3; r++) outS[c * 3 + r] = outS[r * 3 + c] = 0.5 * (H[c * 3 + r] + H[r * 3 + c]);
  }
}

/** out = a·b (column-major); out must not alias a or b. */
function multiplyInto(out: Float64Array, a: Float64Array, b: Float64Array): void {
  for (let c = 0; c < 3; c++) {
    for (let r = 0; r < 3; r++) {
      out[c * 3 + r] = a[r] * b[c * 3] + a[3 + r] * b[c * 3 + 1] + a[6 + r] * b[c * 3 + 2];
    }
  }
}

/** out = aᵀ·b (column-major). */
function multiplyTransposeA(out: Float64Array, a: Float64Array, b: Float64Array): void {
  for (let c = 0; c < 3; c++) {
    for (let r = 0; r < 3; r++) {
      out[c * 3 + r] = a[r * 3] * b[c * 3] + a[r * 3 + 1] * b[c * 3 + 1] + a[r * 3 + 2] * b[c * 3 + 2];
    }
  }
}

/** out = cofactor matrix of a (so a⁻ᵀ = out / det a); returns det a. */
function cofactor(out: Float64Array, a: Float64Array): number {
  const a00 = a[0], a10 = a[1], a20 = a[2], a01 = a[3], a11 = a[4], a21 = a[5], a02 = a[6], a12 = a[7], a22 = a[8];
  out[0] = a11 * a22 - a12 * a21;
  out[1] = a02 * a21 - a01 * a22;
  out[2] = a01 * a12 - a02 * a11;
  out[3] = a12 * a20 - a10 * a22;
  out[4] = a00 * a22 - a02 * a20;
  out[5] = a02 * a10 - a00 * a12;
  out[6] = a10 * a21 - a11 * a20;
  out[7] = a01 * a20 - a00 * a21;
  out[8] = a00 * a11 - a01 * a10;
  return a00 * out[0] + a10 * out[1] + a20 * out[2];
}

function frobenius(a: Float64Array): number {
  let s = 0;
  for (let i = 0; i < 9; i++) s += a[i] * a[i];
  return Math.sqrt(s);
}

function identityInto(a: Float64Array): void {
  a.fill(0);
  a[0] = a[4] = a[8] = 1;
}
