// Cubic splines for translations and stretches, elementwise over `out.length`
// components (a vec3, a 9-entry stretch matrix, anything array-like):
// - the handout's uniform Catmull-Rom in its basis-matrix form,
// - the time-aware form for unevenly spaced keys: a per-frame tangent at each
//   key, (hNext·d0 + hPrev·d1)/(hPrev + hNext) with d0, d1 the secant
//   velocities of the neighbouring segments, fed to a cubic Hermite segment.
// With even spacing h the two agree (to rounding): the tangent is then
// (pNext − pPrev)/(2h) per frame, i.e. the handout's ½(P_{i+1} − P_{i−1}) per
// segment. End rule (the handout's duplicated end key): at the first key pass
// pPrev = p and hPrev = hNext, at the last key pNext = p and hNext = hPrev;
// that gives half the adjacent secant, as the uniform form with a duplicated
// control point does. Invariants: inputs are read before `out` is written at
// each index, so `out` may alias any input; durations must be > 0.
// Cost: O(n) for n components, no allocation.

type Out = { [index: number]: number; readonly length: number };
type In = ArrayLike<number>;

/** The handout's Catmull-Rom basis matrix (rows: 1, t, t², t³), scaled by ½. */
export const CATMULL_ROM_BASIS: readonly number[] = [
  0, 2, 0, 0,
  -1, 0, 1, 0,
  2, -5, 4, -1,
  -1, 3, -3, 1,
];

/**
 * Uniform Catmull-Rom P(t) = ½·[1 t t² t³]·B·[p0 p1 p2 p3]ᵀ over the segment
 * p1 → p2, t ∈ [0, 1]; P(0) = p1, P(1) = p2.
 */
export function catmullRomUniform<T extends Out>(out: T, p0: In, p1: In, p2: In, p3: In, t: number): T {
  const t2 = t * t;
  const t3 = t2 * t;
  const B = CATMULL_ROM_BASIS;
  const w0 = 0.5 * (B[0] + t * B[4] + t2 * B[8] + t3 * B[12]);
  const w1 = 0.5 * (B[1] + t * B[5] + t2 * B[9] + t3 * B[13]);
  const w2 = 0.5 * (B[2] + t * B[6] + t2 * B[10] + t3 * B[14]);
  const w3 = 0.5 * (B[3] + t * B[7] + t2 * B[11] + t3 * B[15]);
  for (let i = 0; i < out.length; i++) {
    out[i] = w0 * p0[i] + w1 * p1[i] + w2 * p2[i] + w3 * p3[i];
  }
  return out;
}

/**
 * Time-aware Catmull-Rom tangent (velocity per frame) at key `p`, with the
 * previous key `hPrev` frames before and the next `hNext` frames after:
 * (hNext·d0 + hPrev·d1)/(hPrev + hNext), d0 = (p − pPrev)/hPrev,
 * d1 = (pNext − p)/hNext. End keys (the handout's duplicated key): at the
 * first key pass pPrev = p, hPrev = hNext; at the last pNext = p, hNext = hPrev.
 */
export function catmullRomTangent<T extends Out>(out: T, pPrev: In, p: In, pNext: In, hPrev: number, hNext: number): T {
  const inv = 1 / (hPrev + hNext);
  const a = hNext / hPrev;
  const b = hPrev / hNext;
  for (let i = 0; i < out.length; i++) {
    const pi = p[i];
    out[i] = (a * (pi - pPrev[i]) + b * (pNext[i] - pi)) * inv;
  }
  return out;
}

/**
 * Cubic Hermite segment of duration `h` frames from p0 (velocity v0 per frame)
 * to p1 (velocity v1), at t ∈ [0, 1] of the way through.
 */
export function hermite<T extends Out>(out: T, p0: In, v0: In, p1: In, v1: In, h: number, t: number): T {
  const t2 = t * t;
  const t3 = t2 * t;
  const h00 = 2 * t3 - 3 * t2 + 1;
  const h10 = (t3 - 2 * t2 + t) * h;
  const h01 = 3 * t2 - 2 * t3;
  const h11 = (t3 - t2) * h;
  for (let i = 0; i < out.length; i++) {
    out[i] = h00 * p0[i] + h10 * v0[i] + h01 * p1[i] + h11 * v1[i];
  }
  return out;
}

/** Elementwise (1 − t)·a + t·b over `out.length` components (exact at t = 0 and 1). */
export function lerpArray<T extends Out>(out: T, a: In, b: In, t: number): T {
  for (let i = 0; i < out.length; i++) {
    out[i] = (1 - t) * a[i] + t * b[i];
  }
  return out;
}
