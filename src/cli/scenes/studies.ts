// Examples that each isolate one interpolation problem: non-uniform scale
// with shear, mirrored keys (negative determinant), a 180° turn (where
// linear-matrix collapses) and a long, unevenly keyed spline path.
import { type M4, type V3, axisAngle, camera, facing, frameAt, makeScene, mul, trs } from './build';
import { DART, LETTER_F } from './shapes';
import type { Light, Material, Scene } from '../../scene';

const LIGHTS: Light[] = [
  { name: 'Key', position: [5, 9, 7], color: [1, 0.97, 0.92], intensity: 1 },
  { name: 'Fill', position: [-6, 4, -2], color: [0.6, 0.68, 1], intensity: 0.4 },
];
const FLOOR: Material = { name: 'Floor', color: [0.4, 0.42, 0.44], shininess: 4 };
const floor = (size: number) => ({ name: 'Floor', mesh: 'Plane', material: 'Floor', matrix: trs([0, 0, 0], undefined, [size, 1, size]) });
const Y: V3 = [0, 1, 0];

/** A symmetric stretch: `scale` along the axes of a turn of `deg` about z. */
function stretchAlong(deg: number, scale: V3): number[] {
  const r = trs([0, 0, 0], axisAngle([0, 0, 1], deg));
  const s = mul(mul(r, trs([0, 0, 0], undefined, scale)), trs([0, 0, 0], axisAngle([0, 0, 1], -deg)));
  return [s[0], s[1], s[2], s[4], s[5], s[6], s[8], s[9], s[10]];
}

