import { describe, expect, it } from 'vitest';
import { builtinMeshes, cone, cube, cylinder, plane, sphere, torus, BUILTIN_MESHES } from '../../src/render/primitives';
import { meshStats, type MeshData } from '../../src/render/mesh';

/** Vertex id after welding equal positions (to 1e-6), so seams and split normals do not count as holes. */
function welded(mesh: MeshData): Int32Array {
  const ids = new Int32Array(mesh.positions.length / 3);
  const seen = new Map<string, number>();
  for (let v = 0; v < ids.length; v++) {
    const key = [0, 1, 2].map((k) => Math.round(mesh.positions[3 * v + k] * 1e6)).join(',');
    if (!seen.has(key)) seen.set(key, seen.size);
    ids[v] = seen.get(key)!;
  }
  return ids;
}

/**
 * Closed and consistently oriented: every directed edge is matched by as many
 * reverse traversals; `manifold` also asks that each directed edge occurs once.
 */
function orientedClosed(mesh: MeshData, manifold = true): boolean {
  const ids = welded(mesh);
  const edges = new Map<string, number>();
  const t = mesh.indices;
  for (let i = 0; i < t.length; i += 3) {
    for (let k = 0; k < 3; k++) {
      const key = `${ids[t[i + k]]}>${ids[t[i + ((k + 1) % 3)]]}`;
      edges.set(key, (edges.get(key) ?? 0) + 1);
    }
  }
  for (const [key, count] of edges) {
    const [a, b] = key.split('>');
    if ((manifold && count !== 1) || edges.get(`${b}>${a}`) !== count) return false;
  }
  return true;
}

function corner(mesh: MeshData, i: number): [number, number, number] {
  const v = mesh.indices[i];
  return [mesh.positions[3 * v], mesh.positions[3 * v + 1], mesh.positions[3 * v + 2]];
}

/** Signed volume by the divergence theorem: positive when triangles wind counter-clockwise seen from outside. */
function volume(mesh: MeshData): number {
  let sum = 0;
  for (let i = 0; i < mesh.indices.length; i += 3) {
    const [a, b, c] = [corner(mesh, i), corner(mesh, i + 1), corner(mesh, i + 2)];
    sum += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return sum / 6;
}

/** Each triangle's geometric normal agrees with its vertex normals (dot > 0). */
function facesAgreeWithNormals(mesh: MeshData): boolean {
  for (let i = 0; i < mesh.indices.length; i += 3) {
    const [a, b, c] = [corner(mesh, i), corner(mesh, i + 1), corner(mesh, i + 2)];
    const u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    const w = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    const n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
    for (let k = 0; k < 3; k++) {
      const v = mesh.indices[i + k];
      const dot = n[0] * mesh.normals[3 * v] + n[1] * mesh.normals[3 * v + 1] + n[2] * mesh.normals[3 * v + 2];
      if (!(dot > 0)) return false;
    }
  }
  return true;
}

function bounds(mesh: MeshData): number[] {
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < mesh.positions.length; i++) {
    lo[i % 3] = Math.min(lo[i % 3], mesh.positions[i]);
    hi[i % 3] = Math.max(hi[i % 3], mesh.positions[i]);
  }
  return [...lo, ...hi];
}

const solids: [string, () => MeshData, number, number][] = [
  // name, generator, expected volume, tolerance (polygonal approximations are a little smaller)
  ['cube', cube, 1, 1e-6],
  ['sphere', () => sphere(64, 32), Math.PI / 6, 0.01],
  ['cylinder', () => cylinder(64), Math.PI / 4, 0.005],
  ['cone', () => cone(64), Math.PI / 12, 0.002],
  ['torus', () => torus(0.375, 0.125, 96, 48), 2 * Math.PI ** 2 * 0.375 * 0.125 ** 2, 0.001],
];

