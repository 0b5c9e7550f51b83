import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { mat4, quat } from 'gl-matrix';
import { perspective, viewFromCamera } from '../../src/render/camera';
import {
  boxOfPositions, boxSphere, emptyBox, fitDistance, frameSphere, isEmptyBox, narrowHalfFov, resetBox, unionTransformedBox,
} from '../../src/render/framing';
import { builtinMeshes } from '../../src/render/primitives';

const f64 = (n: number) => new Float64Array(n);

describe('boxes', () => {
  it('the box of positions, and empty for none', () => {
    expect(Array.from(boxOfPositions(f64(6), [1, 2, 3, -1, 5, 0, 0.5, -2, 7]))).toEqual([-1, -2, 0, 1, 5, 7]);
    expect(isEmptyBox(boxOfPositions(f64(6), []))).toBe(true);
    expect(isEmptyBox(emptyBox())).toBe(true);
  });

  it('every built-in mesh fits [-0.5, 0.5]^3 and touches it', () => {
    for (const [name, mesh] of builtinMeshes()) {
      const b = boxOfPositions(f64(6), mesh.positions);
      for (let k = 0; k < 3; k++) {
        expect(b[k], name).toBeGreaterThanOrEqual(-0.5 - 1e-6);
        expect(b[3 + k], name).toBeLessThanOrEqual(0.5 + 1e-6);
      }
      expect(Math.max(...b.map(Math.abs)), name).toBeCloseTo(0.5, 6);
    }
  });

  it('a box under a matrix: translated, scaled, turned 90° about z, unioned', () => {
    const unit = [-0.5, -0.5, -0.5, 0.5, 0.5, 0.5];
    // x' = -2y + 10, y' = 3x, z' = z - 1: a turn of 90° about z with scale (3, 2, 1)
    const m = [0, 3, 0, 0, -2, 0, 0, 0, 0, 0, 1, 0, 10, 0, -1, 1];
    expect(Array.from(unionTransformedBox(emptyBox(), unit, m))).toEqual([9, -1.5, -1.5, 11, 1.5, -0.5]);
    const out = unionTransformedBox(emptyBox(), unit, [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
    unionTransformedBox(out, unit, m);
    expect(Array.from(out)).toEqual([-0.5, -1.5, -1.5, 11, 1.5, 0.5]);
    // read at an offset in a flat buffer; an empty box adds nothing
    const flat = [...new Array(16).fill(7), ...m];
    expect(Array.from(unionTransformedBox(emptyBox(), unit, flat, 16))).toEqual([9, -1.5, -1.5, 11, 1.5, -0.5]);
    expect(isEmptyBox(unionTransformedBox(emptyBox(), emptyBox(), m))).toBe(true);
  });

  it('a rotated box: the exact box of its eight corners (45° about y)', () => {
    const m = mat4.fromRotation(f64(16), Math.PI / 4, [0, 1, 0]);
    const b = unionTransformedBox(emptyBox(), [-1, -1, -1, 1, 1, 1], m);
    const h = Math.SQRT2;
    [-h, -1, -h, h, 1, h].forEach((v, i) => expect(b[i]).toBeCloseTo(v, 12));
  });

  it('bounding sphere: centre and half diagonal; -1 when empty', () => {
    const c = f64(3);
    expect(boxSphere(c, [0, 0, 0, 2, 4, 4])).toBe(3);
    expect(Array.from(c)).toEqual([1, 2, 2]);
    expect(boxSphere(c, resetBox(f64(6)))).toBe(-1);
  });
});

describe('fitting a sphere', () => {
  it('distance r / sin(fov / 2) for a square view, the horizontal fov when narrower', () => {
    expect(fitDistance(1, 45, 1)).toBeCloseTo(2.613125929752753, 12);
    expect(fitDistance(2, 45, 1)).toBeCloseTo(5.226251859505506, 12);
    expect(fitDistance(1, 45, 1.6)).toBeCloseTo(2.613125929752753, 12); // wide: vertical is tighter
    // tall (a third of a wide viewport): tan(half x) = 0.5 tan(22.5°)
    expect(fitDistance(1, 45, 0.5)).toBeCloseTo(4.93089327596783, 12);
    expect(narrowHalfFov(90, 0.5)).toBeCloseTo(Math.atan(0.5), 12);
  });

  it('keeps the rotation and puts the centre on the view axis', () => {
    const cam = Float64Array.from([0, 0, -1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 5, 5, 5, 1]); // turned 90° about y, at (5, 5, 5)
    const d = frameSphere(cam, cam, [1, 2, 3], 1, 45, 1);
    expect(d).toBeCloseTo(2.613125929752753, 12);
    // the camera's +Z is world +X
    [0, 0, -1, 0, 0, 1, 0, 0, 1, 0, 0, 0].forEach((v, i) => expect(cam[i]).toBeCloseTo(v, 12));
    [1 + d, 2, 3, 1].forEach((v, i) => expect(cam[12 + i]).toBeCloseTo(v, 12));
  });

  it('property: every point of the framed sphere projects inside [-1, 1] NDC, and the sphere touches the tighter edge', () => {
    const v3 = fc.tuple(fc.double({ min: -50, max: 50, noNaN: true }), fc.double({ min: -50, max: 50, noNaN: true }), fc.double({ min: -50, max: 50, noNaN: true }));
    const unit = fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }))
      .filter(([x, y, z]) => Math.hypot(x, y, z) > 0.1);
    fc.assert(fc.property(
      v3, fc.double({ min: 0.01, max: 30, noNaN: true }), fc.double({ min: 10, max: 120, noNaN: true }),
      fc.double({ min: 0.2, max: 5, noNaN: true }), unit, fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
      (center, radius, fov, aspect, axis, angle) => {
        const q = quat.setAxisAngle(quat.create(), axis.map((a) => a / Math.hypot(...axis)) as [number, number, number], angle);
        const cam = mat4.fromQuat(f64(16), q) as Float64Array;
        frameSphere(cam, cam, center, radius, fov, aspect);
        const vp = mat4.multiply(f64(16), perspective(f64(16), fov, aspect, 0.001 * radius, 1000 * radius), viewFromCamera(f64(16), cam));
        let maxX = 0, maxY = 0;
        const p = f64(4);
        for (let i = 0; i < 400; i++) {
          // points on the sphere: a spiral over the whole surface
          const z = 1 - (2 * i + 1) / 400, r = Math.sqrt(1 - z * z), phi = i * 2.399963229728653;
          p.set([center[0] + radius * r * Math.cos(phi), center[1] + radius * r * Math.sin(phi), center[2] + radius * z, 1]);
          const c = [0, 1, 2, 3].map((k) => vp[k] * p[0] + vp[4 + k] * p[1] + vp[8 + k] * p[2] + vp[12 + k]);
          maxX = Math.max(maxX, Math.abs(c[0] / c[3]));
          maxY = Math.max(maxY, Math.abs(c[1] / c[3]));
        }
        expect(maxX).toBeLessThanOrEqual(1 + 1e-9);
        expect(maxY).toBeLessThanOrEqual(1 + 1e-9);
        expect(Math.max(maxX, maxY)).toBeGreaterThan(0.97); // tight: no needless margin
      },
    ), { numRuns: 200 });
  });
});
