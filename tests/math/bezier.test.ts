// The cubic-bezier timing function: the CSS presets at sample points (values
// worked out with exact rational arithmetic, 120 bisection steps on the
// Bernstein form, rounded to 20 digits), and properties of the solver
// against an independent bisection written here.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  BEZIER_COEFFICIENTS, BEZIER_PREPARED, BEZIER_TABLE_INTERVALS, bezierCoefficients, bezierEase, bezierEaseAt, bezierEasePrepared, bezierPrepare, bezierSolve, bezierX, bezierY,
  cubicBezier,
} from '../../src/math/index';

/** Bernstein form of one coordinate (control values p1, p2; ends 0 and 1). */
const bern = (p1: number, p2: number, s: number) => 3 * (1 - s) * (1 - s) * s * p1 + 3 * (1 - s) * s * s * p2 + s * s * s;

/** Derivative of the Bernstein form in s. */
const dbern = (p1: number, p2: number, s: number) => 3 * (1 - s) * (1 - s) * p1 + 6 * (1 - s) * s * (p2 - p1) + 3 * s * s * (1 - p2);

/** The s where x(s) = u, by 200 bisection steps on the Bernstein form. */
function referenceS(x1: number, x2: number, u: number): number {
  let lo = 0;
  let hi = 1;
  for (let i = 0; i < 200; i++) {
    const m = 0.5 * (lo + hi);
    if (bern(x1, x2, m) < u) lo = m;
    else hi = m;
  }
  return 0.5 * (lo + hi);
}

/** y at the s where x(s) = u. */
const reference = (x1: number, y1: number, x2: number, y2: number, u: number) => bern(y1, y2, referenceS(x1, x2, u));

/**
 * 1e-9, plus what the problem's own conditioning allows: x(s) is evaluated to
 * a few ulps (~1e-15 absolute), which moves y by |dy/du| times that.
 */
function tolerance(x1: number, y1: number, x2: number, y2: number, u: number): number {
  const s = referenceS(x1, x2, u);
  return 1e-9 + Math.abs(dbern(y1, y2, s) / dbern(x1, x2, s)) * 1e-15;
}

/** The prepared layout (math/bezier.ts): coefficients, the node table, then per interval 8 numbers: its flag, its quintic, one unused. */
const N = BEZIER_TABLE_INTERVALS;
const BLOCKS = BEZIER_COEFFICIENTS + N + 1;
/** Interval j's flag in a prepared curve at offset o. */
const flagAt = (c: Float64Array, j: number, o = 0) => c[o + BLOCKS + 8 * j];
/** Every interval's flag. */
const flagsOf = (c: Float64Array, o = 0) => Array.from({ length: N }, (_, j) => flagAt(c, j, o));
/** The flag values of math/bezier.ts. */
const [REFUSED, UNCHECKED, POLYNOMIAL] = [0, 2, 3];
const coefficients = (x1: number, y1: number, x2: number, y2: number) => bezierCoefficients(new Float64Array(6), 0, x1, y1, x2, y2);
const unit = fc.double({ min: 0, max: 1, noNaN: true });
const yArb = fc.double({ min: -1, max: 2, noNaN: true });
const curve = fc.tuple(unit, yArb, unit, yArb);
const monotoneCurve = fc.tuple(unit, unit, unit, unit);

describe('CSS presets', () => {
  const samples = [0.1, 0.25, 0.5, 0.75, 0.9];
  const presets: [string, [number, number, number, number], number[]][] = [
    ['ease', [0.25, 0.1, 0.25, 1], [0.09479630571604324626, 0.40851059135539587059, 0.80240338758485698951, 0.96045897834897408422, 0.99431647748455636886]],
    ['ease-in', [0.42, 0, 1, 1], [0.0170266096515629418, 0.09346465071882485924, 0.31535681257253930425, 0.62186186917489020266, 0.83942784576246652935]],
    ['ease-out', [0, 0, 0.58, 1], [0.16057215423753347064, 0.37813813082510979733, 0.68464318742746069574, 0.90653534928117514075, 0.98297339034843705819]],
    ['ease-in-out', [0.42, 0, 0.58, 1], [0.01972245354831119562, 0.12916193104731981164, 0.5, 0.87083806895268018835, 0.98027754645168880437]],
  ];
  for (const [name, [x1, y1, x2, y2], values] of presets) {
    it(`${name} matches the exact values at ${samples.join(', ')}`, () => {
      samples.forEach((u, i) => expect(Math.abs(cubicBezier(x1, y1, x2, y2, u) - values[i])).toBeLessThan(1e-12));
    });
  }
});

