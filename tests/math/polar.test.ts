// Polar decomposition (design.md 3.1): R proper rotation, S symmetric,
// R·S = m, reflection into S through the least-stretched axis, no NaN on
// singular input, ≤ 8 scaled Newton iterations up to condition number 1e8.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { mat3f, polarDecompose, polarDecomposeUnscaled, symmetricEigen3, vec3f } from '../../src/math/index';
import { det3, frob, maxAbsDiff, mul3, reflection3, rotationArb, stretchArb, transpose3 } from './helpers';

/** ‖R·S − m‖F ≤ RESIDUAL·‖m‖F (about 450 ulp; measured ~1e-15 up to κ = 1e8). */
const RESIDUAL = 1e-13;
/** ‖RᵀR − I‖max and |det R − 1|. */
const ORTHO = 1e-13;

function checkPolar(m: ArrayLike<number>, R: ArrayLike<number>, S: ArrayLike<number>): void {
  for (let i = 0; i < 9; i++) {
    expect(Number.isFinite(R[i]) && Number.isFinite(S[i])).toBe(true);
  }
  const rtr = mul3(transpose3(R), R);
  expect(maxAbsDiff(rtr, [1, 0, 0, 0, 1, 0, 0, 0, 1])).toBeLessThanOrEqual(ORTHO);
  expect(Math.abs(det3(R) - 1)).toBeLessThanOrEqual(ORTHO);
  for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) expect(S[c * 3 + r]).toBe(S[r * 3 + c]);
  const residual = frob(mul3(R, S).map((v, i) => v - m[i]));
  expect(residual).toBeLessThanOrEqual(RESIDUAL * frob(m) + 1e-300);
}

function decompose(m: ArrayLike<number>, fn = polarDecompose) {
  const R = mat3f(), S = mat3f();
  const iterations = fn(R, S, mat3f(m));
  return { R, S, iterations };
}

