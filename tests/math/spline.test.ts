// Catmull-Rom (the handout's uniform basis form and the time-aware Hermite
// form), Hermite segments and elementwise lerp.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { catmullRomTangent, catmullRomUniform, hermite, lerpArray } from '../../src/math/index';
import { maxAbsDiff } from './helpers';

const coord = fc.double({ min: -100, max: 100, noNaN: true });
const vecArb = (n: number) => fc.array(coord, { minLength: n, maxLength: n }).map((a) => Float64Array.from(a));
const tArb = fc.double({ min: 0, max: 1, noNaN: true });
const hArb = fc.double({ min: 0.5, max: 50, noNaN: true });

/** The handout's formula, written out: ½·[1 t t² t³]·M·[P0 P1 P2 P3]ᵀ. */
function handout(p: Float64Array[], t: number): Float64Array {
  const M = [[0, 2, 0, 0], [-1, 0, 1, 0], [2, -5, 4, -1], [-1, 3, -3, 1]];
  const T = [1, t, t * t, t * t * t];
  const out = new Float64Array(p[0].length);
  for (let i = 0; i < out.length; i++) {
    let s = 0;
    for (let r = 0; r < 4; r++) for (let c = 0; c < 4; c++) s += T[r] * M[r][c] * p[c][i];
    out[i] = 0.5 * s;
  }
  return out;
}

/** Time-aware spline through keys (frames f, values p), with duplicated ends. */
function timeAware(frames: number[], p: Float64Array[], f: number): Float64Array {
  let k = 0;
  while (k < frames.length - 2 && f > frames[k + 1]) k++;
  const tangent = (i: number) => {
    const prev = i > 0 ? i - 1 : i, next = i < frames.length - 1 ? i + 1 : i;
    const hPrev = i > 0 ? frames[i] - frames[i - 1] : frames[i + 1] - frames[i];
    const hNext = i < frames.length - 1 ? frames[i + 1] - frames[i] : hPrev;
    return catmullRomTangent(new Float64Array(p[i].length), p[prev], p[i], p[next], hPrev, hNext);
  };
  const h = frames[k + 1] - frames[k];
  return hermite(new Float64Array(p[k].length), p[k], tangent(k), p[k + 1], tangent(k + 1), h, (f - frames[k]) / h);
}

describe('catmullRomUniform', () => {
  it('equals the handout’s matrix formula and passes through its middle keys', () => {
    fc.assert(
      fc.property(vecArb(3), vecArb(3), vecArb(3), vecArb(3), tArb, (p0, p1, p2, p3, t) => {
        const out = new Float64Array(3);
        expect(catmullRomUniform(out, p0, p1, p2, p3, t)).toBe(out);
        expect(maxAbsDiff(out, handout([p0, p1, p2, p3], t))).toBeLessThanOrEqual(1e-12);
        expect(maxAbsDiff(catmullRomUniform(new Float64Array(3), p0, p1, p2, p3, 0), p1)).toBe(0);
        expect(maxAbsDiff(catmullRomUniform(new Float64Array(3), p0, p1, p2, p3, 1), p2)).toBeLessThanOrEqual(1e-13);
      }),
    );
  });

  it('hand values: a straight line stays straight; a step eases in and out', () => {
    const line = catmullRomUniform(new Float64Array(1), [0], [1], [2], [3], 0.25);
    expect(line[0]).toBe(1.25);
    // Weights at t = ½ are (−1/16, 9/16, 9/16, −1/16).
    const s = catmullRomUniform(new Float64Array(1), [0], [0], [1], [1], 0.5);
    expect(s[0]).toBe(0.5);
    const w = catmullRomUniform(new Float64Array(4), [1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1], 0.5);
    expect(Array.from(w)).toEqual([-1 / 16, 9 / 16, 9 / 16, -1 / 16]);
  });

  it('works over 9-component stretch matrices and allows out to alias an input', () => {
    fc.assert(
      fc.property(vecArb(9), vecArb(9), vecArb(9), vecArb(9), tArb, (p0, p1, p2, p3, t) => {
        const expected = catmullRomUniform(new Float64Array(9), p0, p1, p2, p3, t);
        const alias = Float64Array.from(p1);
        expect(catmullRomUniform(alias, p0, alias, p2, p3, t)).toBe(alias);
        expect(Array.from(alias)).toEqual(Array.from(expected));
      }),
    );
  });
});

