// The assignment's written problems, computed by the math module and checked
// against values worked by hand (docs/written-problems.md shows the working).
// Convention: column vectors, so "a then b" is the matrix M = B·A and the
// quaternion q = q_b·q_a.
import { describe, expect, it } from 'vitest';
import {
  mat2FromRows, mat3f, mat3FromQuat, polarDecompose2, polarInterpolate2, quatf, quatFromMat3, quatInvert, quatMultiply,
  slerp, lerpArray,
} from '../../src/math/index';
import { maxAbsDiff, mul3, transpose3 } from './helpers';

const TOL = 1e-12;
const DEC = 5e-7; // literal decimals below are given to 6 places

/** Axis (unit) and angle (degrees, in [0, 180]) of a unit quaternion. */
function axisAngle(q: ArrayLike<number>): { axis: number[]; degrees: number } {
  const s = Math.hypot(q[0], q[1], q[2]);
  return { axis: [q[0] / s, q[1] / s, q[2] / s], degrees: (2 * Math.atan2(s, q[3]) * 180) / Math.PI };
}

// Exact 90° rotations (column-major), so no sin/cos rounding enters.
const RX90 = mat3f([1, 0, 0, 0, 0, 1, 0, -1, 0]); // y → z
const RY90 = mat3f([0, 0, -1, 0, 1, 0, 1, 0, 0]); // z → x
const RZ90 = mat3f([0, 1, 0, -1, 0, 0, 0, 0, 1]); // x → y

function power(m: ArrayLike<number>, n: number, start: ArrayLike<number> = [1, 0, 0, 0, 1, 0, 0, 0, 1]) {
  let p: Float64Array = Float64Array.from(start);
  for (let i = 0; i < n; i++) p = mul3(m, p);
  return p;
}

