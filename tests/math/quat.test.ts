// Quaternions [x, y, z, w]: matrix conversion, product, inverse, log/exp,
// alignment and slerp (shortest path, unit, constant speed, tiny angles).
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  mat3f, mat3FromQuat, quatAlign, quatExp, quatf, quatFromMat3, quatInvert, quatLog, quatMultiply, sinc, slerp,
  slerpDirect,
} from '../../src/math/index';
import { axisAngle3, maxAbsDiff, mul3, rotationOfQuat, unitQuatArb } from './helpers';

const TOL = 1e-14;

/** Rotation angle (radians, in [0, π]) between the rotations of unit a and b. */
function rotationAngle(a: ArrayLike<number>, b: ArrayLike<number>): number {
  const d = Math.abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
  return 2 * Math.acos(Math.min(1, d));
}

function sameRotation(a: ArrayLike<number>, b: ArrayLike<number>, tol: number): boolean {
  return Math.min(maxAbsDiff(a, b), maxAbsDiff(a, Array.from(b, (v) => -v))) <= tol;
}

describe('quatFromMat3 / mat3FromQuat', () => {
  it('round-trips every rotation, every Shepperd branch, with w ≥ 0', () => {
    fc.assert(
      fc.property(unitQuatArb, (q) => {
        const out = quatf();
        expect(quatFromMat3(out, rotationOfQuat(q))).toBe(out);
        expect(sameRotation(out, q, 1e-14)).toBe(true);
        expect(out[3]).toBeGreaterThanOrEqual(0);
        const m = mat3f();
        expect(mat3FromQuat(m, out)).toBe(m);
        expect(maxAbsDiff(m, rotationOfQuat(q))).toBeLessThanOrEqual(1e-14);
      }),
      { numRuns: 500 },
    );
    // 180° turns exercise the x, y and z branches (trace = −1).
    for (const [axis, expected] of [[[1, 0, 0], [1, 0, 0, 0]], [[0, 1, 0], [0, 1, 0, 0]], [[0, 0, 1], [0, 0, 1, 0]]]) {
      const q = quatFromMat3(quatf(), axisAngle3(axis, Math.PI));
      expect(sameRotation(q, expected, 1e-15)).toBe(true);
    }
  });

  it('matches the hand example: 90° about z', () => {
    const q = quatFromMat3(quatf(), [0, 1, 0, -1, 0, 0, 0, 0, 1]);
    expect(maxAbsDiff(q, [0, 0, Math.SQRT1_2, Math.SQRT1_2])).toBeLessThanOrEqual(2.3e-16);
    expect(maxAbsDiff(mat3FromQuat(mat3f(), q), [0, 1, 0, -1, 0, 0, 0, 0, 1])).toBeLessThanOrEqual(1e-15);
  });

  it('normalises a non-unit quaternion and maps zero to the identity', () => {
    expect(maxAbsDiff(mat3FromQuat(mat3f(), [0, 0, 2, 2]), [0, 1, 0, -1, 0, 0, 0, 0, 1])).toBeLessThanOrEqual(1e-15);
    expect(Array.from(mat3FromQuat(mat3f(), [0, 0, 0, 0]))).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
  });
});

describe('quatMultiply / quatInvert', () => {
  it('composes like matrices, M(a·b) = M(a)M(b), and aliases', () => {
    fc.assert(
      fc.property(unitQuatArb, unitQuatArb, (a, b) => {
        const out = quatf();
        expect(quatMultiply(out, a, b)).toBe(out);
        expect(maxAbsDiff(rotationOfQuat(out), mul3(rotationOfQuat(a), rotationOfQuat(b)))).toBeLessThanOrEqual(1e-14);
        const alias = quatf(a);
        quatMultiply(alias, alias, b);
        expect(maxAbsDiff(alias, out)).toBe(0);
      }),
    );
  });

  it('inverts: q·q⁻¹ = 1, aliasing allowed', () => {
    fc.assert(
      fc.property(unitQuatArb, (q) => {
        const inv = quatf();
        expect(quatInvert(inv, q)).toBe(inv);
        const p = quatMultiply(quatf(), q, inv);
        expect(maxAbsDiff(p, [0, 0, 0, 1])).toBeLessThanOrEqual(TOL);
        const alias = quatf(q);
        quatInvert(alias, alias);
        expect(maxAbsDiff(alias, inv)).toBe(0);
      }),
    );
    expect(maxAbsDiff(quatInvert(quatf(), [0, 0, 2, 0]), [0, 0, -0.5, 0])).toBe(0);
  });
});

