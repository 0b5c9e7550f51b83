// The fused kernels against a reference built from the math core's own
// functions (decomposeTransform, slerp, lerpArray, hermite, squad,
// composeTransform): same results to rounding for random keys, and the
// packed key data holds what keys.ts documents.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Timeline } from '../../src/anim';
import { ARC, DS, DT, M, Q, QIN, QOUT, S, STRIDE, T, packKeys } from '../../src/anim/keys';
import {
  catmullRomTangent, composeTransform, decomposeTransform, hermite, lerpArray, quatAlign, slerp, squad, squadControlPoints,
} from '../../src/math';
import { expectMatrix } from './helpers';

const entry = fc.double({ min: -3, max: 3, noNaN: true });
const matrix = fc.array(entry, { minLength: 12, maxLength: 12 }).map((v) => [
  v[0] + 2, v[1], v[2], 0, v[3], v[4] + 2, v[5], 0, v[6], v[7], v[8] + 2, 0, v[9], v[10], v[11], 1,
]);

function parts(m: number[]) {
  const t = new Float64Array(3);
  const q = new Float64Array(4);
  const s = new Float64Array(9);
  decomposeTransform(t, q, s, m);
  return { t, q, s };
}

describe('fused kernels', () => {
  it('polar-slerp equals lerp / slerp / composeTransform from the math core', () => {
    fc.assert(fc.property(matrix, matrix, fc.integer({ min: 1, max: 30 }), fc.double({ min: 0.001, max: 0.999, noNaN: true }), (m0, m1, h, u) => {
      const tl = new Timeline([{ frame: 0, matrix: m0 }, { frame: h, matrix: m1 }]);
      const got = tl.evaluate(new Float64Array(16), u * h, 'polar-slerp');
      const a = parts(m0);
      const b = parts(m1);
      const q = slerp(new Float64Array(4), a.q, b.q, u);
      const want = composeTransform(new Float64Array(16), lerpArray(new Float64Array(3), a.t, b.t, u), q, lerpArray(new Float64Array(9), a.s, b.s, u));
      expectMatrix(got, want, 1e-12 * (1 + Math.max(...Array.from(want, Math.abs))));
    }), { numRuns: 300 });
  });

  it('catmull-rom equals hermite / squad / composeTransform from the math core', () => {
    fc.assert(fc.property(fc.array(matrix, { minLength: 4, maxLength: 4 }), fc.array(fc.integer({ min: 1, max: 9 }), { minLength: 3, maxLength: 3 }), fc.double({ min: 0.001, max: 0.999, noNaN: true }), (ms, gaps, u) => {
      const frames = [0, gaps[0], gaps[0] + gaps[1], gaps[0] + gaps[1] + gaps[2]];
      const tl = new Timeline(ms.map((m, i) => ({ frame: frames[i], matrix: m })));
      const p = ms.map(parts);
      for (let i = 1; i < 4; i++) quatAlign(p[i].q, p[i].q, p[i - 1].q);
      // Middle segment 1 -> 2.
      const h = frames[2] - frames[1];
      const tangent = (k: number, f: 't' | 's') => catmullRomTangent(new Float64Array(f === 't' ? 3 : 9), p[k - 1][f], p[k][f], p[k + 1][f], frames[k] - frames[k - 1], frames[k + 1] - frames[k]);
      const controls = (k: number) => {
        const cin = new Float64Array(4);
        const cout = new Float64Array(4);
        squadControlPoints(cin, cout, p[k - 1].q, p[k].q, p[k + 1].q, frames[k] - frames[k - 1], frames[k + 1] - frames[k]);
        return { cin, cout };
      };
      const t = hermite(new Float64Array(3), p[1].t, tangent(1, 't'), p[2].t, tangent(2, 't'), h, u);
      const s = hermite(new Float64Array(9), p[1].s, tangent(1, 's'), p[2].s, tangent(2, 's'), h, u);
      const q = squad(new Float64Array(4), p[1].q, controls(1).cout, controls(2).cin, p[2].q, u);
      const want = composeTransform(new Float64Array(16), t, q, s);
      const got = tl.evaluate(new Float64Array(16), frames[1] + u * h, 'catmull-rom');
      expectMatrix(got, want, 1e-9 * (1 + Math.max(...Array.from(want, Math.abs))));
    }), { numRuns: 200 });
  });
});

describe('packed keys', () => {
  it('holds the matrix, the decomposition, aligned signs, tangents, squad points and arcs', () => {
    const rz = (deg: number, x: number): Float64Array => {
      const c = Math.cos((deg * Math.PI) / 180);
      const s = Math.sin((deg * Math.PI) / 180);
      return Float64Array.from([c, s, 0, 0, -s, c, 0, 0, 0, 0, 2, 0, x, 0, 0, 1]);
    };
    const ms = [rz(0, 0), rz(170, 10), rz(340, 30)];
    const d = packKeys(new Float64Array(0), [0, 10, 20], ms);
    expect(d.length).toBe(3 * STRIDE);
    expect(Array.from(d.subarray(STRIDE + M, STRIDE + M + 16))).toEqual(Array.from(ms[1]));
    expect(Array.from(d.subarray(STRIDE + T, STRIDE + T + 3))).toEqual([10, 0, 0]);
    expect(d[STRIDE + S + 8]).toBeCloseTo(2, 14);
    // 340° is the same rotation as -20°, but aligned with 170° it keeps turning forward.
    const dot = (i: number, j: number) => [0, 1, 2, 3].reduce((acc, c) => acc + d[i * STRIDE + Q + c] * d[j * STRIDE + Q + c], 0);
    expect(dot(0, 1)).toBeGreaterThanOrEqual(0);
    expect(dot(1, 2)).toBeGreaterThanOrEqual(0);
    expect(d[ARC]).toBeCloseTo((170 / 2) * (Math.PI / 180), 12);
    expect(d[STRIDE + ARC]).toBeCloseTo((170 / 2) * (Math.PI / 180), 12);
    // Even spacing: translation tangents are (P[i+1] - P[i-1]) / (2h), ends half the adjacent secant.
    expect([d[DT], d[STRIDE + DT], d[2 * STRIDE + DT]]).toEqual([0.5, 1.5, 1]);
    expect(d[STRIDE + DS + 8]).toBe(0);
    for (const f of [QIN, QOUT]) expect(Math.hypot(...d.subarray(STRIDE + f, STRIDE + f + 4))).toBeCloseTo(1, 14);
  });
});
