// The rotation-only SVD behind polarDecompose's singular fallback, called
// directly for the cases polarDecompose screens out before reaching it.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { polarRotationBySvd } from '../../src/math/svd';
import { det3, maxAbsDiff, mul3, rotationArb, stretchArb, transpose3 } from './helpers';

function isSymmetric(a: ArrayLike<number>, tol: number): boolean {
  return Math.abs(a[1] - a[3]) <= tol && Math.abs(a[2] - a[6]) <= tol && Math.abs(a[5] - a[7]) <= tol;
}

describe('polarRotationBySvd', () => {
  it('gives the identity for the zero matrix', () => {
    const R = new Float64Array(9);
    expect(polarRotationBySvd(R, new Float64Array(9))).toBeGreaterThanOrEqual(1);
    expect(Array.from(R)).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
  });

  it('keeps R proper for a mirror and puts the sign on the least-stretched axis', () => {
    const m = new Float64Array([3, 0, 0, 0, 2, 0, 0, 0, -1]);
    const R = new Float64Array(9);
    polarRotationBySvd(R, m);
    expect(det3(R)).toBeCloseTo(1, 14);
    expect(maxAbsDiff(mul3(transpose3(R), m), [3, 0, 0, 0, 2, 0, 0, 0, -1])).toBeLessThanOrEqual(1e-15);
  });

  it('gives Rᵀm symmetric for rotations × stretches, mirrored or not, in place', () => {
    fc.assert(
      fc.property(rotationArb, stretchArb(1e16), fc.boolean(), (rot, { matrix: s }, mirror) => {
        const m = mul3(rot, s);
        if (mirror) for (let r = 0; r < 3; r++) m[6 + r] = -m[6 + r];
        const R = Float64Array.from(m);
        polarRotationBySvd(R, R);
        expect(Math.abs(det3(R) - 1)).toBeLessThanOrEqual(1e-14);
        const scale = Math.max(...Array.from(m, Math.abs));
        expect(isSymmetric(mul3(transpose3(R), m), 1e-14 * scale)).toBe(true);
      }),
    );
  });
});
