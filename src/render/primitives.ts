// Built-in meshes generated in code: Cube, Sphere, Cylinder, Plane, Torus (the
// scene's built-in names), plus a Cone for manipulator arrow tips. Pure; no WebGL.
// Invariants: every mesh is unit-sized and centred at the origin: it fits the
// box [-0.5, 0.5]^3 and touches it (Cube edge 1; Sphere, Cylinder and Torus of
// diameter 1; Cylinder and Cone of height 1 along +Y; Plane 1 x 1 in XZ facing
// +Y). Triangles are counter-clockwise seen from outside, normals unit and
// outward; every mesh is closed (Plane is two-sided: a +Y and a -Y face), so each
// edge is shared by exactly two triangles that traverse it in opposite
// directions. Cost: O(segments x rings) at creation; nothing is cached.
// builtinMeshes() also builds coarser levels of detail for the curved ones.
import type { MeshData } from './mesh';

/** Accumulates vertices and triangles; converts to typed arrays once. */
class Builder {
  readonly p: number[] = [];
  readonly n: number[] = [];
  readonly i: number[] = [];

  vertex(x: number, y: number, z: number, nx: number, ny: number, nz: number): number {
    const len = Math.hypot(nx, ny, nz) || 1;
    this.p.push(x, y, z);
    this.n.push(nx / len, ny / len, nz / len);
    return this.p.length / 3 - 1;
  }

  tri(a: number, b: number, c: number): void {
    this.i.push(a, b, c);
  }

  /** Quad a-b-c-d counter-clockwise seen from outside. */
  quad(a: number, b: number, c: number, d: number): void {
    this.i.push(a, b, c, a, c, d);
  }

  build(): MeshData {
    return { positions: new Float32Array(this.p), normals: new Float32Array(this.n), indices: new Uint32Array(this.i) };
  }
}

/** Cube of edge 1 with flat faces (24 vertices, 12 triangles). */
export function cube(): MeshData {
  const b = new Builder();
  // For each face: its normal n and two in-plane axes u, v with u x v = n.
  const faces = [
    [1, 0, 0, 0, 1, 0, 0, 0, 1], [-1, 0, 0, 0, 0, 1, 0, 1, 0],
    [0, 1, 0, 0, 0, 1, 1, 0, 0], [0, -1, 0, 1, 0, 0, 0, 0, 1],
    [0, 0, 1, 1, 0, 0, 0, 1, 0], [0, 0, -1, 0, 1, 0, 1, 0, 0],
  ];
  for (const [nx, ny, nz, ux, uy, uz, vx, vy, vz] of faces) {
    const corner = (su: number, sv: number) =>
      b.vertex(
        0.5 * (nx + su * ux + sv * vx), 0.5 * (ny + su * uy + sv * vy), 0.5 * (nz + su * uz + sv * vz),
        nx, ny, nz,
      );
    b.quad(corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1));
  }
  return b.build();
}

/** UV sphere of radius 0.5; one vertex per pole, rings wrap without a seam. */
export function sphere(segments = 32, rings = 16): MeshData {
  const b = new Builder();
  const north = b.vertex(0, 0.5, 0, 0, 1, 0);
  for (let r = 1; r < rings; r++) {
    const phi = (Math.PI * r) / rings;
    for (let s = 0; s < segments; s++) {
      const theta = (2 * Math.PI * s) / segments;
      const x = Math.sin(phi) * Math.cos(theta);
      const z = -Math.sin(phi) * Math.sin(theta);
      const y = Math.cos(phi);
      b.vertex(0.5 * x, 0.5 * y, 0.5 * z, x, y, z);
    }
  }
  const south = b.vertex(0, -0.5, 0, 0, -1, 0);
  const at = (r: number, s: number) => 1 + (r - 1) * segments + (s % segments);
  for (let s = 0; s < segments; s++) {
    b.tri(north, at(1, s), at(1, s + 1));
    for (let r = 1; r < rings - 1; r++) b.quad(at(r, s), at(r + 1, s), at(r + 1, s + 1), at(r, s + 1));
    b.tri(south, at(rings - 1, s + 1), at(rings - 1, s));
  }
  return b.build();
}

/** Adds a flat disc cap at height y facing +Y (up) or -Y. */
function cap(b: Builder, segments: number, y: number, radius: number, up: boolean): void {
  const ny = up ? 1 : -1;
  const centre = b.vertex(0, y, 0, 0, ny, 0);
  const first = b.p.length / 3;
  for (let s = 0; s < segments; s++) {
    const theta = (2 * Math.PI * s) / segments;
    b.vertex(radius * Math.cos(theta), y, -radius * Math.sin(theta), 0, ny, 0);
  }
  for (let s = 0; s < segments; s++) {
    const a = first + s;
    const c = first + ((s + 1) % segments);
    if (up) b.tri(centre, a, c);
    else b.tri(centre, c, a);
  }
}