describe('catmullRomTangent + hermite (time-aware)', () => {
  it('equals the uniform form exactly for even spacing (any frame step h)', () => {
    fc.assert(
      fc.property(vecArb(3), vecArb(3), vecArb(3), vecArb(3), tArb, hArb, (p0, p1, p2, p3, t, h) => {
        const v1 = catmullRomTangent(new Float64Array(3), p0, p1, p2, h, h);
        const v2 = catmullRomTangent(new Float64Array(3), p1, p2, p3, h, h);
        const out = new Float64Array(3);
        expect(hermite(out, p1, v1, p2, v2, h, t)).toBe(out);
        expect(maxAbsDiff(out, catmullRomUniform(new Float64Array(3), p0, p1, p2, p3, t))).toBeLessThanOrEqual(1e-12);
      }),
    );
  });

  it('hand value: tangent (hNext·d0 + hPrev·d1)/(hPrev + hNext)', () => {
    // Keys 0 → 2 over 2 frames (d0 = 1), 2 → 8 over 3 frames (d1 = 2):
    // (3·1 + 2·2)/5 = 7/5 per frame.
    const v = catmullRomTangent(new Float64Array(1), [0], [2], [8], 2, 3);
    expect(v[0]).toBeCloseTo(1.4, 15);
  });

  it('duplicated end keys (pPrev = p, hPrev = hNext) match the uniform form with a duplicated point', () => {
    fc.assert(
      fc.property(vecArb(3), vecArb(3), vecArb(3), tArb, hArb, (p1, p2, p3, t, h) => {
        const v1 = catmullRomTangent(new Float64Array(3), p1, p1, p2, h, h);
        const v2 = catmullRomTangent(new Float64Array(3), p1, p2, p3, h, h);
        const a = hermite(new Float64Array(3), p1, v1, p2, v2, h, t);
        expect(maxAbsDiff(a, catmullRomUniform(new Float64Array(3), p1, p1, p2, p3, t))).toBeLessThanOrEqual(1e-12);
        const w2 = catmullRomTangent(new Float64Array(3), p2, p3, p3, h, h);
        const b = hermite(new Float64Array(3), p2, v2, p3, w2, h, t);
        expect(maxAbsDiff(b, catmullRomUniform(new Float64Array(3), p1, p2, p3, p3, t))).toBeLessThanOrEqual(1e-12);
      }),
    );
  });

  it('passes through keys and has continuous velocity at keys for uneven spacing', () => {
    const gaps = fc.array(fc.integer({ min: 2, max: 40 }), { minLength: 3, maxLength: 5 });
    fc.assert(
      fc.property(gaps, fc.array(vecArb(3), { minLength: 6, maxLength: 6 }), (g, values) => {
        const frames = [0];
        for (const d of g) frames.push(frames[frames.length - 1] + d);
        const p = values.slice(0, frames.length);
        for (let i = 0; i < frames.length; i++) {
          expect(maxAbsDiff(timeAware(frames, p, frames[i]), p[i])).toBeLessThanOrEqual(1e-12);
        }
        const e = 1e-3;
        for (let i = 1; i < frames.length - 1; i++) {
          const f = frames[i];
          // Second-order one-sided differences, each within one segment.
          const left = timeAware(frames, p, f).map((v, k) =>
            (3 * v - 4 * timeAware(frames, p, f - e)[k] + timeAware(frames, p, f - 2 * e)[k]) / (2 * e));
          const right = timeAware(frames, p, f).map((v, k) =>
            (-3 * v + 4 * timeAware(frames, p, f + e)[k] - timeAware(frames, p, f + 2 * e)[k]) / (2 * e));
          // Difference error ~ε²·|p'''| ≤ 1e-6 · (values ≤ 100 over ≥ 2 frames).
          expect(maxAbsDiff(left, right)).toBeLessThanOrEqual(1e-4);
        }
      }),
      { numRuns: 100 },
    );
  });

  it('the uniform form is not C1 in time for uneven spacing (the reason for the time-aware form)', () => {
    // Keys at frames 0, 1, 11 with values 0, 1, 2: uniform Catmull-Rom per
    // segment gives velocity ½(2−0)/1 = 1 per frame leaving key 1 backwards and
    // ½(2−0)/10 = 0.1 per frame forwards.
    const e = 1e-6;
    const before = (catmullRomUniform(new Float64Array(1), [0], [0], [1], [2], 1)[0]
      - catmullRomUniform(new Float64Array(1), [0], [0], [1], [2], 1 - e)[0]) / e;
    const after = (catmullRomUniform(new Float64Array(1), [0], [1], [2], [2], e)[0] - 1) / (10 * e);
    expect(before).toBeCloseTo(1, 5);
    expect(after).toBeCloseTo(0.1, 5);
    const v = catmullRomTangent(new Float64Array(1), [0], [1], [2], 1, 10);
    expect(v[0]).toBeCloseTo((10 * 1 + 1 * 0.1) / 11, 15);
  });

  it('allow out to alias inputs and return out', () => {
    const p0 = Float64Array.of(0, 1), p = Float64Array.of(2, 3), p2 = Float64Array.of(8, 5);
    const expected = catmullRomTangent(new Float64Array(2), p0, p, p2, 2, 3);
    const alias = Float64Array.from(p);
    expect(catmullRomTangent(alias, p0, alias, p2, 2, 3)).toBe(alias);
    expect(Array.from(alias)).toEqual(Array.from(expected));
    const v0 = Float64Array.of(1, 1), v1 = Float64Array.of(-1, 2);
    const h = hermite(new Float64Array(2), p0, v0, p2, v1, 4, 0.3);
    const a2 = Float64Array.from(p2);
    expect(hermite(a2, p0, v0, a2, v1, 4, 0.3)).toBe(a2);
    expect(Array.from(a2)).toEqual(Array.from(h));
    expect(Array.from(hermite(new Float64Array(2), p0, v0, p2, v1, 4, 0))).toEqual([0, 1]);
    expect(Array.from(hermite(new Float64Array(2), p0, v0, p2, v1, 4, 1))).toEqual([8, 5]);
  });
});

describe('lerpArray', () => {
  it('is exact at the ends, linear between, and allows aliasing', () => {
    fc.assert(
      fc.property(vecArb(9), vecArb(9), tArb, (a, b, t) => {
        expect(maxAbsDiff(lerpArray(new Float64Array(9), a, b, 0), a)).toBe(0);
        expect(maxAbsDiff(lerpArray(new Float64Array(9), a, b, 1), b)).toBe(0);
        const out = new Float64Array(9);
        expect(lerpArray(out, a, b, t)).toBe(out);
        for (let i = 0; i < 9; i++) expect(Math.abs(out[i] - ((1 - t) * a[i] + t * b[i]))).toBeLessThanOrEqual(1e-13);
        const alias = Float64Array.from(a);
        expect(lerpArray(alias, alias, b, t)).toBe(alias);
        expect(Array.from(alias)).toEqual(Array.from(out));
      }),
    );
    expect(Array.from(lerpArray(new Float64Array(2), [0, 10], [4, 20], 0.25))).toEqual([1, 12.5]);
  });
});
