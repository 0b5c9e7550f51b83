// Small valid scene documents for the scene tests, as plain JSON values.
export const I = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];

/** Translation by (x, y, z). */
export function tr(x: number, y: number, z: number): number[] {
  return [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, y, z, 1];
}

/** Rotation about z by `deg` degrees. */
export function rz(deg: number): number[] {
  const c = Math.cos((deg * Math.PI) / 180);
  const s = Math.sin((deg * Math.PI) / 180);
  return [c, s, 0, 0, -s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
}

/** A small valid scene using every section. */
// eslint-disable-next-line @typescript-eslint/no-explicit-any
export function base(): any {
  return {
    format: 'inbetween-scene',
    version: 1,
    name: 'Test',
    timeline: { fps: 24, start: 0, end: 48, interpolation: 'polar-slerp' },
    background: [0.1, 0.1, 0.12],
    meshes: [{ name: 'Tri', obj: 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' }, { name: 'Ball', primitive: 'sphere' }],
    materials: [{ name: 'Red', color: [0.8, 0.1, 0.1], shininess: 32 }],
    objects: [
      { name: 'Root', parent: null, mesh: 'Cube', material: 'Red', matrix: I,
        keyframes: [{ frame: 0, matrix: I }, { frame: 24, matrix: tr(1, 0, 0) }] },
      { name: 'Arm', parent: 'Root', mesh: 'Tri', matrix: tr(0, 1, 0), interpolation: 'catmull-rom' },
      { name: 'Pivot', parent: 'Arm', mesh: null, matrix: I },
    ],
    cameras: [{ name: 'Main', matrix: tr(0, 2, 10), fovY: 45, near: 0.1, far: 100 }],
    lights: [{ name: 'Key', position: [5, 10, 5], color: [1, 1, 1], intensity: 1 }],
  };
}
