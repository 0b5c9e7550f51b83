// 2x2 polar decomposition and polar blending (column-major [m00, m10, m01, m11]).
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { mat2FromRows, polarDecompose2, polarInterpolate2, rotation2 } from '../../src/math/index';
import { maxAbsDiff } from './helpers';

function mul2(a: ArrayLike<number>, b: ArrayLike<number>): Float64Array {
  return Float64Array.of(a[0] * b[0] + a[2] * b[1], a[1] * b[0] + a[3] * b[1], a[0] * b[2] + a[2] * b[3], a[1] * b[2] + a[3] * b[3]);
}

const entry = fc.double({ min: -10, max: 10, noNaN: true });
const mat2Arb = fc.tuple(entry, entry, entry, entry).map((e) => Float64Array.from(e));

describe('polarDecompose2', () => {
  it('gives a rotation R, symmetric S, R·S = m, the reflection on the least-stretched axis', () => {
    fc.assert(
      fc.property(mat2Arb, (m) => {
        const R = new Float64Array(4), S = new Float64Array(4);
        const theta = polarDecompose2(R, S, m);
        expect(theta).toBeGreaterThan(-Math.PI - 1e-15);
        expect(theta).toBeLessThanOrEqual(Math.PI);
        expect(maxAbsDiff(R, rotation2(new Float64Array(4), theta))).toBe(0);
        expect(S[1]).toBe(S[2]);
        const scale = Math.max(1, ...Array.from(m, Math.abs));
        expect(maxAbsDiff(mul2(R, S), m)).toBeLessThanOrEqual(1e-14 * scale);
        // Eigenvalues of S: the larger is ≥ 0, and the larger magnitude.
        const tr = S[0] + S[3], det = S[0] * S[3] - S[1] * S[1];
        const disc = Math.sqrt(Math.max(0, tr * tr / 4 - det));
        const hi = tr / 2 + disc, lo = tr / 2 - disc;
        expect(hi).toBeGreaterThanOrEqual(-1e-14 * scale);
        expect(Math.abs(hi)).toBeGreaterThanOrEqual(Math.abs(lo) - 1e-12 * scale);
        if (m[0] * m[3] - m[1] * m[2] >= 0) expect(lo).toBeGreaterThanOrEqual(-1e-13 * scale);
      }),
    );
  });

  it('hand values: 90° turn, mirror in x, zero; outputs may alias the input', () => {
    const R = new Float64Array(4), S = new Float64Array(4);
    expect(polarDecompose2(R, S, mat2FromRows(new Float64Array(4), 0, -1, 1, 0))).toBe(Math.PI / 2);
    expect(maxAbsDiff(S, [1, 0, 0, 1])).toBeLessThanOrEqual(1e-16);
    // diag(−2, 1): the reflection stays on the least-stretched axis y.
    const a = polarDecompose2(R, S, [-2, 0, 0, 1]);
    expect(a).toBe(Math.PI);
    expect(maxAbsDiff(S, [2, 0, 0, -1])).toBeLessThanOrEqual(1e-15);
    expect(polarDecompose2(R, S, [0, 0, 0, 0])).toBe(0);
    expect(polarDecompose2(R, S, [-0, 0, 0, -0])).toBe(0);
    const m = mat2FromRows(new Float64Array(4), 1, 1, 0, 1);
    polarDecompose2(m, S, m);
    expect(maxAbsDiff(m, [2 / Math.sqrt(5), -1 / Math.sqrt(5), 1 / Math.sqrt(5), 2 / Math.sqrt(5)])).toBeLessThanOrEqual(1e-16);
    const m2 = mat2FromRows(new Float64Array(4), 1, 1, 0, 1);
    polarDecompose2(R, m2, m2);
    expect(maxAbsDiff(m2, [2 / Math.sqrt(5), 1 / Math.sqrt(5), 1 / Math.sqrt(5), 3 / Math.sqrt(5)])).toBeLessThanOrEqual(1e-15);
  });
});

describe('polarInterpolate2 / mat2FromRows / rotation2', () => {
  it('hits both poses at the ends and aliases', () => {
    fc.assert(
      fc.property(mat2Arb, mat2Arb, fc.double({ min: 0, max: 1, noNaN: true }), (m0, m1, t) => {
        const scale = Math.max(1, ...Array.from(m0, Math.abs), ...Array.from(m1, Math.abs));
        const out = new Float64Array(4);
        polarInterpolate2(out, m0, m1, 0);
        expect(maxAbsDiff(out, m0)).toBeLessThanOrEqual(1e-14 * scale);
        polarInterpolate2(out, m0, m1, 1);
        expect(maxAbsDiff(out, m1)).toBeLessThanOrEqual(1e-14 * scale);
        polarInterpolate2(out, m0, m1, t);
        const alias = Float64Array.from(m0);
        polarInterpolate2(alias, alias, m1, t);
        expect(Array.from(alias)).toEqual(Array.from(out));
      }),
    );
  });

  it('turns the short way, and counterclockwise for exactly a half turn', () => {
    const out = new Float64Array(4);
    // 170° to −170°: the short way is through 180°.
    const a = polarInterpolate2(out, rotation2(new Float64Array(4), (170 * Math.PI) / 180),
      rotation2(new Float64Array(4), (-170 * Math.PI) / 180), 0.5);
    expect(Math.abs(Math.cos(a) + 1)).toBeLessThanOrEqual(1e-15);
    const b = polarInterpolate2(out, [1, 0, 0, 1], [-1, 0, 0, -1], 0.5);
    expect(b).toBe(Math.PI / 2);
    expect(Array.from(mat2FromRows(new Float64Array(4), 1, 2, 3, 4))).toEqual([1, 3, 2, 4]);
    const r = new Float64Array(4);
    expect(rotation2(r, 0)).toBe(r);
    expect(mat2FromRows(r, 1, 2, 3, 4)).toBe(r);
  });
});
