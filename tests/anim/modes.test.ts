// Each interpolation mode on small timelines, against values worked by hand
// (or, for catmull-rom on even keys, the handout's basis-matrix formula).
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { MODES, type Mode, Timeline } from '../../src/anim';
import { catmullRomUniform, decomposeTransform } from '../../src/math';
import { I, RZ180, RZ90, expectMatrix, rz, tr } from './helpers';

const out = new Float64Array(16);
const C45 = Math.SQRT1_2;

function tl(...keys: [number, number[]][]): Timeline {
  return new Timeline(keys.map(([frame, matrix]) => ({ frame, matrix })));
}

function at(t: Timeline, frame: number, mode: Mode): number[] {
  return Array.from(t.evaluate(out, frame, mode));
}

describe('every mode', () => {
  const t = tl([10, rz(30, [1, 2, 3])], [20, [2, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 4, 5, 6, 1]], [30, rz(-100)]);
  for (const mode of MODES) {
    it(`${mode}: holds the first key before it, the last after it, and hits every key exactly`, () => {
      expect(at(t, -1e6, mode)).toEqual(rz(30, [1, 2, 3]));
      expect(at(t, 9.999, mode)).toEqual(rz(30, [1, 2, 3]));
      expect(at(t, 30.001, mode)).toEqual(rz(-100));
      expect(at(t, 1e6, mode)).toEqual(rz(-100));
      for (const f of t.frames()) expect(at(t, f, mode)).toEqual(Array.from(t.matrixAt(f) as Float64Array));
    });
  }

  it('a single key holds everywhere', () => {
    const one = tl([5, tr(1, 2, 3)]);
    for (const mode of MODES) for (const f of [-3, 5, 5.5, 900]) expect(at(one, f, mode)).toEqual(tr(1, 2, 3));
  });
});

describe('step', () => {
  const t = tl([0, I], [10, tr(5, 0, 0)], [20, RZ90]);
  it('holds the previous key until the next one, also at sub-frames', () => {
    expect(at(t, 4.5, 'step')).toEqual(I);
    expect(at(t, 9.999, 'step')).toEqual(I);
    expect(at(t, 10, 'step')).toEqual(tr(5, 0, 0));
    expect(at(t, 19.5, 'step')).toEqual(tr(5, 0, 0));
    expect(at(t, 20, 'step')).toEqual(RZ90);
  });
});