describe('polarDecompose', () => {
  it('returns the identity split of the identity in one iteration', () => {
    const { R, S, iterations } = decompose([1, 0, 0, 0, 1, 0, 0, 0, 1]);
    expect(Array.from(R)).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
    expect(Array.from(S)).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
    expect(iterations).toBe(1);
  });

  it('splits a rotation times a diagonal stretch exactly (hand example)', () => {
    // 90° about z times diag(2, 3, 4): R = Rz(90°), S = diag(2, 3, 4).
    const m = [0, 2, 0, -3, 0, 0, 0, 0, 4];
    const { R, S } = decompose(m);
    expect(maxAbsDiff(R, [0, 1, 0, -1, 0, 0, 0, 0, 1])).toBeLessThanOrEqual(1e-15);
    expect(maxAbsDiff(S, [2, 0, 0, 0, 3, 0, 0, 0, 4])).toBeLessThanOrEqual(1e-14);
  });

  it('holds R·S = m, det R = +1, S symmetric positive, ≤ 8 iterations for condition 1..1e8', () => {
    fc.assert(
      fc.property(rotationArb, stretchArb(1e8), (rot, { matrix: s, condition }) => {
        const m = mul3(rot, s);
        const { R, S, iterations } = decompose(m);
        checkPolar(m, R, S);
        expect(iterations).toBeLessThanOrEqual(8);
        const values = vec3f();
        symmetricEigen3(values, mat3f(), S);
        expect(values[0]).toBeGreaterThan(0);
        // The factors themselves are as accurate as their conditioning allows.
        if (condition <= 1e4) expect(maxAbsDiff(R, rot)).toBeLessThanOrEqual(1e-10);
      }),
      { numRuns: 600 },
    );
  });

  it('puts the reflection of a mirrored m into S through the least-stretched axis', () => {
    fc.assert(
      fc.property(rotationArb, stretchArb(1e8), rotationArb, (rot, { matrix: s, sigma }, n) => {
        const m = mul3(mul3(rot, reflection3([n[0], n[1], n[2]])), s);
        expect(det3(m)).toBeLessThan(0);
        const { R, S, iterations } = decompose(m);
        checkPolar(m, R, S);
        expect(iterations).toBeLessThanOrEqual(8);
        const values = vec3f();
        symmetricEigen3(values, mat3f(), S);
        const sorted = [...sigma].sort((a, b) => a - b);
        // Eigenvalues of S: (−σmin, σmid, σmax), to the accuracy ε·σmax allows.
        const tol = 1e-12 * sorted[2];
        expect(Math.abs(values[0] + sorted[0])).toBeLessThanOrEqual(tol);
        expect(Math.abs(values[1] - sorted[1])).toBeLessThanOrEqual(tol);
        expect(Math.abs(values[2] - sorted[2])).toBeLessThanOrEqual(tol);
      }),
      { numRuns: 400 },
    );
  });

  it('mirrors a pure reflection into S along its normal', () => {
    // diag(1, -1, 1) = I · diag(1, -1, 1) is one valid answer; any R·S with
    // S having eigenvalues (−1, 1, 1) is. Here the least axis is ambiguous.
    const m = [1, 0, 0, 0, -1, 0, 0, 0, 1];
    const { R, S } = decompose(m);
    checkPolar(m, R, S);
    const values = vec3f();
    symmetricEigen3(values, mat3f(), S);
    expect(maxAbsDiff(values, [-1, 1, 1])).toBeLessThanOrEqual(1e-15);
  });

  it('gives no NaN for singular m: a zero scale, rank 1, all zero', () => {
    fc.assert(
      fc.property(rotationArb, rotationArb, fc.double({ min: 1e-3, max: 1e3, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }), fc.integer({ min: 1, max: 2 }), (rot, v, a, b, rank) => {
          const d = [a, 0, 0, 0, rank === 2 ? a * b : 0, 0, 0, 0, 0];
          const m = mul3(mul3(rot, mul3(v, d)), transpose3(v));
          const { R, S } = decompose(m);
          checkPolar(m, R, S);
        }),
      { numRuns: 400 },
    );
    const zero = decompose([0, 0, 0, 0, 0, 0, 0, 0, 0]);
    expect(Array.from(zero.R)).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
    expect(Array.from(zero.S)).toEqual([0, 0, 0, 0, 0, 0, 0, 0, 0]);
    expect(zero.iterations).toBe(0);
  });

  it('handles exactly singular integer matrices and rank-1 outer products', () => {
    const cases = [
      [1, 2, 3, 2, 4, 6, 3, 6, 9], // rank 1, symmetric
      [1, 0, 0, 0, 0, 0, 0, 0, 0], // rank 1 along x
      [0, 0, 0, 0, 0, 5, 0, 0, 0], // rank 1, off-axis column
      [0, 0, 0, 0, 0, 0, 7, -1, 2], // only the last column
      [1, 0, 0, 0, 1, 0, 0, 0, 0], // rank 2, a zero scale
      [0, 0, 1, 0, -1, 0, 0, 0, 0], // rank 2 with a turn
      [1, 4, 7, 2, 5, 8, 3, 6, 9], // rank 2, dense
    ];
    for (const m of cases) {
      const { R, S } = decompose(m);
      checkPolar(m, R, S);
    }
  });

  it('falls back cleanly past the Newton range (condition 1e12..1e20)', () => {
    fc.assert(
      fc.property(rotationArb, stretchArb(1e20).filter((s) => s.condition > 1e12), (rot, { matrix: s }) => {
        const m = mul3(rot, s);
        const { R, S } = decompose(m);
        checkPolar(m, R, S);
      }),
      { numRuns: 200 },
    );
  });

  it('allows out to alias the input and returns the iteration count', () => {
    const m = mat3f([0, 2, 0, -3, 0, 0, 0, 0, 4]);
    const S = mat3f();
    const n = polarDecompose(m, S, m);
    expect(Number.isInteger(n)).toBe(true);
    expect(maxAbsDiff(m, [0, 1, 0, -1, 0, 0, 0, 0, 1])).toBeLessThanOrEqual(1e-15);
    const m2 = mat3f([0, 2, 0, -3, 0, 0, 0, 0, 4]);
    const R = mat3f();
    polarDecompose(R, m2, m2);
    expect(maxAbsDiff(m2, [2, 0, 0, 0, 3, 0, 0, 0, 4])).toBeLessThanOrEqual(1e-14);
    expect(maxAbsDiff(R, [0, 1, 0, -1, 0, 0, 0, 0, 1])).toBeLessThanOrEqual(1e-15);
  });
});

describe('polarDecomposeUnscaled (the original framework’s peer)', () => {
  it('meets the same contract but needs many more iterations when ill-conditioned', () => {
    fc.assert(
      fc.property(rotationArb, stretchArb(1e8), (rot, { matrix: s }) => {
        const m = mul3(rot, s);
        const { R, S, iterations } = decompose(m, polarDecomposeUnscaled);
        checkPolar(m, R, S);
        expect(iterations).toBeLessThanOrEqual(100);
      }),
      { numRuns: 200 },
    );
    // diag(1e8, 1, 1): the unscaled iteration halves the large singular value
    // each step (≈ log2(1e8) ≈ 27 steps), the scaled one takes ≤ 8.
    const m = [1e8, 0, 0, 0, 1, 0, 0, 0, 1];
    const unscaled = decompose(m, polarDecomposeUnscaled).iterations;
    const scaled = decompose(m).iterations;
    expect(unscaled).toBeGreaterThanOrEqual(20);
    expect(scaled).toBeLessThanOrEqual(8);
  });
});