describe('Written Problem 2: interpolating 3D rotations', () => {
  const q1 = quatf([0, 0, 0, 1]);
  const q2 = quatf([1, 0, 0, 0]); // (sin 90°·x, cos 90°)

  it('q3 = slerp(q1, q2, 1/4) is 45° about x, and M(q3)⁴ = M(q2)', () => {
    expect(q1[0] * q2[0] + q1[1] * q2[1] + q1[2] * q2[2] + q1[3] * q2[3]).toBe(0);
    const q3 = slerp(quatf(), q1, q2, 0.25);
    expect(maxAbsDiff(q3, [0.382683, 0, 0, 0.92388])).toBeLessThanOrEqual(DEC);
    expect(maxAbsDiff(q3, [Math.sin(Math.PI / 8), 0, 0, Math.cos(Math.PI / 8)])).toBeLessThanOrEqual(TOL);
    const { axis, degrees } = axisAngle(q3);
    expect(maxAbsDiff(axis, [1, 0, 0])).toBeLessThanOrEqual(TOL);
    expect(degrees).toBeCloseTo(45, 12);
    const m3 = mat3FromQuat(mat3f(), q3);
    expect(maxAbsDiff(power(m3, 4), mat3FromQuat(mat3f(), q2))).toBeLessThanOrEqual(TOL);
    expect(maxAbsDiff(power(m3, 4), [1, 0, 0, 0, -1, 0, 0, 0, -1])).toBeLessThanOrEqual(TOL);
  });

  it('q4 (90° x, then 90° y) and q5 (90° y, then 90° z): 120° turns, q4·q5 = 0 exactly', () => {
    const m4 = mul3(RY90, RX90);
    const m5 = mul3(RZ90, RY90);
    expect(Array.from(m4)).toEqual([0, 0, -1, 1, 0, 0, 0, -1, 0]);
    expect(Array.from(m5)).toEqual([0, 0, -1, -1, 0, 0, 0, 1, 0]);
    const q4 = quatFromMat3(quatf(), m4);
    const q5 = quatFromMat3(quatf(), m5);
    expect(Array.from(q4)).toEqual([0.5, 0.5, -0.5, 0.5]);
    expect(Array.from(q5)).toEqual([-0.5, 0.5, 0.5, 0.5]);
    expect(q4[0] * q5[0] + q4[1] * q5[1] + q4[2] * q5[2] + q4[3] * q5[3]).toBe(0);
    const a4 = axisAngle(q4), a5 = axisAngle(q5);
    const r3 = 1 / Math.sqrt(3);
    expect(maxAbsDiff(a4.axis, [r3, r3, -r3])).toBeLessThanOrEqual(TOL);
    expect(maxAbsDiff(a5.axis, [-r3, r3, r3])).toBeLessThanOrEqual(TOL);
    expect(a4.degrees).toBeCloseTo(120, 12);
    expect(a5.degrees).toBeCloseTo(120, 12);
    // The quaternion products agree with the matrices: q4 = qy·qx, q5 = qz·qy.
    const h = Math.SQRT1_2;
    const qx = [h, 0, 0, h], qy = [0, h, 0, h], qz = [0, 0, h, h];
    expect(maxAbsDiff(quatMultiply(quatf(), qy, qx), q4)).toBeLessThanOrEqual(1e-15);
    expect(maxAbsDiff(quatMultiply(quatf(), qz, qy), q5)).toBeLessThanOrEqual(1e-15);
    // Under the other reading (row vectors, M = Rx·Ry) both are the same
    // 120° turn about (1, 1, 1) and the problem degenerates.
    expect(Array.from(mul3(RX90, RY90))).toEqual(Array.from(mul3(RY90, RZ90)));
  });

  it('q6 = slerp(q4, q5, 1/4), q7 with M(q6) = M(q7)M(q4): both answers of the tie', () => {
    const q4 = quatFromMat3(quatf(), mul3(RY90, RX90));
    const q5 = quatFromMat3(quatf(), mul3(RZ90, RY90));
    const m4 = mat3FromQuat(mat3f(), q4), m5 = mat3FromQuat(mat3f(), q5);
    // Toward +q5 (what slerp does when the dot product is exactly 0).
    const q6 = slerp(quatf(), q4, q5, 0.25);
    expect(maxAbsDiff(q6, [0.270598, 0.653281, -0.270598, 0.653281])).toBeLessThanOrEqual(DEC);
    const a6 = axisAngle(q6);
    expect(maxAbsDiff(a6.axis, [0.357407, 0.862856, -0.357407])).toBeLessThanOrEqual(DEC);
    expect(Math.abs(a6.degrees - 98.421058)).toBeLessThanOrEqual(1e-6);
    // Toward −q5: the other quarter-way point.
    const minusQ5 = quatf(Array.from(q5, (v) => -v));
    const q6b = slerp(quatf(), q4, minusQ5, 0.25);
    expect(maxAbsDiff(q6b, [0.653281, 0.270598, -0.653281, 0.270598])).toBeLessThanOrEqual(DEC);
    const a6b = axisAngle(q6b);
    expect(maxAbsDiff(a6b.axis, [0.678598, 0.281085, -0.678598])).toBeLessThanOrEqual(DEC);
    expect(Math.abs(a6b.degrees - 148.600285)).toBeLessThanOrEqual(1e-6);

    const cases: [Float64Array, number[], number][] = [[q6, [0, 0, 1], 45], [q6b, [0, 0, -1], 45]];
    for (const [q, axis, degrees] of cases) {
      // M(q7) = M(q6)·M(q4)ᵀ, done with matrices as the handout suggests.
      const m7 = mul3(mat3FromQuat(mat3f(), q), transpose3(m4));
      const q7 = quatFromMat3(quatf(), m7);
      const a7 = axisAngle(q7);
      expect(maxAbsDiff(a7.axis, axis)).toBeLessThanOrEqual(TOL);
      expect(a7.degrees).toBeCloseTo(degrees, 12);
      // The same from quaternions: q7 = q6·q4⁻¹.
      const q7q = quatMultiply(quatf(), q, quatInvert(quatf(), q4));
      expect(Math.min(maxAbsDiff(q7q, q7), maxAbsDiff(q7q, Array.from(q7, (v) => -v)))).toBeLessThanOrEqual(TOL);
      // Starting at M(q4) and applying M(q7) four times reaches M(q5).
      expect(maxAbsDiff(power(m7, 4, m4), m5)).toBeLessThanOrEqual(TOL);
      expect(maxAbsDiff(power(m7, 1, m4), mat3FromQuat(mat3f(), q))).toBeLessThanOrEqual(TOL);
    }
  });
});

