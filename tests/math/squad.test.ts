// Squad and its control points: passes through keys, C1 in time at keys
// (also for uneven spacing), constant speed for evenly spaced keys about one
// axis, the classic control points for even spacing, the duplicated-end rule.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  quatAlign, quatExp, quatf, quatInvert, quatLog, quatMultiply, slerp, squad, squadControlPoints, SQUAD_MAX_CONTROL_LOG,
} from '../../src/math/index';
import { maxAbsDiff, unitQuatArb } from './helpers';

type Q = Float64Array;

function angleBetween(a: ArrayLike<number>, b: ArrayLike<number>): number {
  const d = Math.abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
  return 2 * Math.acos(Math.min(1, d));
}

/** Rotation about a unit axis by angle as a quaternion. */
function axisQuat(axis: readonly number[], angle: number): Q {
  const n = Math.hypot(axis[0], axis[1], axis[2]);
  const s = Math.sin(angle / 2) / n;
  return quatf([axis[0] * s, axis[1] * s, axis[2] * s, Math.cos(angle / 2)]);
}

/** A squad curve over keyed frames with the duplicated-end rule; `classic` ignores spacing. */
function curve(frames: number[], keys: Q[], classic = false) {
  const n = keys.length;
  const cIn: Q[] = [], cOut: Q[] = [];
  for (let i = 0; i < n; i++) {
    const prev = i > 0 ? i - 1 : i, next = i < n - 1 ? i + 1 : i;
    let hPrev = i > 0 ? frames[i] - frames[i - 1] : frames[i + 1] - frames[i];
    let hNext = i < n - 1 ? frames[i + 1] - frames[i] : hPrev;
    if (classic) hPrev = hNext = 1;
    cIn.push(quatf()); cOut.push(quatf());
    squadControlPoints(cIn[i], cOut[i], keys[prev], keys[i], keys[next], hPrev, hNext);
  }
  return (f: number): Q => {
    let k = 0;
    while (k < n - 2 && f > frames[k + 1]) k++;
    const t = (f - frames[k]) / (frames[k + 1] - frames[k]);
    return squad(quatf(), keys[k], cOut[k], cIn[k + 1], keys[k + 1], t);
  };
}

/** Sign-aligned keys, each a random turn of up to `maxAngle` from the last. */
const axisArb = unitQuatArb.filter((q) => Math.hypot(q[0], q[1], q[2]) > 0.1);
const keysArb = (count: number, maxAngle: number) =>
  fc.tuple(unitQuatArb, fc.array(fc.tuple(axisArb, fc.double({ min: 0.05, max: maxAngle, noNaN: true })),
    { minLength: count - 1, maxLength: count - 1 }))
    .map(([q0, steps]) => {
      const keys: Q[] = [q0];
      for (const [axis, angle] of steps) {
        const k = quatMultiply(quatf(), keys[keys.length - 1], axisQuat([axis[0], axis[1], axis[2]], angle));
        keys.push(quatAlign(k, k, keys[keys.length - 1]));
      }
      return keys;
    });

const framesArb = (count: number) => fc.array(fc.integer({ min: 2, max: 40 }), { minLength: count - 1, maxLength: count - 1 })
  .map((gaps) => gaps.reduce((fs, g) => [...fs, fs[fs.length - 1] + g], [0]));

/** Whether key i's control points were clamped (|log(q⁻¹c)| at the limit). */
function clamped(frames: number[], keys: Q[], i: number): boolean {
  const cIn = quatf(), cOut = quatf();
  squadControlPoints(cIn, cOut, keys[i - 1], keys[i], keys[i + 1], frames[i] - frames[i - 1], frames[i + 1] - frames[i]);
  const inv = quatInvert(quatf(), keys[i]);
  return [cIn, cOut].some((c) => {
    const l = quatLog(quatf(), quatMultiply(quatf(), inv, c));
    return Math.hypot(l[0], l[1], l[2]) >= SQUAD_MAX_CONTROL_LOG - 1e-9;
  });
}