/** Cylinder of radius 0.5 and height 1 along Y, with flat caps. */
export function cylinder(segments = 32): MeshData {
  const b = new Builder();
  const first = b.p.length / 3;
  for (let s = 0; s < segments; s++) {
    const theta = (2 * Math.PI * s) / segments;
    const x = Math.cos(theta);
    const z = -Math.sin(theta);
    b.vertex(0.5 * x, -0.5, 0.5 * z, x, 0, z);
    b.vertex(0.5 * x, 0.5, 0.5 * z, x, 0, z);
  }
  for (let s = 0; s < segments; s++) {
    const a = first + 2 * s;
    const c = first + 2 * ((s + 1) % segments);
    b.quad(a, c, c + 1, a + 1);
  }
  cap(b, segments, 0.5, 0.5, true);
  cap(b, segments, -0.5, 0.5, false);
  return b.build();
}

/** Cone of base radius 0.5 at y = -0.5 and apex at y = +0.5, smooth sides, flat base. */
export function cone(segments = 32): MeshData {
  const b = new Builder();
  // Side normals lean up by the slope: radius 0.5 over height 1 gives (1, 0.5) in (r, y).
  const first = b.p.length / 3;
  for (let s = 0; s < segments; s++) {
    const theta = (2 * Math.PI * s) / segments;
    const mid = (2 * Math.PI * (s + 0.5)) / segments;
    b.vertex(0.5 * Math.cos(theta), -0.5, -0.5 * Math.sin(theta), Math.cos(theta), 0.5, -Math.sin(theta));
    b.vertex(0, 0.5, 0, Math.cos(mid), 0.5, -Math.sin(mid));
  }
  for (let s = 0; s < segments; s++) {
    const a = first + 2 * s;
    b.tri(a, first + 2 * ((s + 1) % segments), a + 1);
  }
  cap(b, segments, -0.5, 0.5, false);
  return b.build();
}

/** Plane of 1 x 1 in XZ: a face toward +Y and a coincident one toward -Y, so it shows from both sides. */
export function plane(): MeshData {
  const b = new Builder();
  const top = [b.vertex(-0.5, 0, 0.5, 0, 1, 0), b.vertex(0.5, 0, 0.5, 0, 1, 0), b.vertex(0.5, 0, -0.5, 0, 1, 0), b.vertex(-0.5, 0, -0.5, 0, 1, 0)];
  b.quad(top[0], top[1], top[2], top[3]);
  const bottom = [b.vertex(-0.5, 0, 0.5, 0, -1, 0), b.vertex(-0.5, 0, -0.5, 0, -1, 0), b.vertex(0.5, 0, -0.5, 0, -1, 0), b.vertex(0.5, 0, 0.5, 0, -1, 0)];
  b.quad(bottom[0], bottom[1], bottom[2], bottom[3]);
  return b.build();
}

/**
 * Torus around the Y axis in the XZ plane. Defaults give outer diameter 1
 * (major radius 0.375, tube radius 0.125).
 */
export function torus(major = 0.375, minor = 0.125, segments = 48, sides = 16): MeshData {
  const b = new Builder();
  for (let s = 0; s < segments; s++) {
    const theta = (2 * Math.PI * s) / segments;
    const cx = Math.cos(theta);
    const cz = -Math.sin(theta);
    for (let k = 0; k < sides; k++) {
      const phi = (2 * Math.PI * k) / sides;
      const nx = Math.cos(phi) * cx;
      const ny = Math.sin(phi);
      const nz = Math.cos(phi) * cz;
      b.vertex(major * cx + minor * nx, minor * ny, major * cz + minor * nz, nx, ny, nz);
    }
  }
  const at = (s: number, k: number) => (s % segments) * sides + (k % sides);
  for (let s = 0; s < segments; s++) {
    for (let k = 0; k < sides; k++) b.quad(at(s, k), at(s + 1, k), at(s + 1, k + 1), at(s, k + 1));
  }
  return b.build();
}

/** The names of the built-in meshes, as scene files spell them. */
export const BUILTIN_MESHES = ['Cube', 'Sphere', 'Cylinder', 'Plane', 'Torus'] as const;

/**
 * A fresh map of the five built-in meshes, keyed by scene name. Sphere,
 * Cylinder and Torus carry two coarser levels of detail (each about a quarter
 * of the triangles) for when they are small on screen.
 */
export function builtinMeshes(): Map<string, MeshData> {
  const withLods = (mesh: MeshData, lods: MeshData[]): MeshData => ({ ...mesh, lods });
  return new Map<string, MeshData>([
    ['Cube', cube()],
    ['Sphere', withLods(sphere(32, 16), [sphere(16, 8), sphere(8, 4)])],
    ['Cylinder', withLods(cylinder(32), [cylinder(16), cylinder(8)])],
    ['Plane', plane()],
    ['Torus', withLods(torus(0.375, 0.125, 48, 16), [torus(0.375, 0.125, 24, 8), torus(0.375, 0.125, 12, 6)])],
  ]);
}