describe('bezierCoefficients', () => {
  it('writes at the offset, returns out, and reproduces the Bernstein form', () => {
    const out = new Float64Array(10).fill(7);
    expect(bezierCoefficients(out, 3, 0.25, 0.1, 0.25, 1)).toBe(out);
    expect([out[0], out[1], out[2], out[9]]).toEqual([7, 7, 7, 7]);
    expect(BEZIER_COEFFICIENTS).toBe(6);
    fc.assert(fc.property(curve, unit, ([x1, y1, x2, y2], s) => {
      const c = coefficients(x1, y1, x2, y2);
      expect(Math.abs(bezierX(c, 0, s) - bern(x1, x2, s))).toBeLessThan(1e-14);
      expect(Math.abs(bezierY(c, 0, s) - bern(y1, y2, s))).toBeLessThan(1e-14);
    }));
  });
});

describe('bezierSolve and bezierEase', () => {
  it('x(s) = u to 1e-9 (in fact to 1e-12) for any curve', () => {
    fc.assert(fc.property(curve, unit, ([x1, y1, x2, y2], u) => {
      const c = coefficients(x1, y1, x2, y2);
      const s = bezierSolve(c, 0, u);
      expect(s).toBeGreaterThanOrEqual(0);
      expect(s).toBeLessThanOrEqual(1);
      expect(Math.abs(bezierX(c, 0, s) - u)).toBeLessThan(1e-12);
    }), { numRuns: 3000 });
  });

  it('y agrees with an independent bisection to 1e-9 (where rounding in x allows it)', () => {
    fc.assert(fc.property(curve, unit, ([x1, y1, x2, y2], u) => {
      const got = bezierEase(coefficients(x1, y1, x2, y2), 0, u);
      expect(Math.abs(got - reference(x1, y1, x2, y2, u))).toBeLessThan(tolerance(x1, y1, x2, y2, u));
    }), { numRuns: 3000 });
  });

  it('y to 1e-9 on a grid over the presets and curves with steep or flat ends', () => {
    const curves = [[0.25, 0.1, 0.25, 1], [0.42, 0, 1, 1], [0, 0, 0.58, 1], [0.42, 0, 0.58, 1], [0, 2, 1, -1], [0.9, -1, 0.1, 2], [0.5, 2, 0.5, -1], [0.05, 0, 0.95, 1]];
    for (const [x1, y1, x2, y2] of curves) {
      for (let u = 1 / 64; u < 1; u += 1 / 64) expect(Math.abs(cubicBezier(x1, y1, x2, y2, u) - reference(x1, y1, x2, y2, u))).toBeLessThan(1e-9);
    }
  });

  it('the hardest flat spots: x1 = 1, x2 = 0 (x flat at s = 1/2) and the steepest y', () => {
    for (const u of [0.3, 0.49, 0.4999, 0.5001, 0.51, 0.7]) {
      expect(Math.abs(cubicBezier(1, 2, 0, -1, u) - reference(1, 2, 0, -1, u))).toBeLessThan(1e-9);
      expect(Math.abs(cubicBezier(0, 2, 0, 2, u) - reference(0, 2, 0, 2, u))).toBeLessThan(1e-9);
      expect(Math.abs(cubicBezier(1, -1, 1, -1, u) - reference(1, -1, 1, -1, u))).toBeLessThan(1e-9);
    }
  });

  it('is monotone in u for a monotone curve (y1, y2 in [0, 1]), up to the rounding of a flat x', () => {
    fc.assert(fc.property(monotoneCurve, unit, unit, ([x1, y1, x2, y2], a, b) => {
      const c = coefficients(x1, y1, x2, y2);
      const [u0, u1] = a <= b ? [a, b] : [b, a];
      // Where x is flat (x2 = 1 near u = 1, say) rounding in x moves y by up to |dy/du|·1e-15: tolerance() allows it.
      const rounding = (u: number) => tolerance(x1, y1, x2, y2, u) - 1e-9;
      expect(bezierEase(c, 0, u0)).toBeLessThanOrEqual(bezierEase(c, 0, u1) + 1e-10 + rounding(u0) + rounding(u1));
    }), { numRuns: 2000 });
  });

  it('monotone within rounding at a flat end: the case fast-check once found (x2 = 1, u a few ulps below 1)', () => {
    const [x1, y1, x2, y2, u0, u1] = [0.9646692531950163, 0.4989062740928057, 1, 0.1177486777853913, 0.9999999999999998, 0.9999999999999999];
    const c = coefficients(x1, y1, x2, y2);
    const drop = bezierEase(c, 0, u0) - bezierEase(c, 0, u1);
    expect(drop).toBeGreaterThan(1e-10); // a real rounding effect, not a test artefact
    expect(drop).toBeLessThan(tolerance(x1, y1, x2, y2, u0) + tolerance(x1, y1, x2, y2, u1));
  });

  it('endpoints are exact, and inputs beyond them clamp', () => {
    fc.assert(fc.property(curve, ([x1, y1, x2, y2]) => {
      const c = coefficients(x1, y1, x2, y2);
      expect(bezierEase(c, 0, 0)).toBe(0);
      expect(bezierEase(c, 0, 1)).toBe(1);
      expect(bezierEase(c, 0, -0.5)).toBe(0);
      expect(bezierEase(c, 0, 1.5)).toBe(1);
      expect([bezierSolve(c, 0, 0), bezierSolve(c, 0, 1)]).toEqual([0, 1]);
    }));
  });

  it('the linear curve (x = y control points on the diagonal) is the identity', () => {
    fc.assert(fc.property(unit, unit, unit, (p, q, u) => {
      expect(Math.abs(cubicBezier(p, p, q, q, u) - u)).toBeLessThan(1e-11);
    }));
  });

  it('bezierEaseAt replaces ref.t in place, as bezierEasePrepared returns it', () => {
    const c = bezierPrepare(new Float64Array(2 + BEZIER_PREPARED), 2, 0.25, 0.1, 0.25, 1);
    for (const u of [-1, 0, 0.1, 0.5, 0.93, 1, 3]) {
      const ref = { t: u };
      bezierEaseAt(ref, c, 2);
      expect(ref.t).toBe(bezierEasePrepared(c, 2, u));
    }
    const ref = { t: 0.5 };
    bezierEaseAt(ref, c, 2);
    expect(Math.abs(ref.t - 0.80240338758485698951)).toBeLessThan(1e-12);
  });

  it('reads the curve at an offset', () => {
    const c = new Float64Array(4 + 6);
    bezierCoefficients(c, 4, 0.42, 0, 0.58, 1);
    expect(bezierEase(c, 4, 0.5)).toBeCloseTo(0.5, 15);
    expect(Math.abs(bezierEase(c, 4, 0.25) - 0.12916193104731981164)).toBeLessThan(1e-12);
  });
});

