import { describe, expect, it } from 'vitest';
import { mat4 } from 'gl-matrix';
import { determinant3, InstanceBatch, INSTANCE_FLOATS, normalMatrix, SLOT } from '../../src/render/instances';
import { createLightUniforms, DEFAULT_RIG, packLights } from '../../src/render/lights';
import { createCatalog } from '../../src/render/mesh';
import { cube, sphere } from '../../src/render/primitives';
import { createViewCull, setViewCull } from '../../src/render/culling';

const f64 = (n: number) => new Float64Array(n);
const near = (a: ArrayLike<number>, b: ArrayLike<number>, digits = 6) => Array.from(b).forEach((v, i) => expect(a[i], `element ${i}`).toBeCloseTo(v, digits));
const colMajor3 = (rows: number[][]) => [0, 1, 2].flatMap((c) => [rows[0][c], rows[1][c], rows[2][c]]);
/** A column-major 4x4 from a row-major 3x3. */
const from3 = (rows: number[][]) => {
  const m = mat4.identity(f64(16));
  for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) m[4 * c + r] = rows[r][c];
  return m;
};
/** normal matrix (column-major 3x3) times n, normalized. */
const mapNormal = (nm: ArrayLike<number>, n: number[]) => {
  const v = [0, 1, 2].map((r) => nm[r] * n[0] + nm[3 + r] * n[1] + nm[6 + r] * n[2]);
  const len = Math.hypot(...v);
  return v.map((x) => x / len);
};

describe('normalMatrix', () => {
  it('is the inverse transpose scaled to max element 1 under non-uniform stretch', () => {
    const out = f64(9);
    normalMatrix(out, mat4.fromScaling(f64(16), [2, 1, 4]));
    near(out, colMajor3([[0.5, 0, 0], [0, 1, 0], [0, 0, 0.25]]), 12);
  });

  it('keeps normals perpendicular to sheared faces', () => {
    // x' = x + y: the face y = 0.5 stays flat (normal +Y), the face x = 0.5 becomes x - y = 0.5.
    const out = f64(9);
    normalMatrix(out, from3([[1, 1, 0], [0, 1, 0], [0, 0, 1]]));
    near(mapNormal(out, [0, 1, 0]), [0, 1, 0], 12);
    near(mapNormal(out, [1, 0, 0]), [Math.SQRT1_2, -Math.SQRT1_2, 0], 12);
  });

  it('points normals outward for mirrored matrices', () => {
    const out = f64(9);
    normalMatrix(out, mat4.fromScaling(f64(16), [-1, 1, 1]));
    near(mapNormal(out, [1, 0, 0]), [-1, 0, 0], 12); // the +X face now faces -X
    near(mapNormal(out, [0, 1, 0]), [0, 1, 0], 12);
  });

  it('matches the inverse transpose for a random-looking matrix', () => {
    const m = from3([[1.3, -0.4, 2.1], [0.2, 0.9, -1.7], [-0.6, 1.1, 0.5]]);
    const out = f64(9);
    normalMatrix(out, m);
    const it3 = new Float64Array(9);
    // The inverse transpose of the embedded 3x3, via gl-matrix's 4x4 inverse.
    const inv = mat4.invert(f64(16), m)!;
    for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) it3[3 * c + r] = inv[4 * r + c];
    const max = Math.max(...Array.from(it3, Math.abs));
    near(out, Array.from(it3, (v) => v / max), 12);
  });

  it('flattened objects keep the surviving normal; all-zero gives the identity', () => {
    const out = f64(9);
    normalMatrix(out, mat4.fromScaling(f64(16), [1, 1, 0]));
    near(mapNormal(out, [0, 0, 1]), [0, 0, 1], 12);
    normalMatrix(out, f64(16));
    expect(Array.from(out)).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
  });

  it('writes at an offset into a Float32Array', () => {
    const out = new Float32Array(12).fill(7);
    normalMatrix(out, mat4.identity(f64(16)), 0, 2);
    expect(Array.from(out)).toEqual([7, 7, 1, 0, 0, 0, 1, 0, 0, 0, 1, 7]);
  });
});

describe('determinant3', () => {
  it('reads the 3x3 at an offset', () => {
    const flat = new Float64Array(32);
    flat.set(mat4.fromScaling(f64(16), [2, 3, -4]), 16);
    expect(determinant3(flat, 16)).toBe(-24);
  });
});

