// Evaluating eased keys (design.md 3.6): literal values, the spatial path
// kept (rotations stay on their slerp arc and on the squad path, only the
// speed changes), hold = step on its segment, step ignores eases, overshoot
// continuing along the same shortest rotation, and linear segments of an
// eased timeline untouched bit for bit.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { type Ease, Engine, MODES, type Mode, Timeline, applyEase } from '../../src/anim';
import {
  composeTransform, decomposeTransform, hermite, lerpArray, quatAlign, quatExp, quatInvert, quatLog, quatMultiply,
} from '../../src/math';
import { I, expectMatrix, rz, tr } from './helpers';

const out = new Float64Array(16);
const OVERSHOOT: Ease = [0.3, -0.4, 0.6, 1.5];

/** A key matrix from translation, a (not necessarily unit) quaternion and a positive diagonal-plus-shear stretch. */
function compose(t: number[], q: number[], s: number[]): number[] {
  const n = Math.hypot(...q);
  const S = [s[0], s[3], 0, s[3], s[1], 0, 0, 0, s[2]];
  return Array.from(composeTransform(new Float64Array(16), t, q.map((x) => x / n), S));
}

const coord = fc.double({ min: -5, max: 5, noNaN: true });
const quatArb = fc.tuple(coord, coord, coord, coord).filter((q) => Math.hypot(...q) > 0.1);
const stretch = fc.tuple(fc.double({ min: 0.5, max: 2, noNaN: true }), fc.double({ min: 0.5, max: 2, noNaN: true }),
  fc.double({ min: 0.5, max: 2, noNaN: true }), fc.double({ min: -0.2, max: 0.2, noNaN: true }));
const keyArb = fc.tuple(fc.tuple(coord, coord, coord), quatArb, stretch).map(([t, q, s]) => compose(t, q, s));
const unit = fc.double({ min: 0, max: 1, noNaN: true });
const monotone = fc.tuple(unit, unit, unit, unit).map((c) => c as Ease);
const preset = fc.constantFrom<Ease>('ease', 'ease-in', 'ease-out', 'ease-in-out');
const anyEase = fc.oneof(preset, monotone, fc.tuple(unit, fc.double({ min: -1, max: 2, noNaN: true }), unit, fc.double({ min: -1, max: 2, noNaN: true })).map((c) => c as Ease));

function parts(m: Float64Array | number[]) {
  const t = new Float64Array(3);
  const q = new Float64Array(4);
  const s = new Float64Array(9);
  decomposeTransform(t, q, s, m);
  return { t, q, s };
}

/** Rotation angle between two unit quaternions (sign-free), accurate near 0. */
function angle(a: ArrayLike<number>, b: ArrayLike<number>): number {
  const f = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] < 0 ? -1 : 1;
  let d = 0;
  let s = 0;
  for (let i = 0; i < 4; i++) {
    d += (a[i] - f * b[i]) ** 2;
    s += (a[i] + f * b[i]) ** 2;
  }
  return 4 * Math.atan2(Math.sqrt(d), Math.sqrt(s));
}