describe('Written Problem 1: interpolating 2D poses (three representative pairs)', () => {
  const m2 = (a: number, b: number, c: number, d: number) => mat2FromRows(new Float64Array(4), a, b, c, d);
  const rows = (m: ArrayLike<number>) => [m[0], m[2], m[1], m[3]];
  const h = Math.SQRT1_2;

  function work(m0: Float64Array, m1: Float64Array) {
    const R0 = new Float64Array(4), S0 = new Float64Array(4), R1 = new Float64Array(4), S1 = new Float64Array(4);
    const a0 = polarDecompose2(R0, S0, m0);
    const a1 = polarDecompose2(R1, S1, m1);
    const lin = lerpArray(new Float64Array(4), m0, m1, 0.5);
    const pol = new Float64Array(4);
    const aHalf = polarInterpolate2(pol, m0, m1, 0.5);
    return { R0, S0, R1, S1, a0, a1, lin, pol, aHalf };
  }

  it('(a) a 90° turn: linear halfway shrinks by √2, polar halfway is the 45° turn', () => {
    const w = work(m2(1, 0, 0, 1), m2(0, -1, 1, 0));
    expect(rows(w.lin)).toEqual([0.5, -0.5, 0.5, 0.5]);
    expect(w.a1).toBe(Math.PI / 2);
    expect(maxAbsDiff(rows(w.S1), [1, 0, 0, 1])).toBeLessThanOrEqual(1e-16);
    expect(maxAbsDiff(rows(w.pol), [h, -h, h, h])).toBeLessThanOrEqual(1e-15);
    expect(w.pol[0] * w.pol[3] - w.pol[1] * w.pol[2]).toBeCloseTo(1, 15);
    expect(w.lin[0] * w.lin[3] - w.lin[1] * w.lin[2]).toBe(0.5);
  });

  it('(b) a stretch against the same stretch turned 90°: polar keeps the stretch', () => {
    const w = work(m2(2, 0, 0, 1), m2(0, -1, 2, 0));
    expect(rows(w.lin)).toEqual([1, -0.5, 1, 0.5]);
    expect(w.a0).toBe(0);
    expect(Array.from(w.S0)).toEqual([2, 0, 0, 1]);
    expect(w.a1).toBe(Math.PI / 2);
    expect(maxAbsDiff(rows(w.S1), [2, 0, 0, 1])).toBeLessThanOrEqual(1e-15);
    expect(maxAbsDiff(rows(w.pol), [1.414214, -0.707107, 1.414214, 0.707107])).toBeLessThanOrEqual(DEC);
    // Linear halfway = R(45°)·diag(√2, 1/√2): area 1 instead of 2.
    const R = new Float64Array(4), S = new Float64Array(4);
    expect(polarDecompose2(R, S, w.lin)).toBeCloseTo(Math.PI / 4, 15);
    expect(maxAbsDiff(rows(S), [Math.SQRT2, 0, 0, h])).toBeLessThanOrEqual(1e-15);
  });

  it('(c) a shear: R1 turns by −26.57°, polar halfway is upper triangular', () => {
    const w = work(m2(1, 0, 0, 1), m2(1, 1, 0, 1));
    expect(rows(w.lin)).toEqual([1, 0.5, 0, 1]);
    expect(Math.abs((w.a1 * 180) / Math.PI + 26.565051)).toBeLessThanOrEqual(1e-6);
    expect(maxAbsDiff(rows(w.R1), [0.894427, 0.447214, -0.447214, 0.894427])).toBeLessThanOrEqual(DEC);
    expect(maxAbsDiff(rows(w.S1), [0.894427, 0.447214, 0.447214, 1.341641])).toBeLessThanOrEqual(DEC);
    expect(Math.abs((w.aHalf * 180) / Math.PI + 13.282526)).toBeLessThanOrEqual(1e-6);
    expect(maxAbsDiff(rows(w.pol), [0.973249, 0.486624, 0, 1.088125])).toBeLessThanOrEqual(DEC);
    expect(Math.abs(w.pol[1])).toBeLessThanOrEqual(1e-16);
  });
});