describe('primitives', () => {
  for (const [name, make, expected, tol] of solids) {
    describe(name, () => {
      const mesh = make();
      it('has consistent arrays', () => {
        expect(meshStats(mesh).triangles).toBeGreaterThan(0);
      });
      it('is closed with consistent orientation', () => expect(orientedClosed(mesh)).toBe(true));
      it('winds counter-clockwise outward (positive volume of the right size)', () => {
        expect(volume(mesh)).toBeGreaterThan(0);
        expect(Math.abs(volume(mesh) - expected)).toBeLessThan(tol);
      });
      it('has unit normals that agree with the faces', () => {
        for (let v = 0; v < mesh.normals.length; v += 3) {
          expect(Math.hypot(mesh.normals[v], mesh.normals[v + 1], mesh.normals[v + 2])).toBeCloseTo(1, 6);
        }
        expect(facesAgreeWithNormals(mesh)).toBe(true);
      });
      it('is unit-sized and centred', () => {
        const b = bounds(mesh);
        // Fits [-0.5, 0.5]^3, spans exactly 1 in X and Z, and is symmetric about the origin in X and Z.
        expect(Math.max(...b.map(Math.abs))).toBeLessThanOrEqual(0.5 + 1e-7);
        expect(b[3] - b[0]).toBeCloseTo(1, 6);
        expect(b[5] - b[2]).toBeCloseTo(1, 6);
        expect(b[0] + b[3]).toBeCloseTo(0, 6);
        expect(b[2] + b[5]).toBeCloseTo(0, 6);
      });
    });
  }

  it('cube has 24 vertices, 12 triangles and touches every face of the unit box', () => {
    const mesh = cube();
    expect(meshStats(mesh)).toEqual({ vertices: 24, triangles: 12 });
    expect(bounds(mesh)).toEqual([-0.5, -0.5, -0.5, 0.5, 0.5, 0.5]);
  });

  it('sphere normals point along the position', () => {
    const mesh = sphere(8, 4);
    for (let v = 0; v < mesh.positions.length; v += 3) {
      for (let k = 0; k < 3; k++) expect(mesh.normals[v + k]).toBeCloseTo(2 * mesh.positions[v + k], 6);
    }
    expect(meshStats(mesh)).toEqual({ vertices: 2 + 3 * 8, triangles: 2 * 8 + 2 * 2 * 8 });
  });

  it('plane is two-sided: a +Y face and a -Y face, closed, zero volume', () => {
    const mesh = plane();
    expect(meshStats(mesh)).toEqual({ vertices: 8, triangles: 4 });
    // The two faces share their diagonal, so that edge is traversed twice each way.
    expect(orientedClosed(mesh, false)).toBe(true);
    expect(volume(mesh)).toBeCloseTo(0, 12);
    expect(facesAgreeWithNormals(mesh)).toBe(true);
    expect(Array.from(mesh.normals.subarray(0, 3))).toEqual([0, 1, 0]);
    expect(Array.from(mesh.normals.subarray(12, 15))).toEqual([0, -1, 0]);
    expect(bounds(mesh)).toEqual([-0.5, 0, -0.5, 0.5, 0, 0.5]);
  });

  it('torus lies around the Y axis with outer diameter 1 and height 0.25', () => {
    expect(bounds(torus())).toEqual([-0.5, -0.125, -0.5, 0.5, 0.125, 0.5].map((b) => expect.closeTo(b, 6)));
  });

  it('builtinMeshes gives the five scene names', () => {
    expect([...builtinMeshes().keys()]).toEqual([...BUILTIN_MESHES]);
  });

  it('curved built-ins carry two coarser, closed levels of detail', () => {
    const meshes = builtinMeshes();
    for (const name of ['Sphere', 'Cylinder', 'Torus']) {
      const mesh = meshes.get(name)!;
      const counts = [mesh, ...mesh.lods!].map((m) => meshStats(m).triangles);
      expect(counts.length, name).toBe(3);
      expect(counts[1], name).toBeLessThanOrEqual(counts[0] / 2);
      expect(counts[2], name).toBeLessThanOrEqual(counts[1] / 2);
      for (const lod of mesh.lods!) expect(orientedClosed(lod), name).toBe(true);
    }
    expect(meshes.get('Sphere')!.lods!.map((m) => meshStats(m).triangles)).toEqual([224, 48]);
    expect(meshes.get('Cube')!.lods).toBeUndefined();
  });

  it('meshStats rejects inconsistent arrays', () => {
    const good = cube();
    expect(() => meshStats({ ...good, normals: good.normals.subarray(3) })).toThrow(/do not match/);
    expect(() => meshStats({ ...good, indices: good.indices.subarray(1) })).toThrow(/multiple of 3/);
    expect(() => meshStats({ ...good, indices: new Uint32Array([0, 1, 24]) })).toThrow(/out of range/);
  });
});