/** Non-uniform scale and shear, on a box, a ball and a parented stack. */
export function shear(): Scene {
  const sheared = (x: number): M4 => [1, 0, 0, 0, x, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
  return makeScene({
    name: 'Shear and stretch',
    timeline: { fps: 24, start: 0, end: 96, interpolation: 'polar-slerp' },
    background: [0.62, 0.66, 0.72],
    materials: [FLOOR, { name: 'Teal', color: [0.1, 0.6, 0.6], shininess: 32 }, { name: 'Coral', color: [0.95, 0.42, 0.36], shininess: 48 }, { name: 'Gold', color: [0.9, 0.72, 0.2], shininess: 64 }],
    objects: [
      floor(14),
      { name: 'Shear box', mesh: 'Cube', material: 'Teal', keys: [
        [0, trs([-3.5, 0.75, 0], undefined, [1.5, 1.5, 1.5])],
        [32, mul(trs([-3.5, 0.6, 0]), mul(sheared(0.9), trs([0, 0, 0], undefined, [1.2, 1.2, 1.5])))],
        [64, trs([-3.5, 0.5, 0], axisAngle(Y, 90), [2.4, 1, 1])],
        [96, trs([-3.5, 0.75, 0], undefined, [1.5, 1.5, 1.5])],
      ] },
      { name: 'Stretch ball', mesh: 'Sphere', material: 'Coral', keys: [
        [0, trs([3.5, 1, 0], undefined, [1.6, 1.6, 1.6])],
        [32, trs([3.5, 1.3, 0], undefined, stretchAlong(45, [2.6, 0.8, 1.4]))],
        [64, trs([3.5, 1.3, 0], undefined, stretchAlong(-45, [2.6, 0.8, 1.4]))],
        [96, trs([3.5, 1, 0], undefined, [1.6, 1.6, 1.6])],
      ] },
      { name: 'Tower', mesh: 'Cube', material: 'Teal', interpolation: 'catmull-rom', keys: [
        [0, trs([0, 1, -3], undefined, [1, 2, 1])],
        [24, mul(trs([0, 1, -3]), mul(sheared(0.5), trs([0, 0, 0], undefined, [1, 2, 1])))],
        [48, trs([0, 1, -3], undefined, [1, 2, 1])],
        [72, mul(trs([0, 1, -3]), mul(sheared(-0.5), trs([0, 0, 0], undefined, [1, 2, 1])))],
        [96, trs([0, 1, -3], undefined, [1, 2, 1])],
      ] },
      { name: 'Tower top', parent: 'Tower', mesh: 'Sphere', material: 'Gold', matrix: trs([0, 0.8, 0], undefined, [0.8, 0.4, 0.8]) },
    ],
    cameras: [camera('Front', [0.3, 8.4, 10.9], [0.3, 1.3, -1], 45), camera('Above', [6, 8.4, 6.7], [0.6, 0.7, -0.75], 45)],
    lights: LIGHTS,
  });
}

/** Mirrored keys: a flip from a normal to a mirrored F, and an F that stays mirrored while it turns. */
export function mirror(): Scene {
  const f = (x: number, deg: number, sx: number): M4 => trs([x, 1.1, 0], axisAngle(Y, deg), [sx * 1.4, 1.4, 0.9]);
  return makeScene({
    name: 'Mirrored keys',
    timeline: { fps: 24, start: 0, end: 96, interpolation: 'polar-slerp' },
    background: [0.66, 0.64, 0.7],
    meshes: [{ name: 'Letter F', obj: LETTER_F, primitive: null }],
    materials: [FLOOR, { name: 'Ink', color: [0.2, 0.22, 0.3], shininess: 16 }, { name: 'Red', color: [0.85, 0.2, 0.2], shininess: 48 }, { name: 'Green', color: [0.2, 0.65, 0.3], shininess: 48 }],
    objects: [
      floor(18),
      { name: 'Reference', mesh: 'Letter F', material: 'Ink', matrix: f(-4, 0, 1) },
      { name: 'Flip', mesh: 'Letter F', material: 'Red', keys: [[0, f(0, 0, 1)], [48, f(0, 0, -1)], [96, f(0, 0, 1)]] },
      { name: 'Mirrored turn', mesh: 'Letter F', material: 'Green', keys: [[0, f(4, 0, -1)], [48, f(4, 120, -1)], [96, f(4, 0, -1)]] },
    ],
    cameras: [camera('Front', [0, 3.8, 12.3], [0, 1.06, 0], 45), camera('Behind', [2.8, 4.2, -11.6], [0.3, 0.9, 0], 45)],
    lights: LIGHTS,
  });
}

/** The 180° turn, once per mode side by side: linear-matrix collapses to a line halfway. */
export function turn(): Scene {
  const pointer = (z: number, deg: number): M4 => trs([0, 1, z], axisAngle(Y, deg), [3, 0.35, 0.6]);
  const modes = [['Step', 'step', 'Grey'], ['Linear matrix', 'linear-matrix', 'Red'], ['Polar slerp', 'polar-slerp', 'Blue'], ['Catmull-Rom', 'catmull-rom', 'Green']] as const;
  return makeScene({
    name: 'Half turn',
    timeline: { fps: 24, start: 0, end: 96, interpolation: 'polar-slerp' },
    background: [0.6, 0.65, 0.7],
    materials: [
      FLOOR, { name: 'Grey', color: [0.55, 0.55, 0.55], shininess: 16 }, { name: 'Red', color: [0.86, 0.24, 0.2], shininess: 48 },
      { name: 'Blue', color: [0.2, 0.4, 0.88], shininess: 48 }, { name: 'Green', color: [0.22, 0.68, 0.32], shininess: 48 },
    ],
    objects: [
      floor(16),
      ...modes.map(([name, mode, material], i) => ({
        name, mesh: 'Cube', material, interpolation: mode,
        keys: [[0, pointer(-4.5 + 3 * i, 0)], [48, pointer(-4.5 + 3 * i, 180)], [96, pointer(-4.5 + 3 * i, 0)]] as [number, M4][],
      })),
    ],
    cameras: [camera('Three-quarter', [7.4, 5.7, 9], [-0.3, 0.5, 1.3], 45), camera('Top', [0, 16, 0.62], [0, 1, 0.61], 45, [0, 0, -1])],
    lights: LIGHTS,
  });
}

const PATH_FRAMES = [0, 9, 20, 26, 41, 55, 62, 80, 96, 104, 121, 133, 150, 158, 171, 184, 192];

/** A figure-eight path at parameter u, and its direction. */
function path(u: number): { p: V3; d: V3 } {
  return {
    p: [7 * Math.sin(u), 2.6 + 1.2 * Math.cos(u), 3.5 * Math.sin(2 * u)],
    d: [7 * Math.cos(u), -1.2 * Math.sin(u), 7 * Math.cos(2 * u)],
  };
}

/** A dart flying a figure eight through 17 unevenly spaced keys, in catmull-rom and in polar-slerp. */
export function spline(): Scene {
  const keys = PATH_FRAMES.map((frame): [number, M4] => {
    const { p, d } = path((2 * Math.PI * frame) / 192);
    return [frame, mul(frameAt(facing(d), p), trs([0, 0, 0], undefined, [2, 2, 2]))];
  });
  return makeScene({
    name: 'Spline path',
    timeline: { fps: 24, start: 0, end: 192, interpolation: 'catmull-rom' },
    background: [0.58, 0.7, 0.84],
    meshes: [{ name: 'Dart', obj: DART, primitive: null }],
    materials: [FLOOR, { name: 'Paper', color: [0.96, 0.95, 0.9], shininess: 24 }, { name: 'Orange', color: [0.95, 0.5, 0.12], shininess: 24 }, { name: 'Marker', color: [0.95, 0.85, 0.2], shininess: 64 }],
    objects: [
      floor(20),
      { name: 'Dart', mesh: 'Dart', material: 'Paper', keys },
      { name: 'Dart (polar-slerp)', mesh: 'Dart', material: 'Orange', interpolation: 'polar-slerp', keys },
      { name: 'Key markers', mesh: null, matrix: trs([0, 0, 0]) },
      ...keys.map(([frame, m]) => ({ name: `Key ${frame}`, parent: 'Key markers', mesh: 'Sphere', material: 'Marker', matrix: trs([m[12], m[13], m[14]], undefined, [0.22, 0.22, 0.22]) })),
    ],
    cameras: [camera('Overview', [0.1, 18, 18.6], [0.1, 2.6, 0.2], 45), camera('Low', [17.5, 3.5, 9.9], [0.6, 2.9, -1], 45)],
    lights: LIGHTS,
  });
}
