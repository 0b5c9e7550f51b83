// 4x4 affine <-> translation, rotation, stretch; exact round trip to 1e-12.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { composeTransform, decomposeTransform, mat3f, mat4f, quatf, vec3f } from '../../src/math/index';
import { maxAbsDiff, mul3, rotationArb, rotationOfQuat, stretchArb, unitQuatArb } from './helpers';

function affine(m3: ArrayLike<number>, t: readonly number[]): Float64Array {
  const m = mat4f();
  for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) m[c * 4 + r] = m3[c * 3 + r];
  m[12] = t[0]; m[13] = t[1]; m[14] = t[2];
  return m;
}

const translationArb = fc.tuple(
  fc.double({ min: -1e3, max: 1e3, noNaN: true }), fc.double({ min: -1e3, max: 1e3, noNaN: true }),
  fc.double({ min: -1e3, max: 1e3, noNaN: true }));

describe('decomposeTransform / composeTransform', () => {
  it('round-trips to 1e-12 (relative) for rotations × stretches, mirrored and sheared', () => {
    fc.assert(
      fc.property(rotationArb, stretchArb(1e6), translationArb, fc.boolean(), (rot, { matrix: s }, t, mirror) => {
        const m3 = mul3(rot, s);
        if (mirror) for (let r = 0; r < 3; r++) m3[r] = -m3[r];
        const m = affine(m3, t);
        const T = vec3f(), Q = quatf(), S = mat3f();
        const iterations = decomposeTransform(T, Q, S, m);
        expect(iterations).toBeLessThanOrEqual(8);
        expect(Array.from(T)).toEqual(t);
        const out = mat4f();
        expect(composeTransform(out, T, Q, S)).toBe(out);
        const scale = Math.max(...Array.from(m, Math.abs));
        expect(maxAbsDiff(out, m)).toBeLessThanOrEqual(1e-12 * scale);
      }),
      { numRuns: 400 },
    );
  });

  it('recovers the parts it was built from (hand example with a shear)', () => {
    // A shear is not symmetric, so its rotation part is not the identity:
    // [[1, 1], [0, 1]] in the xy plane has R = rotation by −atan(1/2).
    const shear = [1, 0, 0, 1, 1, 0, 0, 0, 1];
    const m = affine(shear, [1, 2, 3]);
    const T = vec3f(), Q = quatf(), S = mat3f();
    decomposeTransform(T, Q, S, m);
    const half = -Math.atan(0.5) / 2;
    expect(maxAbsDiff(Q, [0, 0, Math.sin(half), Math.cos(half)])).toBeLessThanOrEqual(1e-15);
    const r5 = Math.sqrt(5);
    expect(maxAbsDiff(S, [2 / r5, 1 / r5, 0, 1 / r5, 3 / r5, 0, 0, 0, 1])).toBeLessThanOrEqual(1e-15);
    expect(maxAbsDiff(composeTransform(mat4f(), T, Q, S), m)).toBeLessThanOrEqual(1e-15);
  });

  it('composes exactly what it is given', () => {
    fc.assert(
      fc.property(unitQuatArb, stretchArb(1e3), translationArb, (q, { matrix: s }, t) => {
        const out = composeTransform(mat4f(), t, q, s);
        const expected = affine(mul3(rotationOfQuat(q), s), t);
        expect(maxAbsDiff(out, expected)).toBeLessThanOrEqual(1e-12 * Math.max(1, ...Array.from(s, Math.abs)));
        expect([out[3], out[7], out[11], out[15]]).toEqual([0, 0, 0, 1]);
      }),
    );
  });

  it('allows composing into a matrix that is then decomposed in place', () => {
    // Outputs of different shapes cannot alias inputs; check reuse of buffers.
    const m = affine([0, 2, 0, -3, 0, 0, 0, 0, 4], [5, 6, 7]);
    const T = vec3f(), Q = quatf(), S = mat3f();
    decomposeTransform(T, Q, S, m);
    composeTransform(m, T, Q, S);
    expect(maxAbsDiff(m, affine([0, 2, 0, -3, 0, 0, 0, 0, 4], [5, 6, 7]))).toBeLessThanOrEqual(1e-15);
    expect(maxAbsDiff(S, [2, 0, 0, 0, 3, 0, 0, 0, 4])).toBeLessThanOrEqual(1e-14);
  });
});
