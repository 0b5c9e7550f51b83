// Symmetric 3x3 Jacobi eigen-decomposition: ascending values, right-handed
// orthonormal vectors, A·V = V·Λ.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { mat3f, symmetricEigen3, vec3f } from '../../src/math/index';
import { det3, maxAbsDiff, mul3, rotationArb, transpose3 } from './helpers';

const valueArb = fc.double({ min: -1e3, max: 1e3, noNaN: true });

describe('symmetricEigen3', () => {
  it('recovers V·diag(λ)·Vᵀ: ascending values, proper orthonormal vectors, A·V = V·Λ', () => {
    fc.assert(
      fc.property(rotationArb, valueArb, valueArb, valueArb, (v, a, b, c) => {
        const A = mul3(mul3(v, [a, 0, 0, 0, b, 0, 0, 0, c]), transpose3(v));
        const values = vec3f(), vectors = mat3f();
        const sweeps = symmetricEigen3(values, vectors, A);
        expect(sweeps).toBeLessThanOrEqual(10);
        const scale = Math.max(1, Math.abs(a), Math.abs(b), Math.abs(c));
        expect(maxAbsDiff(values, [a, b, c].sort((x, y) => x - y))).toBeLessThanOrEqual(1e-12 * scale);
        expect(values[0]).toBeLessThanOrEqual(values[1]);
        expect(values[1]).toBeLessThanOrEqual(values[2]);
        expect(maxAbsDiff(mul3(transpose3(vectors), vectors), [1, 0, 0, 0, 1, 0, 0, 0, 1])).toBeLessThanOrEqual(1e-14);
        expect(det3(vectors)).toBeCloseTo(1, 13);
        const lambda = [values[0], 0, 0, 0, values[1], 0, 0, 0, values[2]];
        expect(maxAbsDiff(mul3(A, vectors), mul3(vectors, lambda))).toBeLessThanOrEqual(1e-12 * scale);
      }),
      { numRuns: 300 },
    );
  });

  it('hand example: [[2, 1, 0], [1, 2, 0], [0, 0, 5]] has eigenvalues 1, 3, 5', () => {
    const values = vec3f(), vectors = mat3f();
    symmetricEigen3(values, vectors, [2, 1, 0, 1, 2, 0, 0, 0, 5]);
    expect(maxAbsDiff(values, [1, 3, 5])).toBeLessThanOrEqual(1e-15);
    // Least eigenvector ±(1, −1, 0)/√2.
    expect(Math.abs(vectors[0] * vectors[1] + 0.5)).toBeLessThanOrEqual(1e-15);
    // A diagonal input needs no sweep.
    expect(symmetricEigen3(values, vectors, [3, 0, 0, 0, 1, 0, 0, 0, 2])).toBe(0);
    expect(Array.from(values)).toEqual([1, 2, 3]);
  });

  it('reads only the symmetric part and allows outVectors to alias the input', () => {
    const A = mat3f([2, 1, 0, 1, 2, 0, 0, 0, 5]);
    const expected = mat3f();
    symmetricEigen3(vec3f(), expected, A);
    const skewed = mat3f([2, 3, 0, -1, 2, 0, 0, 0, 5]); // same symmetric part
    const values = vec3f();
    symmetricEigen3(values, skewed, skewed);
    expect(Array.from(skewed)).toEqual(Array.from(expected));
    expect(maxAbsDiff(values, [1, 3, 5])).toBeLessThanOrEqual(1e-15);
  });
});