describe('quatLog / quatExp', () => {
  it('are inverse on unit quaternions and log is pure with |log| = θ/2 ≤ π', () => {
    fc.assert(
      fc.property(unitQuatArb, (q) => {
        const l = quatf();
        expect(quatLog(l, q)).toBe(l);
        expect(l[3]).toBe(0);
        expect(Math.hypot(l[0], l[1], l[2])).toBeLessThanOrEqual(Math.PI + 1e-15);
        const e = quatf();
        expect(quatExp(e, l)).toBe(e);
        expect(maxAbsDiff(e, q)).toBeLessThanOrEqual(1e-14);
        const alias = quatf(q);
        quatExp(alias, quatLog(alias, alias));
        expect(maxAbsDiff(alias, q)).toBeLessThanOrEqual(1e-14);
      }),
    );
  });

  it('hand values: log of 90° about y, log of ±1, exp of tiny and general quaternions', () => {
    const q = [0, Math.SQRT1_2, 0, Math.SQRT1_2];
    expect(maxAbsDiff(quatLog(quatf(), q), [0, Math.PI / 4, 0, 0])).toBeLessThanOrEqual(1e-15);
    expect(Array.from(quatLog(quatf(), [0, 0, 0, 1]))).toEqual([0, 0, 0, 0]);
    expect(Array.from(quatLog(quatf(), [0, 0, 0, -1]))).toEqual([Math.PI, 0, 0, 0]);
    const tiny = quatExp(quatf(), [1e-9, 0, 0, 0]);
    expect(tiny[0]).toBe(1e-9);
    expect(tiny[3]).toBe(1);
    // Non-pure input: e^w scales the unit result.
    const g = quatExp(quatf(), [0, 0, Math.PI / 2, Math.log(2)]);
    expect(maxAbsDiff(g, [0, 0, 2, 0])).toBeLessThanOrEqual(1e-15);
    // Near −1 with a subnormal vector part: π·axis, no overflow.
    const nearMinusOne = quatLog(quatf(), [1e-320, 0, 0, -1]);
    expect(nearMinusOne[0]).toBe(Math.PI);
    // A subnormal vector part keeps a unit axis (found by fast-check).
    const sub = quatLog(quatf(), [0, 5e-323, -5e-323, -1]);
    expect(Math.abs(Math.hypot(sub[0], sub[1], sub[2]) - Math.PI)).toBeLessThanOrEqual(1e-15);
    expect(Math.abs(sub[1] - Math.PI * Math.SQRT1_2)).toBeLessThanOrEqual(1e-15);
    // Log of a non-unit quaternion is the log of its rotation.
    expect(maxAbsDiff(quatLog(quatf(), [0, 3, 0, 3]), [0, Math.PI / 4, 0, 0])).toBeLessThanOrEqual(1e-15);
  });

  it('sinc is sin(x)/x with a series near 0', () => {
    expect(sinc(0)).toBe(1);
    // Both sides are correctly rounded to within an ulp or two (2.2e-16 at 1).
    expect(Math.abs(sinc(1e-4) - Math.sin(1e-4) / 1e-4)).toBeLessThanOrEqual(2.3e-16);
    expect(Math.abs(sinc(9e-4) - Math.sin(9e-4) / 9e-4)).toBeLessThanOrEqual(2.3e-16);
    expect(sinc(Math.PI / 2)).toBe(Math.sin(Math.PI / 2) / (Math.PI / 2));
  });
});

describe('quatAlign', () => {
  it('puts q into ref’s hemisphere, aliasing allowed', () => {
    fc.assert(
      fc.property(unitQuatArb, unitQuatArb, (q, ref) => {
        const out = quatf();
        expect(quatAlign(out, q, ref)).toBe(out);
        expect(out[0] * ref[0] + out[1] * ref[1] + out[2] * ref[2] + out[3] * ref[3]).toBeGreaterThanOrEqual(0);
        expect(sameRotation(out, q, 0)).toBe(true);
        const alias = quatf(q);
        quatAlign(alias, alias, ref);
        expect(Array.from(alias)).toEqual(Array.from(out));
      }),
    );
  });
});