describe('InstanceBatch', () => {
  const meshes = createCatalog(new Map([['Cube', cube()], ['Sphere', sphere(8, 4)]]));
  const red = [1, 0, 0];
  const item = (mesh: string, world: ArrayLike<number>, extra: object = {}) => ({ mesh, world, color: red, shininess: 16, ...extra });

  it('groups by mesh, then handedness, and keeps item indices as pick ids', () => {
    const items = [
      item('Sphere', mat4.fromTranslation(f64(16), [1, 0, 0])),
      item('Cube', mat4.fromScaling(f64(16), [-1, 1, 1])),
      item('Cube', mat4.identity(f64(16)), { selected: true }),
      item('Teapot', mat4.identity(f64(16))),
      item('Sphere', mat4.fromTranslation(f64(16), [2, 0, 0])),
    ];
    const b = new InstanceBatch();
    expect(b.pack(items, meshes, null)).toBe(4);
    expect(b.skipped).toBe(1);
    expect(b.groupCount).toBe(3);
    expect(Array.from(b.groupMesh.subarray(0, 3))).toEqual([0, 0, 1]);
    expect(Array.from(b.groupMirrored.subarray(0, 3))).toEqual([0, 1, 0]);
    expect(Array.from(b.groupStart.subarray(0, 3))).toEqual([0, 1, 2]);
    expect(Array.from(b.groupLength.subarray(0, 3))).toEqual([1, 1, 2]);
    const ids = [0, 1, 2, 3].map((s) => b.ids[s * INSTANCE_FLOATS + SLOT.id]);
    expect(ids).toEqual([2, 1, 0, 4]);
    const at = (slot: number, k: number) => b.data[slot * INSTANCE_FLOATS + k];
    expect(at(2, SLOT.world + 12)).toBe(1);
    expect(at(3, SLOT.world + 12)).toBe(2);
    expect([at(0, SLOT.selected), at(1, SLOT.selected)]).toEqual([1, 0]);
    expect(at(0, SLOT.shininess)).toBe(16);
    expect([0, 1, 2, 3].map((k) => at(0, SLOT.color + k))).toEqual([1, 0, 0, 1]);
  });

  it('reads worlds from a flat buffer at an offset', () => {
    const flat = new Float64Array(48);
    for (let i = 0; i < 3; i++) flat.set(mat4.fromTranslation(f64(16), [i, 10 * i, 0]), 16 * i);
    const items = [0, 1, 2].map((i) => ({ mesh: 'Cube', world: flat, offset: 16 * i, color: red, shininess: 8 }));
    const b = new InstanceBatch();
    b.pack(items, meshes, null);
    expect([0, 1, 2].map((s) => b.data[s * INSTANCE_FLOATS + 13])).toEqual([0, 10, 20]);
  });

  it('packs only the selected items with filter "selected", and ghost opacity from rgba', () => {
    const b = new InstanceBatch();
    const items = [item('Cube', mat4.identity(f64(16))), item('Cube', mat4.identity(f64(16)), { selected: true })];
    expect(b.pack(items, meshes, null, 'selected')).toBe(1);
    expect(b.ids[SLOT.id]).toBe(1);
    const ghosts = [{ mesh: 'Sphere', world: mat4.identity(f64(16)), color: [0.2, 0.4, 0.6, 0.25] }];
    b.pack(ghosts, meshes, null, 'all', -1);
    expect(b.data[SLOT.color + 3]).toBe(0.25);
    expect(b.data[SLOT.shininess]).toBe(32);
  });

  it('culls items outside the view and picks levels of detail by on-screen size', () => {
    const lodMeshes = createCatalog(new Map([['Cube', cube()], ['Sphere', { ...sphere(32, 16), lods: [sphere(16, 8), sphere(8, 4)] }]]));
    // Camera at z = 10 looking -Z, 90° field of view, 200 px tall: a sphere of radius r at depth d spans 100 r / d px.
    const view = mat4.fromTranslation(f64(16), [0, 0, -10]);
    const proj = mat4.perspective(f64(16), Math.PI / 2, 1, 0.1, 100);
    const vp = mat4.multiply(f64(16), proj, view);
    const cull = setViewCull(createViewCull(), vp, proj[0], proj[5], 200);
    const at = (x: number, s: number) => {
      const m = mat4.fromTranslation(f64(16), [x, 0, 0]);
      return mat4.scale(m, m, [s, s, s]);
    };
    const items = [
      item('Sphere', at(0, 20)), // radius 10 at depth 10 -> 100 px: finest level
      item('Sphere', at(0, 4)), // 20 px: level 1
      item('Sphere', at(0, 1)), // 5 px: level 2
      item('Sphere', at(100, 1)), // far off to the side: culled
      item('Cube', at(0, 1)),
    ];
    const b = new InstanceBatch();
    expect(b.pack(items, lodMeshes, cull)).toBe(4);
    expect(b.culled).toBe(1);
    // Uploaded meshes: Cube 0, Sphere levels 1, 2, 3.
    expect(Array.from(b.groupMesh.subarray(0, b.groupCount))).toEqual([0, 1, 2, 3]);
    expect([0, 1, 2, 3].map((s) => b.ids[s * INSTANCE_FLOATS + SLOT.id])).toEqual([4, 0, 1, 2]);
  });

  it('reuses its arrays once grown', () => {
    const b = new InstanceBatch();
    const many = Array.from({ length: 100 }, () => item('Cube', mat4.identity(f64(16))));
    b.pack(many, meshes, null);
    const data = b.data;
    b.pack(many.slice(0, 50), meshes, null);
    b.pack(many, meshes, null);
    expect(b.data).toBe(data);
    expect(b.count).toBe(100);
    expect(b.groupCount).toBe(1);
  });
});

describe('packLights', () => {
  it('packs scene lights as points with colour x intensity, at most eight', () => {
    const out = createLightUniforms();
    const lights = Array.from({ length: 10 }, (_, i) => ({ position: [i, 2, 3], color: [1, 0.5, 0], intensity: 2 }));
    packLights(out, lights, mat4.identity(f64(16)));
    expect(out.count).toBe(8);
    expect(Array.from(out.position.subarray(4, 8))).toEqual([1, 2, 3, 1]);
    expect(Array.from(out.color.subarray(0, 3))).toEqual([2, 1, 0]);
  });

  it('turns the default rig with the camera', () => {
    const out = createLightUniforms();
    packLights(out, [], mat4.identity(f64(16)));
    expect(out.count).toBe(3);
    const d = DEFAULT_RIG[0].direction;
    const len = Math.hypot(...d);
    near(out.position.subarray(0, 4), [d[0] / len, d[1] / len, d[2] / len, 0]);
    // A camera turned 90° about Y (looking down -X): camera +Z (toward the viewer) is world +X.
    const cam = mat4.fromRotation(f64(16), Math.PI / 2, [0, 1, 0]);
    packLights(out, undefined, mat4.invert(f64(16), cam)!);
    near(out.position.subarray(0, 3), [d[2] / len, d[1] / len, -d[0] / len]);
  });
});