/** Max componentwise mismatch of left and right derivatives (per frame) at frame f. */
function derivativeJump(q: (f: number) => Q, f: number): { jump: number; speed: number } {
  const e = 1e-4;
  const a = q(f), l1 = q(f - e), l2 = q(f - 2 * e), r1 = q(f + e), r2 = q(f + 2 * e);
  let jump = 0, speed = 0;
  for (let i = 0; i < 4; i++) {
    const left = (3 * a[i] - 4 * l1[i] + l2[i]) / (2 * e);
    const right = (-3 * a[i] + 4 * r1[i] - r2[i]) / (2 * e);
    jump = Math.max(jump, Math.abs(left - right));
    speed = Math.max(speed, Math.abs(left));
  }
  return { jump, speed };
}

describe('squadControlPoints', () => {
  it('gives the classic s = q·exp(−(log(q⁻¹qNext) + log(q⁻¹qPrev))/4) for even spacing', () => {
    fc.assert(
      fc.property(keysArb(3, 2), fc.double({ min: 0.5, max: 30, noNaN: true }), ([qp, q, qn], h) => {
        const cIn = quatf(), cOut = quatf();
        expect(squadControlPoints(cIn, cOut, qp, q, qn, h, h)).toBe(cOut);
        const inv = quatInvert(quatf(), q);
        const a = quatLog(quatf(), quatMultiply(quatf(), inv, qn));
        const b = quatLog(quatf(), quatMultiply(quatf(), inv, qp));
        const e = quatExp(quatf(), [-(a[0] + b[0]) / 4, -(a[1] + b[1]) / 4, -(a[2] + b[2]) / 4, 0]);
        const s = quatMultiply(quatf(), q, e);
        expect(maxAbsDiff(cIn, s)).toBeLessThanOrEqual(1e-14);
        expect(maxAbsDiff(cOut, s)).toBeLessThanOrEqual(1e-14);
      }),
    );
  });

  it('duplicated end key: qPrev = q, hPrev = hNext gives q·exp(−log(q⁻¹qNext)/4)', () => {
    const q = axisQuat([0, 0, 1], 0.3), qn = axisQuat([0, 0, 1], 1.3);
    const cIn = quatf(), cOut = quatf();
    squadControlPoints(cIn, cOut, q, q, qn, 5, 5);
    // Both: 0.3 − (1.0)/4 = 0.05 rad about z.
    expect(maxAbsDiff(cOut, axisQuat([0, 0, 1], 0.05))).toBeLessThanOrEqual(1e-15);
    expect(maxAbsDiff(cIn, axisQuat([0, 0, 1], 0.05))).toBeLessThanOrEqual(1e-15);
  });

  it('allows the outputs to alias the inputs', () => {
    const qp = axisQuat([1, 0, 0], 0.2), q = axisQuat([0, 1, 0], 0.5), qn = axisQuat([0, 0, 1], 0.9);
    const cIn = quatf(), cOut = quatf();
    squadControlPoints(cIn, cOut, qp, q, qn, 3, 7);
    const a = quatf(qp), b = quatf(q);
    expect(squadControlPoints(a, b, a, b, qn, 3, 7)).toBe(b);
    expect(Array.from(a)).toEqual(Array.from(cIn));
    expect(Array.from(b)).toEqual(Array.from(cOut));
  });
});