describe('bezierPrepare and bezierEasePrepared', () => {
  const prepared = (x1: number, y1: number, x2: number, y2: number) => bezierPrepare(new Float64Array(BEZIER_PREPARED), 0, x1, y1, x2, y2);

  it('writes the coefficients, a table of s at u = j/N, a flag and a quintic per interval, returning out', () => {
    const out = new Float64Array(3 + BEZIER_PREPARED);
    expect(bezierPrepare(out, 3, 0.42, 0, 0.58, 1)).toBe(out);
    expect(Array.from(out.subarray(3, 9))).toEqual(Array.from(coefficients(0.42, 0, 0.58, 1)));
    expect(N).toBe(256);
    expect(BEZIER_PREPARED).toBe(6 + (N + 1) + 8 * N);
    expect([out[3 + 6], out[3 + 6 + N / 2], out[3 + 6 + N]]).toEqual([0, 0.5, 1]);
    // Flags are decided on first use; ease-in-out is smooth everywhere, so every interval takes its quintic.
    expect(flagsOf(out, 3).every((f) => f === UNCHECKED)).toBe(true);
    for (let j = 0; j < N; j++) bezierEasePrepared(out, 3, (j + 0.5) / N);
    expect(flagsOf(out, 3).every((f) => f === POLYNOMIAL)).toBe(true);
  });

  it("an interval's quintic meets y, dy/du and d²y/du² of the curve at both ends", () => {
    const [x1, y1, x2, y2] = [0.25, 0.1, 0.25, 1];
    const c = prepared(x1, y1, x2, y2);
    const j = 100;
    bezierEasePrepared(c, 0, (j + 0.5) / N);
    expect(flagAt(c, j)).toBe(POLYNOMIAL);
    const q = Array.from(c.subarray(BLOCKS + 8 * j + 1, BLOCKS + 8 * j + 7));
    const p = (t: number) => q.reduceRight((acc, k) => acc * t + k, 0);
    const dp = (t: number) => q.reduceRight((acc, k, i) => (i === 0 ? acc : acc * t + i * k), 0);
    // Derivatives of y(u) by central differences of the plain solver (in the local t, dt = N du).
    const y = (u: number) => bezierEase(c, 0, u);
    for (const e of [0, 1]) {
      const u = (j + e) / N;
      expect(Math.abs(p(e) - y(u))).toBeLessThan(1e-15);
      const h = 1e-6;
      const slope = ((y(u + h) - y(u - h)) / (2 * h)) / N;
      expect(Math.abs(dp(e) - slope)).toBeLessThan(1e-8);
      const curvature = ((y(u + h * 100) - 2 * y(u) + y(u - h * 100)) / (h * 100) ** 2) / (N * N);
      const ddp = q.reduceRight((acc, k, i) => (i < 2 ? acc : acc * e + i * (i - 1) * k), 0);
      expect(Math.abs(ddp - curvature)).toBeLessThan(1e-6);
    }
  });

  it('gives the same bits whichever intervals were used first', () => {
    fc.assert(fc.property(curve, fc.array(unit, { minLength: 1, maxLength: 40 }), ([x1, y1, x2, y2], us) => {
      const fresh = us.map((u) => bezierEasePrepared(prepared(x1, y1, x2, y2), 0, u));
      const warm = prepared(x1, y1, x2, y2);
      for (const u of [...us].reverse()) bezierEasePrepared(warm, 0, u);
      for (let j = 0; j < N; j++) bezierEasePrepared(warm, 0, (j + 0.25) / N);
      expect(us.map((u) => bezierEasePrepared(warm, 0, u))).toEqual(fresh);
    }), { numRuns: 200 });
  });

  it('certifies neither path next to a flat end of x (ease-in: x2 = 1; ease-out: x1 = 0), the quintic elsewhere', () => {
    const flags = (x1: number, y1: number, x2: number, y2: number) => {
      const c = prepared(x1, y1, x2, y2);
      for (let j = 0; j < N; j++) bezierEasePrepared(c, 0, (j + 0.5) / N);
      return flagsOf(c);
    };
    const easeIn = flags(0.42, 0, 1, 1);
    const easeOut = flags(0, 0, 0.58, 1);
    expect(easeIn[N - 1]).toBe(REFUSED);
    expect(easeOut[0]).toBe(REFUSED);
    expect(easeIn.slice(0, N / 2).every((f) => f === POLYNOMIAL)).toBe(true);
    expect(easeOut.slice(N / 2).every((f) => f === POLYNOMIAL)).toBe(true);
    // Every CSS preset and the bench's overshooting curve: all but a few intervals by the end flat spots take the quintic.
    for (const c of [[0.25, 0.1, 0.25, 1], [0.42, 0, 1, 1], [0, 0, 0.58, 1], [0.42, 0, 0.58, 1], [0.3, -0.4, 0.6, 1.5]]) {
      expect(flags(c[0], c[1], c[2], c[3]).filter((f) => f === POLYNOMIAL).length).toBeGreaterThanOrEqual(N - 8);
    }
  });

  it('a quintic interval agrees with the plain solver to 1e-10 between its samples too', () => {
    let seen = 0;
    fc.assert(fc.property(curve, fc.integer({ min: 0, max: N - 1 }), fc.double({ min: 0, max: 1, noNaN: true }), ([x1, y1, x2, y2], j, t) => {
      const c = prepared(x1, y1, x2, y2);
      const u = (j + t) / N;
      bezierEasePrepared(c, 0, (j + 0.5) / N);
      if (flagAt(c, j) !== POLYNOMIAL || !(u > 0 && u < 1)) return;
      seen++;
      expect(Math.abs(bezierEasePrepared(c, 0, u) - bezierEase(c, 0, u))).toBeLessThan(1e-10);
    }), { numRuns: 5000 });
    expect(seen).toBeGreaterThan(1000);
  });

  it('a refused interval (the checked path) agrees with an independent bisection to 1e-9 (where rounding in x allows it)', () => {
    // Curves with a flat end of x: x1 = 0 or x2 = 1 exactly, so the intervals by that end are refused.
    const flatEnd = fc.tuple(unit, fc.double({ min: -1, max: 2, noNaN: true }), unit, fc.double({ min: -1, max: 2, noNaN: true }), fc.boolean())
      .map(([x1, y1, x2, y2, start]) => (start ? [0, y1, x2, y2] : [x1, y1, 1, y2]));
    let seen = 0;
    fc.assert(fc.property(flatEnd, fc.double({ min: 0, max: 1, noNaN: true }), ([x1, y1, x2, y2], t) => {
      const c = prepared(x1, y1, x2, y2);
      for (const j of [0, 1, N - 2, N - 1]) {
        const u = (j + t) / N;
        bezierEasePrepared(c, 0, u);
        if (flagAt(c, j) !== REFUSED || !(u > 0 && u < 1)) continue;
        seen++;
        expect(Math.abs(bezierEasePrepared(c, 0, u) - reference(x1, y1, x2, y2, u))).toBeLessThan(tolerance(x1, y1, x2, y2, u));
      }
    }), { numRuns: 1000 });
    expect(seen).toBeGreaterThan(200);
  });

  it('agrees with an independent bisection to 1e-9 (where rounding in x allows it)', () => {
    fc.assert(fc.property(curve, unit, ([x1, y1, x2, y2], u) => {
      const got = bezierEasePrepared(prepared(x1, y1, x2, y2), 0, u);
      expect(Math.abs(got - reference(x1, y1, x2, y2, u))).toBeLessThan(tolerance(x1, y1, x2, y2, u));
    }), { numRuns: 3000 });
  });

  it('agrees with the plain solver to 1e-10 on the presets and steep curves, on a fine grid', () => {
    const curves = [[0.25, 0.1, 0.25, 1], [0.42, 0, 1, 1], [0, 0, 0.58, 1], [0.42, 0, 0.58, 1], [0, 2, 1, -1], [0.9, -1, 0.1, 2], [0.3, -0.4, 0.6, 1.5]];
    for (const [x1, y1, x2, y2] of curves) {
      const c = prepared(x1, y1, x2, y2);
      for (let i = 1; i < 4096; i++) {
        const u = i / 4096 + 1e-7;
        expect(Math.abs(bezierEasePrepared(c, 0, u) - bezierEase(c, 0, u))).toBeLessThan(1e-10);
      }
    }
  });

  it('endpoints are exact; table nodes and the inner flat spot work', () => {
    fc.assert(fc.property(curve, ([x1, y1, x2, y2]) => {
      const c = prepared(x1, y1, x2, y2);
      expect([bezierEasePrepared(c, 0, 0), bezierEasePrepared(c, 0, 1), bezierEasePrepared(c, 0, -1), bezierEasePrepared(c, 0, 2)]).toEqual([0, 1, 0, 1]);
      for (let j = 1; j < N; j++) {
        const u = j / N;
        expect(Math.abs(bezierEasePrepared(c, 0, u) - reference(x1, y1, x2, y2, u))).toBeLessThan(tolerance(x1, y1, x2, y2, u));
      }
    }), { numRuns: 300 });
    const flat = prepared(1, 2, 0, -1);
    for (const u of [0.4999, 0.5001, 0.49, 0.51]) expect(Math.abs(bezierEasePrepared(flat, 0, u) - reference(1, 2, 0, -1, u))).toBeLessThan(1e-9);
  });
});
