// Symmetric 3x3 eigen-decomposition by the cyclic Jacobi method.
// Invariants: eigenvalues come back ascending, eigenvectors are the columns of
// a proper rotation V (det +1) with A = V·diag(λ)·Vᵀ; only the symmetric part
// of the input is read. Cost: a few sweeps of 3 rotations (≈ 6 sweeps worst
// case in double precision), no allocation.
import type { mat3, ReadonlyMat3, vec3 } from 'gl-matrix';

const A = new Float64Array(9);
const V = new Float64Array(9);
const PAIRS = [0, 1, 0, 2, 1, 2];
const MAX_SWEEPS = 50;

/**
 * Eigenvalues (ascending, into `outValues`) and eigenvectors (columns of
 * `outVectors`, right-handed) of the symmetric part of `a`. Returns the number
 * of sweeps used. `outVectors` may alias `a`.
 */
export function symmetricEigen3(outValues: vec3, outVectors: mat3, a: ReadonlyMat3): number {
  for (let c = 0; c < 3; c++) {
    for (let r = 0; r < 3; r++) A[c * 3 + r] = 0.5 * (a[c * 3 + r] + a[r * 3 + c]);
  }
  V.fill(0);
  V[0] = V[4] = V[8] = 1;
  let sweeps = 0;
  while (sweeps < MAX_SWEEPS && !isDiagonal()) {
    for (let k = 0; k < 6; k += 2) rotate(PAIRS[k], PAIRS[k + 1]);
    sweeps++;
  }
  sortAscending(outValues, outVectors);
  return sweeps;
}

function isDiagonal(): boolean {
  const off = A[3] * A[3] + A[6] * A[6] + A[7] * A[7];
  const diag = A[0] * A[0] + A[4] * A[4] + A[8] * A[8];
  return off <= 1e-32 * diag || off === 0;
}

/** One Jacobi rotation zeroing A[p][q] (Numerical Recipes' update). */
function rotate(p: number, q: number): void {
  const apq = A[q * 3 + p];
  if (apq === 0) return;
  const theta = (A[q * 3 + q] - A[p * 3 + p]) / (2 * apq);
  const t = (theta >= 0 ? 1 : -1) / (Math.abs(theta) + Math.hypot(1, theta));
  const c = 1 / Math.hypot(1, t);
  const s = t * c;
  A[p * 3 + p] -= t * apq;
  A[q * 3 + q] += t * apq;
  A[q * 3 + p] = A[p * 3 + q] = 0;
  const r = 3 - p - q;
  const arp = A[p * 3 + r];
  const arq = A[q * 3 + r];
  A[p * 3 + r] = A[r * 3 + p] = c * arp - s * arq;
  A[q * 3 + r] = A[r * 3 + q] = s * arp + c * arq;
  for (let k = 0; k < 3; k++) {
    const vkp = V[p * 3 + k];
    const vkq = V[q * 3 + k];
    V[p * 3 + k] = c * vkp - s * vkq;
    V[q * 3 + k] = s * vkp + c * vkq;
  }
}

function sortAscending(outValues: vec3, outVectors: mat3): void {
  let i0 = 0, i1 = 4, i2 = 8; // diagonal offsets, sorted by value below
  let t: number;
  if (A[i0] > A[i1]) { t = i0; i0 = i1; i1 = t; }
  if (A[i1] > A[i2]) { t = i1; i1 = i2; i2 = t; }
  if (A[i0] > A[i1]) { t = i0; i0 = i1; i1 = t; }
  const c0 = i0 / 4, c1 = i1 / 4, c2 = i2 / 4;
  // An odd permutation flips handedness; negate the last column to keep det +1.
  const even = (c0 === 0 && c1 === 1) || (c0 === 1 && c1 === 2) || (c0 === 2 && c1 === 0);
  const sign = even ? 1 : -1;
  outValues[0] = A[i0];
  outValues[1] = A[i1];
  outValues[2] = A[i2];
  for (let k = 0; k < 3; k++) {
    const v0 = V[c0 * 3 + k], v1 = V[c1 * 3 + k], v2 = V[c2 * 3 + k];
    outVectors[k] = v0;
    outVectors[3 + k] = v1;
    outVectors[6 + k] = sign * v2;
  }
}
