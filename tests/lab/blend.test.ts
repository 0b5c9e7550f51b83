// The lab's two blends (Written Problem 1), with hand-worked values.
import { describe, expect, it } from 'vitest';
import {
  blendLinear, blendPolar, createPolar, decompose2, det2, multiply2, shortestTurn,
} from '../../src/lab/blend';
import { parseMatrix } from '../../src/lab/pose';

const EPS = 1e-9;
const H = Math.SQRT1_2;

/** Row-major text to column-major matrix. */
function m(text: string): Float64Array {
  return parseMatrix(text) as Float64Array;
}
/** Column-major matrix to row-major numbers. */
function rows(a: Float64Array): number[] {
  return [a[0], a[2], a[1], a[3]];
}
function close(actual: ArrayLike<number>, expected: number[], eps = EPS): void {
  expect(actual.length).toBe(expected.length);
  for (let i = 0; i < expected.length; i++) expect(Math.abs(actual[i] - expected[i]), `entry ${i}`).toBeLessThan(eps);
}
function polarOf(text: string) {
  return decompose2(createPolar(), m(text));
}

describe('small 2x2 helpers', () => {
  it('det2 and multiply2', () => {
    expect(det2(m('1 2 3 4'))).toBe(-2);
    close(rows(multiply2(new Float64Array(4), m('1 2 3 4'), m('0 1 1 0'))), [2, 1, 4, 3]);
  });
  it('multiply2 allows out to alias an input', () => {
    const a = m('1 2 3 4');
    expect(multiply2(a, a, m('0 1 1 0'))).toBe(a);
    close(rows(a), [2, 1, 4, 3]);
  });
  it('blendLinear is elementwise, returns out and allows aliasing', () => {
    const a = m('1 0 0 1');
    const out = new Float64Array(4);
    expect(blendLinear(out, a, m('0 -1 1 0'), 0.5)).toBe(out);
    close(rows(out), [0.5, -0.5, 0.5, 0.5]);
    blendLinear(a, a, m('-1 0 0 -1'), 0.5);
    close(rows(a), [0, 0, 0, 0]);
  });
});

describe('shortestTurn', () => {
  it('takes the short way round', () => {
    expect(shortestTurn(0, Math.PI / 2)).toBeCloseTo(Math.PI / 2, 12);
    expect(shortestTurn(Math.PI * 0.9, -Math.PI * 0.9)).toBeCloseTo(Math.PI * 0.2, 12);
    expect(shortestTurn(-Math.PI * 0.9, Math.PI * 0.9)).toBeCloseTo(-Math.PI * 0.2, 12);
  });
  it('turns an exact half turn counterclockwise, from either sign', () => {
    expect(shortestTurn(0, Math.PI)).toBe(Math.PI);
    expect(shortestTurn(0, -Math.PI)).toBe(Math.PI);
    expect(shortestTurn(Math.PI / 2, -Math.PI / 2)).toBe(Math.PI);
  });
});

describe('decompose2', () => {
  it('factors a turn into R and S = I', () => {
    const p = polarOf('0 -1 1 0');
    expect(p.angle).toBeCloseTo(Math.PI / 2, 12);
    close(rows(p.s), [1, 0, 0, 1]);
  });
  it('factors a shear [1 1; 0 1] into R(-26.57°) and S = [2 1; 1 3]/√5', () => {
    const p = polarOf('1 1 0 1');
    expect((p.angle * 180) / Math.PI).toBeCloseTo(-26.56505118, 7);
    const r5 = Math.sqrt(5);
    close(rows(p.s), [2 / r5, 1 / r5, 1 / r5, 3 / r5]);
  });
  it('gives R·S = M and symmetric S for a general pose', () => {
    const p = polarOf('0.3 -1.7 2.2 0.4');
    close(rows(multiply2(new Float64Array(4), p.r, p.s)), [0.3, -1.7, 2.2, 0.4]);
    expect(Math.abs(p.s[1] - p.s[2])).toBeLessThan(EPS);
    expect(det2(p.r)).toBeCloseTo(1, 12);
  });
  it('keeps a mirror\'s reflection in the plane: R is a plane turn, det S < 0', () => {
    const p = polarOf('-1.2 0 0 0.8');
    // least-stretched axis is y (0.8): R = diag(-1,1)·diag(1,-1) = a half turn, S = diag(1.2, -0.8)
    expect(Math.abs(Math.abs(p.angle) - Math.PI)).toBeLessThan(EPS);
    close(rows(p.s), [1.2, 0, 0, -0.8]);
    const q = polarOf('-0.8 0 0 1.2');
    expect(Math.abs(q.angle)).toBeLessThan(EPS);
    close(rows(q.s), [-0.8, 0, 0, 1.2]);
  });
  it('allows the input to be out.m', () => {
    const p = createPolar();
    p.m.set(m('0 -2 2 0'));
    decompose2(p, p.m);
    expect(p.angle).toBeCloseTo(Math.PI / 2, 12);
    close(rows(p.s), [2, 0, 0, 2]);
  });
  it('gives no NaN for the zero matrix', () => {
    const p = polarOf('0 0 0 0');
    expect(Number.isFinite(p.angle)).toBe(true);
    close(rows(p.s), [0, 0, 0, 0]);
  });
});

describe('blendPolar', () => {
  it('turns a 90° turn rigidly: 45° at t = 0.5', () => {
    const out = blendPolar(createPolar(), polarOf('1 0 0 1'), polarOf('0 -1 1 0'), 0.5);
    close(rows(out.m), [H, -H, H, H]);
    expect(out.angle).toBeCloseTo(Math.PI / 4, 12);
    expect(det2(out.m)).toBeCloseTo(1, 12);
  });
  it('turns a 180° turn counterclockwise: 90° at t = 0.5, 45° at t = 0.25', () => {
    const p0 = polarOf('1 0 0 1'), p1 = polarOf('-1 0 0 -1');
    close(rows(blendPolar(createPolar(), p0, p1, 0.5).m), [0, -1, 1, 0]);
    close(rows(blendPolar(createPolar(), p0, p1, 0.25).m), [H, -H, H, H]);
  });
  it('keeps a turned stretch\'s shape: R(45°)·diag(1.5, 0.5) at t = 0.5', () => {
    const out = blendPolar(createPolar(), polarOf('1.5 0 0 0.5'), polarOf('0 -0.5 1.5 0'), 0.5);
    close(rows(out.s), [1.5, 0, 0, 0.5]);
    close(rows(out.m), [1.5 * H, -0.5 * H, 1.5 * H, 0.5 * H]);
    expect(det2(out.m)).toBeCloseTo(0.75, 12);
  });
  it('agrees with the elementwise blend when no pose turns', () => {
    const out = blendPolar(createPolar(), polarOf('1.5 0 0 0.5'), polarOf('0.5 0 0 1.5'), 0.25);
    close(rows(out.m), [1.25, 0, 0, 0.75]);
  });
  it('hits both poses at t = 0 and t = 1', () => {
    const p0 = polarOf('1 0 0 1'), p1 = polarOf('1 1 0 1');
    close(rows(blendPolar(createPolar(), p0, p1, 0).m), [1, 0, 0, 1]);
    close(rows(blendPolar(createPolar(), p0, p1, 1).m), [1, 1, 0, 1]);
  });
  it('allows out to alias p0', () => {
    const p0 = polarOf('1 0 0 1');
    expect(blendPolar(p0, p0, polarOf('0 -1 1 0'), 0.5)).toBe(p0);
    close(rows(p0.m), [H, -H, H, H]);
  });
});
