// Matrices -> glTF node transforms. A key whose 3x3 block is R·diag(s) (the
// polar stretch is diagonal) is one TRS node; any other affine matrix (a
// shear, a stretch on turned axes) M = [A t; 0 1] splits exactly into two
// nested TRS nodes by A = U·Σ·Vᵀ: an outer helper node (translation t,
// rotation U, scale Σ) holding an inner node with rotation Vᵀ, so that the
// inner node's world matrix is the object's. U and V come from the polar
// decomposition A = R·S and the eigen-decomposition S = Q·Λ·Qᵀ (U = R·Q,
// V = Q, Σ = Λ, reflections kept as a negative Σ entry), both proper rotations.
// Consecutive frames choose among the 24 equivalent proper signed
// permutations of the columns the one closest to the previous frame, so the
// nodes turn smoothly between keyed frames.
// Invariants: composing the outputs gives the input to ~1e-14 relative.
// Cost: one polar and one 3x3 eigen decomposition plus 24 small products.
import { decomposeTransform, mat3FromQuat, quatFromMat3, symmetricEigen3 } from '../math';

/** A TRS node transform (quaternion x y z w). */
export interface Trs {
  t: Float64Array;
  q: Float64Array;
  s: Float64Array;
}

/** A new identity Trs. */
export function createTrs(): Trs {
  return { t: new Float64Array(3), q: Float64Array.of(0, 0, 0, 1), s: Float64Array.of(1, 1, 1) };
}

const T = new Float64Array(3);
const Q = new Float64Array(4);
const S = new Float64Array(9);
const R = new Float64Array(9);

/**
 * Off-diagonal stretch (relative to its largest entry) still taken as T·R·S:
 * scene files store 6 decimals, so a turned key carries ~1e-6 of rounding
 * noise; float32 glTF data cannot hold more than ~1e-7 anyway.
 */
export const TRS_TOLERANCE = 1e-5;

/**
 * Fills `out` with m's translation, polar rotation and the diagonal of its
 * polar stretch; returns whether m is T·R·S with S diagonal (the stretch's
 * off-diagonal entries below `tolerance` times its largest entry).
 */
export function toTrs(out: Trs, m: ArrayLike<number>, tolerance = TRS_TOLERANCE): boolean {
  decomposeTransform(T, Q, S, m as Float64Array);
  out.t.set(T);
  out.q.set(Q);
  out.s[0] = S[0]; out.s[1] = S[4]; out.s[2] = S[8];
  const big = Math.max(Math.abs(S[0]), Math.abs(S[4]), Math.abs(S[8]), 1e-300);
  const off = Math.max(Math.abs(S[1]), Math.abs(S[2]), Math.abs(S[5]));
  return off <= tolerance * big;
}

/** The 24 proper signed permutation matrices (3x3, column-major). */
const PERMS: Float64Array[] = buildPerms();

function buildPerms(): Float64Array[] {
  const out: Float64Array[] = [];
  const orders = [[0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]];
  for (const p of orders) {
    for (let signs = 0; signs < 8; signs++) {
      const m = new Float64Array(9);
      for (let c = 0; c < 3; c++) m[c * 3 + p[c]] = signs & (1 << c) ? -1 : 1;
      if (det3(m) > 0) out.push(m);
    }
  }
  return out;
}

function det3(m: ArrayLike<number>): number {
  return m[0] * (m[4] * m[8] - m[7] * m[5]) - m[3] * (m[1] * m[8] - m[7] * m[2]) + m[6] * (m[1] * m[5] - m[4] * m[2]);
}

/** out = a·b (3x3 column-major); out must not alias. */
function mul3(out: Float64Array, a: ArrayLike<number>, b: ArrayLike<number>): Float64Array {
  for (let c = 0; c < 3; c++) {
    for (let r = 0; r < 3; r++) out[c * 3 + r] = a[r] * b[c * 3] + a[3 + r] * b[c * 3 + 1] + a[6 + r] * b[c * 3 + 2];
  }
  return out;
}

/** The state a split carries from one frame to the next (the previous U and V). */
export interface SplitMemory {
  u: Float64Array | null;
  v: Float64Array | null;
}

const LAMBDA = new Float64Array(3);
const QV = new Float64Array(9);
const U0 = new Float64Array(9);
const UP = new Float64Array(9);
const VP = new Float64Array(9);
const BEST_U = new Float64Array(9);
const BEST_V = new Float64Array(9);

/**
 * Splits the affine m into `outer` (t, U, Σ) and `inner` (rotation Vᵀ only):
 * outer·inner = m. `memory` (updated) keeps consecutive frames continuous.
 */
export function splitNested(outer: Trs, inner: Trs, m: ArrayLike<number>, memory: SplitMemory): void {
  decomposeTransform(T, Q, S, m as Float64Array);
  mat3FromQuat(R, Q);
  symmetricEigen3(LAMBDA, QV, S);
  mul3(U0, R, QV);
  let best = Infinity;
  let bestPerm = PERMS[0];
  for (const p of PERMS) {
    mul3(UP, U0, p);
    mul3(VP, QV, p);
    const d = memory.u && memory.v ? distance(UP, memory.u) + distance(VP, memory.v) : p === PERMS[0] ? 0 : 1;
    if (d < best) {
      best = d;
      bestPerm = p;
      BEST_U.set(UP);
      BEST_V.set(VP);
    }
  }
  for (let i = 0; i < 3; i++) {
    let src = 0;
    for (let j = 0; j < 3; j++) if (bestPerm[i * 3 + j] !== 0) src = j;
    outer.s[i] = LAMBDA[src];
  }
  outer.t.set(T);
  quatFromMat3(outer.q, BEST_U);
  transpose3(VP, BEST_V);
  quatFromMat3(inner.q, VP);
  inner.t.fill(0);
  inner.s.fill(1);
  memory.u = Float64Array.from(BEST_U);
  memory.v = Float64Array.from(BEST_V);
}

function distance(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let d = 0;
  for (let i = 0; i < 9; i++) d += (a[i] - b[i]) ** 2;
  return d;
}

function transpose3(out: Float64Array, a: ArrayLike<number>): Float64Array {
  for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) out[c * 3 + r] = a[r * 3 + c];
  return out;
}

/** Aligns quaternion q with ref's hemisphere in place (q and -q are the same rotation). */
export function alignQuat(q: Float64Array, ref: ArrayLike<number>): Float64Array {
  if (q[0] * ref[0] + q[1] * ref[1] + q[2] * ref[2] + q[3] * ref[3] < 0) for (let i = 0; i < 4; i++) q[i] = -q[i];
  return q;
}