describe('literal values', () => {
  it('ease-in-out on a translation: 1/4 of the way in time is 0.1291619... of the way in space', () => {
    const t = new Timeline([{ frame: 0, matrix: I, ease: 'ease-in-out' }, { frame: 10, matrix: tr(10, 0, 0) }]);
    for (const mode of ['linear-matrix', 'polar-slerp'] as Mode[]) {
      expect(Math.abs(t.evaluate(out, 2.5, mode)[12] - 1.2916193104731981164)).toBeLessThan(1e-12);
      expect(Math.abs(t.evaluate(out, 5, mode)[12] - 5)).toBeLessThan(1e-12);
    }
    // catmull-rom: two keys, so the Hermite segment with half-secant tangents at the eased time e:
    // x = 10·(3e² - 2e³) + 5·(2e³ - 3e² + e).
    const e = 0.12916193104731981164;
    expect(Math.abs(t.evaluate(out, 2.5, 'catmull-rom')[12] - (10 * (3 * e * e - 2 * e ** 3) + 5 * (2 * e ** 3 - 3 * e * e + e)))).toBeLessThan(1e-12);
  });

  it('"ease" on a 90° turn about z: halfway in time is 72.2163048826371° (90 x 0.80240338758485699)', () => {
    const t = new Timeline([{ frame: 0, matrix: I, ease: 'ease' }, { frame: 10, matrix: rz(90) }]);
    expectMatrix(t.evaluate(out, 5, 'polar-slerp'), rz(72.2163048826371290559), 1e-12);
    expect(t.heldKey).toBe(-1);
  });

  it('an overshooting curve turns past the next key about the same axis: 60° x 1.0679...', () => {
    const t = new Timeline([{ frame: 0, matrix: I, ease: OVERSHOOT }, { frame: 10, matrix: rz(60, [6, 0, 0]) }]);
    const e = applyEase(OVERSHOOT, 0.8);
    expect(e).toBeGreaterThan(1.06);
    expectMatrix(t.evaluate(out, 8, 'polar-slerp'), rz(60 * e, [6 * e, 0, 0]), 1e-12);
    expectMatrix(t.evaluate(out, 8, 'catmull-rom'), rz(60 * e, [6 * (3 * e * e - 2 * e ** 3) + 3 * (2 * e ** 3 - 3 * e * e + e), 0, 0]), 1e-12);
  });

  it('an undershooting curve turns back before the first key about the same axis', () => {
    const curve: Ease = [0.4, -1, 0.6, 1];
    const t = new Timeline([{ frame: 0, matrix: rz(10), ease: curve }, { frame: 10, matrix: rz(50) }]);
    const e = applyEase(curve, 0.15);
    expect(e).toBeLessThan(-0.05);
    expectMatrix(t.evaluate(out, 1.5, 'polar-slerp'), rz(10 + 40 * e), 1e-12);
  });
});

describe('the spatial path is kept', () => {
  it('polar-slerp, monotone ease: the rotation stays on the arc, angle(q0, q) + angle(q, q1) = angle(q0, q1)', () => {
    fc.assert(fc.property(keyArb, keyArb, monotone, fc.integer({ min: 1, max: 40 }), unit, (m0, m1, ease, h, u) => {
      const t = new Timeline([{ frame: 0, matrix: m0, ease }, { frame: h, matrix: m1 }]);
      const q = parts(t.evaluate(out, u * h, 'polar-slerp')).q;
      const q0 = parts(m0).q;
      const q1 = parts(m1).q;
      expect(Math.abs(angle(q0, q) + angle(q, q1) - angle(q0, q1))).toBeLessThan(1e-9);
    }), { numRuns: 500 });
  });

  it('every mode, any ease: the eased frame is the linear timeline at the eased time (squad path included)', () => {
    const keys = [[0, rz(20, [0, 1, 0])], [7, compose([1, 2, 3], [1, 2, 0.5, 3], [1.5, 0.7, 1, 0.1])], [19, rz(-120, [4, 0, 1])], [30, I]] as const;
    const linear = new Timeline(keys.map(([frame, matrix]) => ({ frame, matrix })));
    const want = new Float64Array(16);
    fc.assert(fc.property(anyEase, fc.integer({ min: 0, max: 2 }), fc.double({ min: 0.001, max: 0.999, noNaN: true }),
      fc.constantFrom<Mode>('linear-matrix', 'polar-slerp', 'catmull-rom'), (ease, k, u, mode) => {
        const eased = new Timeline(keys.map(([frame, matrix], i) => ({ frame, matrix, ease: i === k ? ease : 'linear' })));
        const f0 = keys[k][0];
        const h = keys[k + 1][0] - f0;
        const e = applyEase(ease, u);
        if (e <= 0 || e >= 1) return;
        linear.evaluate(want, f0 + e * h, mode);
        expectMatrix(eased.evaluate(out, f0 + u * h, mode), want, 1e-11);
      }), { numRuns: 500 });
  });

  it('overshoot goes on along q0·exp(u·log(q0⁻¹q1)), lerps extrapolated', () => {
    fc.assert(fc.property(keyArb, keyArb, fc.double({ min: 0.5, max: 0.99, noNaN: true }), (m0, m1, u) => {
      const t = new Timeline([{ frame: 0, matrix: m0, ease: OVERSHOOT }, { frame: 10, matrix: m1 }]);
      const e = applyEase(OVERSHOOT, u);
      if (e <= 1) return;
      const a = parts(m0);
      const b = parts(m1);
      quatAlign(b.q, b.q, a.q);
      const rel = quatLog(new Float64Array(4), quatMultiply(new Float64Array(4), quatInvert(new Float64Array(4), a.q), b.q));
      const q = quatMultiply(new Float64Array(4), a.q, quatExp(rel, rel.map((x) => x * e)));
      const want = composeTransform(new Float64Array(16), lerpArray(new Float64Array(3), a.t, b.t, e), q, lerpArray(new Float64Array(9), a.s, b.s, e));
      expectMatrix(t.evaluate(out, 10 * u, 'polar-slerp'), want, 1e-11);
      const tc = hermite(new Float64Array(3), a.t, lerpArray(new Float64Array(3), a.t.map(() => 0), b.t.map((x, i) => (x - a.t[i]) / 20), 1), b.t,
        b.t.map((x, i) => (x - a.t[i]) / 20), 10, e);
      const sc = hermite(new Float64Array(9), a.s, b.s.map((x, i) => (x - a.s[i]) / 20), b.s, b.s.map((x, i) => (x - a.s[i]) / 20), 10, e);
      expectMatrix(t.evaluate(out, 10 * u, 'catmull-rom'), composeTransform(new Float64Array(16), tc, q, sc), 1e-10);
    }), { numRuns: 300 });
  });
});