describe('linear-matrix', () => {
  it('halfway through a 180° turn about z collapses the 2x2 block to zero', () => {
    const t = tl([0, I], [10, RZ180]);
    expect(at(t, 5, 'linear-matrix')).toEqual([0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
    expect(at(t, 2.5, 'linear-matrix')).toEqual([0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
  });

  it('lerps every entry, translation included', () => {
    const t = tl([0, tr(0, 0, 0)], [4, [0, 3, 0, 0, -2, 0, 0, 0, 0, 0, 1, 0, 4, 2, 0, 1]]);
    expect(at(t, 1, 'linear-matrix')).toEqual([0.75, 0.75, 0, 0, -0.5, 0.75, 0, 0, 0, 0, 1, 0, 1, 0.5, 0, 1]);
  });
});

describe('polar-slerp', () => {
  it('a 90° turn is exactly 45° halfway and 22.5° a quarter of the way', () => {
    const t = tl([0, I], [10, RZ90]);
    expectMatrix(at(t, 5, 'polar-slerp'), [C45, C45, 0, 0, -C45, C45, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], 1e-15);
    expectMatrix(at(t, 2.5, 'polar-slerp'), rz(22.5), 1e-15);
  });

  it('a 180° turn stays rigid: 90° halfway, where linear-matrix collapses', () => {
    const t = tl([0, I], [10, RZ180]);
    expectMatrix(at(t, 5, 'polar-slerp'), RZ90, 1e-15);
  });

  it('lerps translation and stretch, slerps rotation: Rz90·diag(3,2,1) halfway is Rz45·diag(2,2,1)', () => {
    const m1 = [0, 3, 0, 0, -2, 0, 0, 0, 0, 0, 1, 0, 8, 0, -4, 1];
    const t = tl([0, [1, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]], [10, m1]);
    const r2 = Math.SQRT2;
    expectMatrix(at(t, 5, 'polar-slerp'), [r2, r2, 0, 0, -r2, r2, 0, 0, 0, 0, 1, 0, 4, 0, -2, 1], 1e-14);
  });

  it('a mirrored key (negative determinant) keeps the reflection in the stretch', () => {
    // Rz90·diag(-1,2,3) = R·S with R = Rz90, S = diag(-1,2,3); halfway: Rz45·diag(0,1.5,2).
    const mirrored = [0, -1, 0, 0, -2, 0, 0, 0, 0, 0, 3, 0, 0, 0, 0, 1];
    const t = tl([0, I], [10, mirrored]);
    expectMatrix(at(t, 5, 'polar-slerp'), [0, 0, 0, 0, -1.5 * C45, 1.5 * C45, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1], 1e-14);
    expectMatrix(at(t, 2.5, 'polar-slerp'), [
      0.5 * Math.cos(Math.PI / 8), 0.5 * Math.sin(Math.PI / 8), 0, 0,
      -1.25 * Math.sin(Math.PI / 8), 1.25 * Math.cos(Math.PI / 8), 0, 0, 0, 0, 1.5, 0, 0, 0, 0, 1,
    ], 1e-14);
  });

  it('evaluates sub-frames on uneven segments', () => {
    const t = tl([0, I], [4, I], [16, RZ90]);
    expectMatrix(at(t, 7, 'polar-slerp'), rz(22.5), 1e-15);
    expectMatrix(at(t, 10, 'polar-slerp'), rz(45), 1e-15);
  });
});

describe('catmull-rom', () => {
  // Translations x = 0, 10, 30, 30 at frames 0, 10, 20, 30; worked with the
  // handout's P(t) = ½[1 t t² t³]·B·[P0 P1 P2 P3], end keys duplicated.
  const xs = [0, 10, 30, 30];
  const t = tl(...xs.map((x, i): [number, number[]] => [10 * i, tr(x, 0, 0)]));
  it('matches the handout formula by hand on evenly spaced keys', () => {
    expect(at(t, 15, 'catmull-rom')[12]).toBeCloseTo(20.625, 12);
    expect(at(t, 12, 'catmull-rom')[12]).toBeCloseTo(13.68, 12);
    expect(at(t, 5, 'catmull-rom')[12]).toBeCloseTo(3.75, 12);
    expect(at(t, 25, 'catmull-rom')[12]).toBeCloseTo(31.25, 12);
    expect(at(t, 15, 'catmull-rom')).toEqual([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, at(t, 15, 'catmull-rom')[12], 0, 0, 1]);
  });

  it('equals the uniform basis-matrix form for random even keys (translation and stretch)', () => {
    const key = fc.array(fc.double({ min: -10, max: 10, noNaN: true }), { minLength: 3, maxLength: 3 });
    fc.assert(fc.property(fc.array(key, { minLength: 2, maxLength: 6 }), fc.integer({ min: 1, max: 7 }), fc.double({ min: 0, max: 1, noNaN: true }), (ps, h, u) => {
      const mats = ps.map(([a, b, c]) => [2 + a / 10, 0.3, 0, 0, 0.3, 2 + b / 10, 0, 0, 0, 0, 1, 0, a, b, c, 1]);
      const line = tl(...mats.map((m, i): [number, number[]] => [h * i, m]));
      const seg = Math.min(ps.length - 2, Math.floor(u * (ps.length - 1)));
      const frac = u * (ps.length - 1) - seg;
      const p = (i: number) => ps[Math.max(0, Math.min(ps.length - 1, i))];
      const expected = catmullRomUniform(new Float64Array(3), p(seg - 1), p(seg), p(seg + 1), p(seg + 2), frac);
      const got = at(line, h * (seg + frac), 'catmull-rom');
      for (let i = 0; i < 3; i++) expect(got[12 + i]).toBeCloseTo(expected[i], 10);
      const s = new Float64Array(9);
      decomposeTransform(new Float64Array(3), new Float64Array(4), s, got);
      const sx = (i: number) => 2 + p(i)[0] / 10;
      const sxExpected = catmullRomUniform(new Float64Array(1), [sx(seg - 1)], [sx(seg)], [sx(seg + 1)], [sx(seg + 2)], frac)[0];
      expect(s[0]).toBeCloseTo(sxExpected, 9);
    }), { numRuns: 200 });
  });

  it('squad turns at constant speed through evenly spaced equal turns (interior segment)', () => {
    const r = tl([0, rz(0)], [10, rz(30)], [20, rz(60)], [30, rz(90)]);
    expectMatrix(at(r, 15, 'catmull-rom'), rz(45), 1e-14);
    expectMatrix(at(r, 12, 'catmull-rom'), rz(36), 1e-14);
  });

  it('is C1 across keys on uneven spacing (equal one-sided velocities)', () => {
    const keys: [number, number[]][] = [[0, rz(0, [0, 0, 0])], [3, rz(40, [2, 1, 0])], [11, rz(100, [3, 5, 1])], [12, rz(110, [0, 6, 2])], [30, rz(20, [9, 0, 0])]];
    const line = tl(...keys);
    const e = 1e-6;
    for (const f of [3, 11, 12]) {
      const before = at(line, f - e, 'catmull-rom');
      const key = at(line, f, 'catmull-rom');
      const after = at(line, f + e, 'catmull-rom');
      for (const i of [0, 1, 4, 12, 13, 14]) {
        const left = (key[i] - before[i]) / e;
        const right = (after[i] - key[i]) / e;
        expect(Math.abs(left - right)).toBeLessThan(1e-4 * (1 + Math.abs(left)));
      }
    }
  });
});