describe('slerp', () => {
  it('hits its endpoints and stays unit', () => {
    fc.assert(
      fc.property(unitQuatArb, unitQuatArb, fc.double({ min: 0, max: 1, noNaN: true }), (a, b, t) => {
        const b2 = quatAlign(quatf(), b, a);
        expect(maxAbsDiff(slerp(quatf(), a, b2, 0), a)).toBeLessThanOrEqual(1e-15);
        expect(maxAbsDiff(slerp(quatf(), a, b2, 1), b2)).toBeLessThanOrEqual(1e-15);
        const q = slerp(quatf(), a, b, t);
        expect(Math.abs(Math.hypot(q[0], q[1], q[2], q[3]) - 1)).toBeLessThanOrEqual(1e-15);
      }),
    );
  });

  it('takes the shortest path whatever the input signs', () => {
    fc.assert(
      fc.property(unitQuatArb, unitQuatArb, fc.double({ min: 0, max: 1, noNaN: true }), (a, b, t) => {
        const nb = Array.from(b, (v) => -v);
        const na = Array.from(a, (v) => -v);
        const ref = slerp(quatf(), a, b, t);
        expect(sameRotation(slerp(quatf(), a, nb, t), ref, 1e-14)).toBe(true);
        expect(sameRotation(slerp(quatf(), na, b, t), ref, 1e-14)).toBe(true);
        // Rotation angle travelled is t times the (≤ 180°) angle between them.
        const total = rotationAngle(a, b);
        expect(Math.abs(rotationAngle(a, ref) - t * total)).toBeLessThanOrEqual(1e-7);
        expect(total).toBeLessThanOrEqual(Math.PI + 1e-12);
      }),
    );
  });

  it('moves at constant angular speed', () => {
    fc.assert(
      fc.property(unitQuatArb, unitQuatArb, (a, b) => {
        const total = rotationAngle(a, b);
        fc.pre(total > 1e-3);
        let prev = slerp(quatf(), a, b, 0);
        for (let i = 1; i <= 10; i++) {
          const cur = slerp(quatf(), a, b, i / 10);
          expect(Math.abs(rotationAngle(prev, cur) - total / 10)).toBeLessThanOrEqual(1e-7);
          prev = cur;
        }
      }),
    );
  });

  it('is stable for tiny and zero angles (no division blowup)', () => {
    const a = quatf([0, 0, 0, 1]);
    const b = quatf([1e-12, 0, 0, 1]);
    const h = slerp(quatf(), a, b, 0.5);
    expect(Math.abs(h[0] - 5e-13)).toBeLessThanOrEqual(1e-25);
    expect(h[3]).toBe(1);
    expect(Array.from(slerp(quatf(), a, a, 0.3))).toEqual([0, 0, 0, 1]);
    const c = quatf([Math.sin(1e-6), 0, 0, Math.cos(1e-6)]);
    const q = slerp(quatf(), a, c, 0.25);
    expect(Math.abs(q[0] - Math.sin(0.25e-6))).toBeLessThanOrEqual(1e-21);
  });

  it('hand value: halfway between identity and 90° about z is 45° about z', () => {
    const q = slerp(quatf(), [0, 0, 0, 1], [0, 0, Math.SQRT1_2, Math.SQRT1_2], 0.5);
    expect(maxAbsDiff(q, [0, 0, Math.sin(Math.PI / 8), Math.cos(Math.PI / 8)])).toBeLessThanOrEqual(1e-16);
  });

  it('allows out to alias either input and returns out', () => {
    const a = quatf([0, 0, 0, 1]);
    const b = quatf([0, 0, Math.SQRT1_2, Math.SQRT1_2]);
    const expected = slerp(quatf(), a, b, 0.3);
    const a2 = quatf(a);
    expect(slerp(a2, a2, b, 0.3)).toBe(a2);
    expect(Array.from(a2)).toEqual(Array.from(expected));
    const b2 = quatf(b);
    expect(slerp(b2, a, b2, 0.3)).toBe(b2);
    expect(Array.from(b2)).toEqual(Array.from(expected));
  });

  it('slerpDirect does not flip: from q to −q’s neighbour it takes the long way', () => {
    const a = quatf([0, 0, 0, 1]);
    const b = quatf([0, 0, -Math.sin(0.1), -Math.cos(0.1)]); // same rotation as +0.2 rad, opposite sign
    const short = slerp(quatf(), a, b, 0.5);
    const long = slerpDirect(quatf(), a, b, 0.5);
    expect(rotationAngle(a, short)).toBeCloseTo(0.1, 12);
    expect(rotationAngle(a, long)).toBeCloseTo(Math.PI - 0.1, 12);
    const alias = quatf(a);
    expect(slerpDirect(alias, alias, b, 0.5)).toBe(alias);
    expect(Array.from(alias)).toEqual(Array.from(long));
  });
});
