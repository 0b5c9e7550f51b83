import { describe, expect, it } from 'vitest';
import { mat4 } from 'gl-matrix';
import { createViewCull, growScreenBounds, lodLevel, projectedRadius, setViewCull, sphereVisible, stretchBounds } from '../../src/render/culling';
import { createCatalog, catalogMeshes, meshBounds } from '../../src/render/mesh';
import { cube, plane, sphere } from '../../src/render/primitives';

const f64 = (n: number) => new Float64Array(n);

describe('frustum culling', () => {
  const view = mat4.fromTranslation(f64(16), [0, 0, -10]);
  const proj = mat4.perspective(f64(16), Math.PI / 2, 2, 1, 50);
  const cull = setViewCull(createViewCull(), mat4.multiply(f64(16), proj, view), proj[0], proj[5], 100);

  it('builds normalized planes: left, right, bottom, top, near, far', () => {
    // Left plane of a 90°-vertical, aspect-2 frustum at the eye (0, 0, 10): x·1 + 2(z - 10)... normalized.
    const p = cull.planes;
    for (let k = 0; k < 6; k++) expect(Math.hypot(p[4 * k], p[4 * k + 1], p[4 * k + 2])).toBeCloseTo(1, 12);
    expect(Array.from(p.subarray(16, 20)).map((v) => +v.toFixed(9))).toEqual([0, 0, -1, 9]); // near: z <= 9
    expect(Array.from(p.subarray(20, 24)).map((v) => +v.toFixed(9))).toEqual([0, 0, 1, 40]); // far: z >= -40
  });

  it('keeps spheres touching the frustum and drops those outside', () => {
    expect(sphereVisible(cull, 0, 0, 0, 0.1)).toBe(true);
    expect(sphereVisible(cull, 0, 0, 9.5, 0.1)).toBe(false); // between the eye and the near plane
    expect(sphereVisible(cull, 0, 0, 9.5, 0.6)).toBe(true);
    expect(sphereVisible(cull, 0, 0, -45, 1)).toBe(false);
    expect(sphereVisible(cull, 25, 0, 0, 1)).toBe(false); // half-width at depth 10 is 20
    expect(sphereVisible(cull, 21, 0, 0, 1.5)).toBe(true);
    expect(sphereVisible(cull, 0, 11, 0, 0.5)).toBe(false); // half-height at depth 10 is 10
  });

  it('measures projected radius in pixels, Infinity at the eye, exact for orthographic', () => {
    expect(projectedRadius(cull, 0, 0, 0, 1)).toBeCloseTo(5, 9); // 1 · cot 45° · 100 / 2 / 10
    expect(projectedRadius(cull, 0, 0, 9.5, 1)).toBe(Infinity);
    const ortho = mat4.ortho(f64(16), -4, 4, -2, 2, 0.1, 100);
    const o = setViewCull(createViewCull(), mat4.multiply(f64(16), ortho, view), ortho[0], ortho[5], 100);
    expect(projectedRadius(o, 0, 0, -30, 1)).toBeCloseTo(25, 9);
  });

  it('grows NDC screen bounds by 1.5 x the projected radius, or to everything at the eye', () => {
    const b = new Float64Array([Infinity, Infinity, -Infinity, -Infinity]);
    growScreenBounds(b, cull, 0, 0, 0, 1); // ndc radius 0.1 tall, 0.05 wide (aspect 2), times 1.5
    expect(Array.from(b)).toEqual([-0.075, -0.15, 0.075, 0.15].map((v) => expect.closeTo(v, 12)));
    growScreenBounds(b, cull, 10, 0, 0, 1); // centre at ndc x 0.5
    expect(b[2]).toBeCloseTo(0.575, 12);
    growScreenBounds(b, cull, 0, 0, 9.9, 1);
    expect(Array.from(b)).toEqual([-1, -1, 1, 1]);
  });

  it('chooses levels at 64 and 16 pixels, clamped to the levels a mesh has', () => {
    expect([100, 64, 63.9, 16, 15.9, 1].map((r) => lodLevel(r, 3))).toEqual([0, 0, 1, 1, 2, 2]);
    expect(lodLevel(1, 1)).toBe(0);
    expect(lodLevel(1, 2)).toBe(1);
    expect(lodLevel(Infinity, 3)).toBe(0);
  });

  it('bounds stretch by the Frobenius norm (culling) and the largest column (detail)', () => {
    const m = mat4.fromScaling(f64(16), [3, 4, 12]);
    const b = stretchBounds(m, 0);
    expect(b.frobenius).toBeCloseTo(13, 12);
    expect(b.column).toBeCloseTo(12, 12);
    const shear = mat4.identity(f64(16));
    shear[4] = 1; // x += y: largest stretch is the golden ratio, above every column norm (1 and sqrt 2)
    const s = stretchBounds(shear, 0);
    expect(s.frobenius).toBeGreaterThanOrEqual((1 + Math.sqrt(5)) / 2);
    expect(s.column).toBeCloseTo(Math.SQRT2, 12);
  });
});

describe('mesh catalog', () => {
  it('bounds meshes by a sphere around their box centre', () => {
    const out = f64(8);
    meshBounds(out, 0, cube());
    expect(Array.from(out.subarray(0, 4))).toEqual([0, 0, 0, Math.sqrt(0.75)].map((v) => expect.closeTo(v, 6)));
    meshBounds(out, 4, { positions: new Float32Array([1, 1, 1, 3, 1, 1]), normals: new Float32Array(6), indices: new Uint32Array(0) });
    expect(Array.from(out.subarray(4, 8))).toEqual([2, 1, 1, 1]);
    meshBounds(out, 4, { positions: new Float32Array(0), normals: new Float32Array(0), indices: new Uint32Array(0) });
    expect(Array.from(out.subarray(4, 8))).toEqual([0, 0, 0, 0]);
  });

  it('flattens levels finest first, in map order', () => {
    const coarse = sphere(8, 4);
    const source = new Map([['Plane', plane()], ['Ball', { ...sphere(16, 8), lods: [coarse] }], ['Box', cube()]]);
    const c = createCatalog(source);
    expect([...c.index]).toEqual([['Plane', 0], ['Ball', 1], ['Box', 2]]);
    expect(Array.from(c.first)).toEqual([0, 1, 3]);
    expect(Array.from(c.levels)).toEqual([1, 2, 1]);
    expect(c.meshCount).toBe(4);
    expect(catalogMeshes(source)[2]).toBe(coarse);
  });
});
