// Rotation-only singular value decomposition of a 3x3 matrix by one-sided
// (Hestenes) Jacobi, the robust fallback of the polar decomposition for
// singular and numerically rank-deficient matrices.
// Invariants: m = U·diag(σ)·Vᵀ up to rounding with |σ| descending, U and V
// proper rotations, so R = U·Vᵀ has det +1 (when det m < 0 the sign lands on
// σ3, the least-stretched axis). Columns with σ ≈ 0 get an
// arbitrary orthonormal completion, which cannot change U·diag(σ)·Vᵀ.
// Cost: ≤ ~8 sweeps of 3 column rotations, no allocation.
import type { mat3, ReadonlyMat3 } from 'gl-matrix';

const A = new Float64Array(9);
const V = new Float64Array(9);
const U = new Float64Array(9);
const MAX_SWEEPS = 40;
const ORTHO_TOL = 1e-15;

/**
 * Writes into `outR` the proper rotation U·Vᵀ of a rotation-only SVD of `m`
 * (see the module header) and returns the number of Jacobi sweeps. `outR` may
 * alias `m`. An all-zero `m` gives the identity.
 */
export function polarRotationBySvd(outR: mat3, m: ReadonlyMat3): number {
  for (let i = 0; i < 9; i++) A[i] = m[i];
  V.fill(0);
  V[0] = V[4] = V[8] = 1;
  let sweeps = 0;
  let rotated = true;
  while (rotated && sweeps < MAX_SWEEPS) {
    const r01 = orthogonalize(0, 1);
    const r02 = orthogonalize(0, 2);
    const r12 = orthogonalize(1, 2);
    rotated = r01 || r02 || r12;
    sweeps++;
  }
  buildU();
  // U and V are both proper rotations by construction (u2 = u0 × u1; V gets
  // only rotations and sign-compensated swaps), so R = U·Vᵀ has det +1.
  writeProduct(outR);
  return sweeps;
}

/** One Hestenes rotation making columns p and q of A orthogonal. */
function orthogonalize(p: number, q: number): boolean {
  let alpha = 0, beta = 0, gamma = 0;
  for (let k = 0; k < 3; k++) {
    const ap = A[p * 3 + k], aq = A[q * 3 + k];
    alpha += ap * ap;
    beta += aq * aq;
    gamma += ap * aq;
  }
  if (gamma === 0 || Math.abs(gamma) <= ORTHO_TOL * Math.sqrt(alpha * beta)) return false;
  const zeta = (beta - alpha) / (2 * gamma);
  const t = (zeta >= 0 ? 1 : -1) / (Math.abs(zeta) + Math.hypot(1, zeta));
  const c = 1 / Math.hypot(1, t);
  const s = c * t;
  rotateColumns(A, p, q, c, s);
  rotateColumns(V, p, q, c, s);
  return true;
}

function rotateColumns(M: Float64Array, p: number, q: number, c: number, s: number): void {
  for (let k = 0; k < 3; k++) {
    const mp = M[p * 3 + k], mq = M[q * 3 + k];
    M[p * 3 + k] = c * mp - s * mq;
    M[q * 3 + k] = s * mp + c * mq;
  }
}

/** Sorts columns by norm (descending) and builds an orthonormal U from them. */
function buildU(): void {
  sortColumns();
  const s0 = columnNorm(A, 0);
  if (s0 === 0) {
    U.fill(0);
    U[0] = U[4] = U[8] = 1;
    return;
  }
  for (let k = 0; k < 3; k++) U[k] = A[k] / s0;
  // u1: Gram-Schmidt of column 1 against u0, or any perpendicular if ~0.
  let d = 0;
  for (let k = 0; k < 3; k++) d += U[k] * A[3 + k];
  for (let k = 0; k < 3; k++) U[3 + k] = A[3 + k] - d * U[k];
  const s1 = columnNorm(U, 1);
  if (s1 <= 4 * Number.EPSILON * s0) perpendicular(U);
  else for (let k = 3; k < 6; k++) U[k] /= s1;
  // u2 = u0 × u1 makes U proper; if det m < 0 the sign lands on σ3 in Rᵀm.
  U[6] = U[1] * U[5] - U[2] * U[4];
  U[7] = U[2] * U[3] - U[0] * U[5];
  U[8] = U[0] * U[4] - U[1] * U[3];
}

/** Writes a unit vector perpendicular to U's column 0 into its column 1. */
function perpendicular(M: Float64Array): void {
  const x = M[0], y = M[1], z = M[2];
  // Cross with the coordinate axis least aligned with (x, y, z).
  const ax = Math.abs(x), ay = Math.abs(y), az = Math.abs(z);
  let px: number, py: number, pz: number;
  if (ax <= ay && ax <= az) { px = 0; py = -z; pz = y; }
  else if (ay <= az) { px = z; py = 0; pz = -x; }
  else { px = -y; py = x; pz = 0; }
  const n = Math.hypot(px, py, pz);
  M[3] = px / n;
  M[4] = py / n;
  M[5] = pz / n;
}

function sortColumns(): void {
  for (let pass = 0; pass < 2; pass++) {
    for (let j = 0; j < 2 - pass; j++) {
      if (columnNorm(A, j) < columnNorm(A, j + 1)) {
        swapColumns(A, j, j + 1);
        swapColumns(V, j, j + 1);
        // Keep V proper: a swap flips handedness, so negate one column.
        for (let k = 0; k < 3; k++) { V[j * 3 + k] = -V[j * 3 + k]; A[j * 3 + k] = -A[j * 3 + k]; }
      }
    }
  }
}

function swapColumns(M: Float64Array, i: number, j: number): void {
  for (let k = 0; k < 3; k++) {
    const t = M[i * 3 + k];
    M[i * 3 + k] = M[j * 3 + k];
    M[j * 3 + k] = t;
  }
}

function columnNorm(M: Float64Array, j: number): number {
  return Math.hypot(M[j * 3], M[j * 3 + 1], M[j * 3 + 2]);
}

function writeProduct(out: mat3): void {
  for (let c = 0; c < 3; c++) {
    for (let r = 0; r < 3; r++) {
      out[c * 3 + r] = U[r] * V[c] + U[3 + r] * V[3 + c] + U[6 + r] * V[6 + c];
    }
  }
}