describe('squad', () => {
  it('passes through its keys', () => {
    fc.assert(
      fc.property(keysArb(4, 2.5), framesArb(4), (keys, frames) => {
        const q = curve(frames, keys);
        for (let i = 0; i < keys.length; i++) expect(maxAbsDiff(q(frames[i]), keys[i])).toBeLessThanOrEqual(1e-15);
      }),
    );
  });

  it('is C1 in time at keys, also for uneven spacing (finite differences)', () => {
    let checked = 0, total = 0;
    fc.assert(
      fc.property(keysArb(5, 2), framesArb(5), (keys, frames) => {
        const q = curve(frames, keys);
        for (let i = 1; i < keys.length - 1; i++) {
          total++;
          if (clamped(frames, keys, i)) continue;
          checked++;
          const { jump } = derivativeJump(q, frames[i]);
          // Difference error ~ε²·|q'''|/3 ≈ 1e-8 at worst (ε = 1e-4, ≤ 2 rad
          // over ≥ 2 frames), rounding ~1e-12; a real jump is ≥ 1e-2 here.
          expect(jump).toBeLessThanOrEqual(1e-6);
        }
      }),
      { numRuns: 150 },
    );
    // Most keys are in range; the rest are covered by the clamping test below.
    expect(checked).toBeGreaterThan(0.6 * total);
  });

  it('clamps control points past a half turn (C0, no wrap-around) and is C1 otherwise', () => {
    // 1.2 rad in 2 frames, then almost still for 23 frames: C1 in time would
    // need the outgoing control point of key 2 ≈ 3.2 (log units) away.
    const z = [0, 0, 1];
    const frames = [0, 21, 23, 46];
    const keys = [axisQuat(z, 0), axisQuat(z, 0.05), axisQuat(z, 1.25), axisQuat(z, 1.3)];
    const cIn = quatf(), cOut = quatf();
    squadControlPoints(cIn, cOut, keys[1], keys[2], keys[3], 2, 23);
    const l = quatLog(quatf(), quatMultiply(quatf(), quatInvert(quatf(), keys[2]), cOut));
    expect(Math.hypot(l[0], l[1], l[2])).toBeCloseTo(SQUAD_MAX_CONTROL_LOG, 12);
    const q = curve(frames, keys);
    // Continuous (C0) across the key and the curve never jumps.
    for (let f = 22; f < 25; f += 0.01) expect(angleBetween(q(f), q(f + 0.01))).toBeLessThan(0.05);
    expect(clamped(frames, keys, 2)).toBe(true);
  });

  it('the classic control points are not C1 in time when the spacing is uneven', () => {
    // Keys about z at 0, 0.5, 1.5 rad on frames 0, 2, 22: the classic
    // control points see two equal-parameter segments, so the speed jumps.
    const frames = [0, 2, 22];
    const keys = [axisQuat([0, 0, 1], 0), axisQuat([0, 0, 1], 0.5), axisQuat([0, 0, 1], 1.5)];
    const classic = derivativeJump(curve(frames, keys, true), 2);
    const timed = derivativeJump(curve(frames, keys), 2);
    expect(classic.jump).toBeGreaterThan(0.01);
    expect(timed.jump).toBeLessThanOrEqual(1e-7);
  });

  it('moves at exactly constant speed through evenly spaced equal-angle keys about one axis', () => {
    fc.assert(
      fc.property(unitQuatArb, axisArb, fc.double({ min: 0.1, max: 2.5, noNaN: true }), fc.integer({ min: 1, max: 20 }),
        (base, axis, angle, h) => {
          const keys: Q[] = [];
          for (let i = 0; i < 5; i++) keys.push(quatMultiply(quatf(), axisQuat([axis[0], axis[1], axis[2]], i * angle), base));
          const frames = keys.map((_, i) => i * h);
          const q = curve(frames, keys);
          const step = h / 16;
          for (let f = frames[1]; f < frames[3]; f += step) {
            expect(Math.abs(angleBetween(q(f), q(f + step)) - (angle * step) / h)).toBeLessThanOrEqual(1e-7);
          }
        }),
      { numRuns: 60 },
    );
  });

  it('also keeps constant speed for uneven spacing when the keys turn at a constant rate', () => {
    const frames = [0, 3, 10, 12, 30];
    const rate = 0.05; // rad per frame about (1, 2, 2)/3
    const keys = frames.map((f) => axisQuat([1, 2, 2], f * rate));
    const q = curve(frames, keys);
    // The inner segments (the end segments follow the duplicated-end rule).
    for (let f = 3; f < 11.5; f += 0.5) {
      expect(Math.abs(angleBetween(q(f), q(f + 0.5)) - 0.5 * rate)).toBeLessThanOrEqual(1e-12);
    }
  });

  it('equals slerp when the control points sit on the keys; aliases and returns out', () => {
    const a = axisQuat([0, 1, 0], 0.2), b = axisQuat([0, 1, 0], 1.4);
    const out = quatf();
    expect(squad(out, a, a, b, b, 0.3)).toBe(out);
    expect(maxAbsDiff(out, slerp(quatf(), a, b, 0.3))).toBeLessThanOrEqual(1e-15);
    const c0 = axisQuat([1, 0, 0], 0.3), c1 = axisQuat([0, 0, 1], 1.1);
    const expected = squad(quatf(), a, c0, c1, b, 0.4);
    const alias = quatf(a);
    expect(squad(alias, alias, c0, c1, b, 0.4)).toBe(alias);
    expect(Array.from(alias)).toEqual(Array.from(expected));
    const alias2 = quatf(c1);
    squad(alias2, a, c0, alias2, b, 0.4);
    expect(Array.from(alias2)).toEqual(Array.from(expected));
  });
});
