import { describe, expect, it } from 'vitest';
import { mat4 } from 'gl-matrix';
import { LINE_FLOATS, OverlayData, W_MIN } from '../../src/render/overlay';
import { GRID, GRID_HALF, gridFade, gridVertices } from '../../src/render/grid';
import { pickMatrix } from '../../src/render/picking';

const f64 = (n: number) => new Float64Array(n);
// Camera at z = 10 looking -Z: clip w = 10 - z.
const vp = mat4.multiply(f64(16), mat4.perspective(f64(16), Math.PI / 2, 1, 0.1, 100), mat4.fromTranslation(f64(16), [0, 0, -10]));
const vertex = (o: OverlayData, v: number) => Array.from(o.data.subarray(v * LINE_FLOATS, (v + 1) * LINE_FLOATS));

describe('OverlayData', () => {
  it('packs polylines as segment pairs with colour and opacity, and dots with their size', () => {
    const o = new OverlayData();
    o.pack(vp, null, [{ points: [0, 0, 0, 1, 0, 0, 1, 1, 0], color: [1, 0.5, 0], alpha: 0.5 }], [{ points: [2, 2, 2], color: [0, 0, 1], size: 9, onTop: true }]);
    expect(o.rangeCount).toBe(2);
    expect([o.first(0), o.count(0), o.isDots(0), o.onTop(0), o.faded(0)]).toEqual([0, 4, false, false, false]);
    expect([o.first(1), o.count(1), o.isDots(1), o.onTop(1)]).toEqual([4, 1, true, true]);
    expect(vertex(o, 0)).toEqual([0, 0, 0, 1, 0.5, 0, 0.5, 1]);
    expect(vertex(o, 3).slice(0, 3)).toEqual([1, 1, 0]);
    expect(vertex(o, 4)).toEqual([2, 2, 2, 0, 0, 1, 1, 9]);
  });

  it('clips segments that cross behind the eye to w >= W_MIN and drops those wholly behind', () => {
    const o = new OverlayData();
    o.pack(vp, null, [{ points: [0, 0, 0, 0, 0, 20, 0, 0, 30], color: [1, 1, 1] }], undefined);
    expect(o.count(0)).toBe(2); // the second segment (z 20..30) lies behind the camera
    const end = vertex(o, 1);
    expect(end[2]).toBeCloseTo(10 - W_MIN, 6);
  });

  it('honours count and skips polylines of fewer than two points', () => {
    const o = new OverlayData();
    o.pack(vp, null, [{ points: [0, 0, 0, 1, 0, 0, 2, 0, 0], count: 2, color: [1, 1, 1] }, { points: [0, 0, 0], color: [1, 1, 1] }], [{ points: [], color: [1, 1, 1], size: 4 }]);
    expect(o.rangeCount).toBe(1);
    expect(o.count(0)).toBe(2);
  });

  it('packs the grid as one faded range and grows past its initial capacity', () => {
    const o = new OverlayData();
    const many = new Float64Array(3 * 20000).map((_, i) => (i % 3 === 0 ? i / 3000 : 0));
    o.pack(vp, GRID, [{ points: many, color: [1, 1, 1] }], undefined);
    expect(o.faded(0)).toBe(true);
    // The 41 lines parallel to X at z = 10..50 lie at or behind the eye (w = 10 - z) and are dropped;
    // the lines parallel to Z are clipped, so they keep both vertices.
    expect(o.count(0)).toBe(GRID.length / LINE_FLOATS - 2 * 41);
    expect(o.count(1)).toBe(2 * 19999);
  });
});

describe('grid', () => {
  it('has 2 x (2 half + 1) lines, the axes coloured', () => {
    const g = gridVertices(2);
    expect(g.length / LINE_FLOATS).toBe(2 * 2 * 5);
    const line = (k: number) => Array.from(g.subarray(2 * k * LINE_FLOATS, 2 * k * LINE_FLOATS + 7));
    // Lines come in pairs per i: (parallel to Z at x = i), (parallel to X at z = i); i = 0 is the 5th and 6th.
    expect(line(4).slice(0, 3)).toEqual([0, 0, -2]);
    expect(line(4)[5]).toBeGreaterThan(line(4)[3]); // Z axis: blue
    expect(line(5).slice(0, 3)).toEqual([-2, 0, 0]);
    expect(line(5)[3]).toBeGreaterThan(line(5)[5]); // X axis: red
    expect(GRID.length / LINE_FLOATS).toBe(2 * 2 * (2 * GRID_HALF + 1));
  });

  it('fades farther out when the eye is farther away', () => {
    const near = Array.from(gridFade(new Float32Array(2), [0, 0, 0]));
    const far = Array.from(gridFade(new Float32Array(2), [0, 30, 40]));
    expect(near).toEqual([25, 50]);
    expect(far).toEqual([75, 125]);
  });
});

describe('pickMatrix', () => {
  it('maps the pixel under the pointer onto the clip square', () => {
    const m = pickMatrix(new Float32Array(16), 150, 25, 200, 100);
    // ndc (0.5, 0.5) -> (0, 0); one pixel (2/200 in x, 2/100 in y) -> 2 units.
    const apply = (x: number, y: number) => [m[0] * x + m[12], m[5] * y + m[13]];
    expect(apply(0.5, 0.5)).toEqual([0, 0]);
    expect(apply(0.5 + 1 / 200, 0.5 - 1 / 100).map((v) => +v.toFixed(9))).toEqual([1, -1]);
  });
});