describe('hold and step', () => {
  const keys = [[0, rz(20, [0, 1, 0])], [7, compose([1, 2, 3], [1, 2, 0.5, 3], [1.5, 0.7, 1, 0.1])], [19, rz(-120, [4, 0, 1])], [30, I]] as const;
  const held = new Timeline(keys.map(([frame, matrix], i) => ({ frame, matrix, ease: (i === 1 ? 'hold' : 'ease') as Ease })));
  const plain = new Timeline(keys.map(([frame, matrix]) => ({ frame, matrix })));
  const want = new Float64Array(16);

  for (const mode of MODES) {
    it(`${mode}: hold equals step on its segment, the key's own matrix until the next key`, () => {
      for (let f = 7; f < 19; f += 0.25) {
        expect(Array.from(held.evaluate(out, f, mode))).toEqual(Array.from(plain.evaluate(want, f, 'step')));
        expect(held.heldKey).toBe(1);
      }
      expect(Array.from(held.evaluate(out, 19, mode))).toEqual(Array.from(held.matrixAt(19) as Float64Array));
    });
  }

  it('step ignores eases everywhere', () => {
    for (let f = -2; f < 33; f += 0.37) expect(Array.from(held.evaluate(out, f, 'step'))).toEqual(Array.from(plain.evaluate(want, f, 'step')));
  });

  it('the engine reports no change while a hold segment plays', () => {
    const engine = new Engine([{ name: 'a', parent: -1, timeline: held, mode: 'polar-slerp' }], { start: 0, end: 30, fps: 24, mode: 'polar-slerp' });
    engine.setFrame(8);
    expect(Array.from(engine.update())).toEqual([0]);
    engine.setFrame(12.5);
    expect(Array.from(engine.update())).toEqual([]);
    engine.setFrame(19.5);
    expect(Array.from(engine.update())).toEqual([0]);
  });
});

describe('linear keys of an eased timeline', () => {
  it('give bit for bit what the all-linear timeline gives, in every mode', () => {
    const keys = [[0, rz(20, [0, 1, 0])], [7, compose([1, 2, 3], [1, 2, 0.5, 3], [1.5, 0.7, 1, 0.1])], [19, rz(-120, [4, 0, 1])], [30, I]] as const;
    const mixed = new Timeline(keys.map(([frame, matrix], i) => ({ frame, matrix, ease: (i === 1 ? 'ease-in' : 'linear') as Ease })));
    const plain = new Timeline(keys.map(([frame, matrix]) => ({ frame, matrix })));
    const want = new Float64Array(16);
    for (const mode of MODES) {
      for (let f = -2; f < 33; f += 0.37) {
        if (f > 7 && f < 19) continue;
        expect(Array.from(mixed.evaluate(out, f, mode))).toEqual(Array.from(plain.evaluate(want, f, mode)));
      }
    }
  });
});
