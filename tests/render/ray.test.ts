import { describe, expect, it } from 'vitest';
import { mat4 } from 'gl-matrix';
import { closestOnLine, copyMat4, pointerRay, projectPoint, rayPlane, viewProjection } from '../../src/render/ray';

const f64 = (n: number) => new Float64Array(n);
const near = (a: ArrayLike<number>, b: number[], digits = 9) => b.forEach((v, i) => expect(a[i]).toBeCloseTo(v, digits));

describe('pointerRay', () => {
  const view = mat4.identity(f64(16));
  const proj = mat4.perspective(f64(16), Math.PI / 2, 1, 1, 100);

  it('centre pixel looks down -Z from the near plane', () => {
    const o = f64(3), r = f64(3);
    expect(pointerRay(o, r, view, proj, 50, 50, 100, 100)).toBe(true);
    near(o, [0, 0, -1]);
    near(r, [0, 0, -1]);
  });

  it('top-right corner goes along (1, 1, -1) for a 90° frustum', () => {
    const o = f64(3), r = f64(3);
    pointerRay(o, r, view, proj, 100, 0, 100, 100);
    near(o, [1, 1, -1]);
    near(r, [1, 1, -1].map((v) => v / Math.sqrt(3)));
  });

  it('orthographic rays are parallel and start on the near plane', () => {
    const o = f64(3), r = f64(3);
    const ortho = mat4.ortho(f64(16), -2, 2, -1, 1, 0.1, 10);
    const back5 = mat4.fromTranslation(f64(16), [0, 0, -5]);
    pointerRay(o, r, back5, ortho, 0, 0, 200, 100);
    near(o, [-2, 1, 4.9]);
    near(r, [0, 0, -1]);
    pointerRay(o, r, back5, ortho, 150, 75, 200, 100);
    near(o, [1, -0.5, 4.9]);
  });

  it('a singular projection gives false and leaves outputs alone', () => {
    const o = new Float64Array([7, 7, 7]), r = f64(3);
    expect(pointerRay(o, r, view, f64(16), 1, 1, 2, 2)).toBe(false);
    expect(Array.from(o)).toEqual([7, 7, 7]);
  });
});

describe('projectPoint', () => {
  it('maps world points to pane pixels, y down, and returns w', () => {
    const vp = viewProjection(f64(16), mat4.fromTranslation(f64(16), [0, 0, -10]), mat4.perspective(f64(16), Math.PI / 2, 2, 1, 100));
    const out = f64(3);
    expect(projectPoint(out, vp, 0, 0, 0, 200, 100)).toBeCloseTo(10, 12);
    near(out, [100, 50]);
    projectPoint(out, vp, 10, 5, 0, 200, 100); // x at ndc 0.5 (aspect 2), y at ndc 0.5
    near(out, [150, 25]);
    expect(projectPoint(out, vp, 0, 0, 20, 200, 100)).toBeLessThan(0);
  });
});

describe('closestOnLine', () => {
  const o = [3, 1, 5], down = [0, 0, -1];
  it('finds the parameter along the line nearest the ray', () => {
    expect(closestOnLine(o, down, [0, 0, 0], [1, 0, 0])).toBeCloseTo(3, 12);
    expect(closestOnLine(o, down, [0, 0, 0], [2, 0, 0])).toBeCloseTo(1.5, 12);
    expect(closestOnLine(o, down, [0, 0, 0], [0, 1, 0])).toBeCloseTo(1, 12);
    expect(closestOnLine([0, 0, 0], [1, 1, 0].map((v) => v / Math.SQRT2), [0, 5, 0], [1, 0, 0])).toBeCloseTo(5, 12);
  });
  it('is NaN for a line parallel to the ray', () => {
    expect(closestOnLine(o, down, [0, 0, 0], [0, 0, 2])).toBeNaN();
  });
});

describe('rayPlane', () => {
  it('hits the plane and returns the ray parameter', () => {
    const out = f64(3);
    expect(rayPlane(out, [0, 5, 0], [0, -1, 0], [0, 1, 0], [0, 1, 0])).toBeCloseTo(4, 12);
    near(out, [0, 1, 0]);
    expect(rayPlane(out, [0, 0, 0], [1, 0, 0], [3, 9, 9], [2, 0, 0])).toBeCloseTo(3, 12);
    near(out, [3, 0, 0]);
  });
  it('is NaN when the ray runs along the plane', () => {
    expect(rayPlane(f64(3), [0, 5, 0], [1, 0, 0], [0, 0, 0], [0, 1, 0])).toBeNaN();
  });
});

describe('copyMat4', () => {
  it('copies 16 numbers from an offset', () => {
    const flat = Float64Array.from({ length: 40 }, (_, i) => i);
    expect(Array.from(copyMat4(f64(16), flat, 16))).toEqual(Array.from({ length: 16 }, (_, i) => 16 + i));
  });
});
