// Shared generators and checks for the math tests: fast-check arbitraries for
// rotations and symmetric positive stretches of a chosen condition number, and
// small matrix helpers written independently of src/math.
import fc from 'fast-check';

export type M3 = Float64Array;

/** Column-major product a·b of 3x3 matrices. */
export function mul3(a: ArrayLike<number>, b: ArrayLike<number>): M3 {
  const out = new Float64Array(9);
  for (let c = 0; c < 3; c++) {
    for (let r = 0; r < 3; r++) {
      let s = 0;
      for (let k = 0; k < 3; k++) s += a[k * 3 + r] * b[c * 3 + k];
      out[c * 3 + r] = s;
    }
  }
  return out;
}

export function transpose3(a: ArrayLike<number>): M3 {
  const out = new Float64Array(9);
  for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) out[c * 3 + r] = a[r * 3 + c];
  return out;
}

export function det3(m: ArrayLike<number>): number {
  return m[0] * (m[4] * m[8] - m[5] * m[7]) - m[3] * (m[1] * m[8] - m[2] * m[7]) + m[6] * (m[1] * m[5] - m[2] * m[4]);
}

export function frob(a: ArrayLike<number>): number {
  let s = 0;
  for (let i = 0; i < a.length; i++) s += a[i] * a[i];
  return Math.sqrt(s);
}

export function maxAbsDiff(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let d = 0;
  for (let i = 0; i < a.length; i++) d = Math.max(d, Math.abs(a[i] - b[i]));
  return d;
}

/** Rotation matrix (column-major) about a unit axis by angle (Rodrigues). */
export function axisAngle3(axis: readonly number[], angle: number): M3 {
  const n = Math.hypot(axis[0], axis[1], axis[2]);
  const x = axis[0] / n, y = axis[1] / n, z = axis[2] / n;
  const c = Math.cos(angle), s = Math.sin(angle), t = 1 - c;
  return new Float64Array([
    t * x * x + c, t * x * y + s * z, t * x * z - s * y,
    t * x * y - s * z, t * y * y + c, t * y * z + s * x,
    t * x * z + s * y, t * y * z - s * x, t * z * z + c,
  ]);
}

/** A unit quaternion drawn uniformly-ish from 4 normals; never near zero. */
export const unitQuatArb = fc
  .tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }))
  .filter(([x, y, z, w]) => Math.hypot(x, y, z, w) > 0.1)
  .map(([x, y, z, w]) => {
    const n = Math.hypot(x, y, z, w);
    return new Float64Array([x / n, y / n, z / n, w / n]);
  });

/** Rotation matrix of a unit quaternion (independent of src/math). */
export function rotationOfQuat(q: ArrayLike<number>): M3 {
  const [x, y, z, w] = [q[0], q[1], q[2], q[3]];
  return new Float64Array([
    1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y),
    2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x),
    2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y),
  ]);
}

export const rotationArb = unitQuatArb.map(rotationOfQuat);

/**
 * Symmetric positive stretch V·diag(σ)·Vᵀ with σ = s·(1, κ^u, κ), κ log-uniform
 * in [1, maxCondition], u uniform, s a log-uniform overall scale in [1e-3, 1e3].
 */
export function stretchArb(maxCondition: number) {
  return fc
    .record({
      v: rotationArb,
      logK: fc.double({ min: 0, max: Math.log10(maxCondition), noNaN: true }),
      u: fc.double({ min: 0, max: 1, noNaN: true }),
      logScale: fc.double({ min: -3, max: 3, noNaN: true }),
      order: fc.integer({ min: 0, max: 5 }),
    })
    .map(({ v, logK, u, logScale, order }) => {
      const k = 10 ** logK;
      const s = 10 ** logScale;
      const sig = [s, s * k ** u, s * k];
      const perm = [[0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]][order];
      const d = new Float64Array([sig[perm[0]], 0, 0, 0, sig[perm[1]], 0, 0, 0, sig[perm[2]]]);
      return { matrix: mul3(mul3(v, d), transpose3(v)), condition: k, sigma: sig };
    });
}

/** Reflection through the plane with unit normal n: I − 2nnᵀ. */
export function reflection3(n: readonly number[]): M3 {
  const l = Math.hypot(n[0], n[1], n[2]);
  const x = n[0] / l, y = n[1] / l, z = n[2] / l;
  return new Float64Array([
    1 - 2 * x * x, -2 * x * y, -2 * x * z,
    -2 * x * y, 1 - 2 * y * y, -2 * y * z,
    -2 * x * z, -2 * y * z, 1 - 2 * z * z,
  ]);
}
