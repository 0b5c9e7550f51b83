// Example: a robot walking across a floor (a hierarchy of 8 objects). The
// Hips pivot carries the body, head and limbs; each limb is keyed as a turn
// about its joint (hip or shoulder), so the whole walk is keyframed matrices.
// Keys every 12 frames at the walk's four poses (left contact, passing, right
// contact, passing) over a 48-frame stride, two strides across the floor.
// The turns between keys are large (legs 38°, arms 70°), so the modes differ
// visibly: linear-matrix shrinks a limb halfway between keys, catmull-rom
// eases into the extremes where polar-slerp turns at constant speed.
import { type M4, type ObjectSpec, axisAngle, camera, every, makeScene, mul, trs } from './build';
import type { Scene } from '../../scene';

const STRIDE = 48;
const KEY_STEP = 12;
const END = 96;
const LEG = 1.6;
const ARM = 1.2;
const SWING = 38; // leg turn (degrees) at a contact pose
const ARM_SWING = 70;
/** Two strides of four steps, each as long as the legs' span at contact. */
const DISTANCE = (2 * END / STRIDE) * 2 * LEG * Math.sin((SWING * Math.PI) / 180);

/** Leg or arm swing (degrees) at frame f: the amplitude at a contact pose, 0 when passing; the right side is the opposite phase. */
function swing(f: number, amplitude: number): number {
  return Math.round(amplitude * Math.cos((2 * Math.PI * f) / STRIDE) * 1e9) / 1e9;
}

/** A limb of `length` hanging from `joint`, turned `deg` about x, drawn as a cylinder of radius r. */
function limb(joint: [number, number, number], deg: number, length: number, r: number): M4 {
  const pivot = trs(joint, axisAngle([1, 0, 0], deg));
  return mul(pivot, trs([0, -length / 2, 0], undefined, [r, length, r]));
}

function limbObject(name: string, joint: [number, number, number], sign: number, amplitude: number, length: number, r: number): ObjectSpec {
  return {
    name, parent: 'Hips', mesh: 'Cylinder', material: 'Joint',
    keys: every(KEY_STEP, END).map((f) => [f, limb(joint, sign * swing(f, amplitude), length, r)]),
  };
}

/** Hips: forward along +z, low at contact and high when passing so the feet stay on the floor, swaying toward the standing leg. */
function hips(f: number): M4 {
  const legTurn = (swing(f, SWING) * Math.PI) / 180;
  const y = LEG * Math.cos(legTurn) + 0.05;
  const z = -DISTANCE / 2 + (DISTANCE * f) / END;
  return trs([0, y, z], axisAngle([0, 1, 0], 8 * Math.sin((2 * Math.PI * f) / STRIDE)));
}

/** The robot scene. */
export function robot(): Scene {
  return makeScene({
    name: 'Robot walk',
    timeline: { fps: 24, start: 0, end: END, interpolation: 'polar-slerp' },
    background: [0.55, 0.65, 0.78],
    materials: [
      { name: 'Floor', color: [0.42, 0.45, 0.4], shininess: 4 },
      { name: 'Steel', color: [0.22, 0.42, 0.78], shininess: 48 },
      { name: 'Visor', color: [0.95, 0.62, 0.12], shininess: 96 },
      { name: 'Joint', color: [0.3, 0.3, 0.34], shininess: 24 },
    ],
    objects: [
      { name: 'Floor', mesh: 'Plane', material: 'Floor', matrix: trs([0, 0, 0], undefined, [16, 1, 16]) },
      { name: 'Hips', mesh: null, keys: every(KEY_STEP, END).map((f) => [f, hips(f)]) },
      { name: 'Body', parent: 'Hips', mesh: 'Cube', material: 'Steel', matrix: trs([0, 0.8, 0], undefined, [1.1, 1.4, 0.6]) },
      {
        name: 'Head', parent: 'Hips', mesh: 'Sphere', material: 'Visor', interpolation: 'catmull-rom',
        keys: [0, 20, 44, 60, 80, 96].map((f, i) => [f, trs([0, 1.9, 0], axisAngle([0, 1, 0], [0, 18, -14, 10, -20, 0][i]), [0.75, 0.7, 0.75])]),
      },
      limbObject('Left leg', [0.32, 0, 0], 1, SWING, LEG, 0.34),
      limbObject('Right leg', [-0.32, 0, 0], -1, SWING, LEG, 0.34),
      limbObject('Left arm', [0.72, 1.35, 0], -1, ARM_SWING, ARM, 0.24),
      limbObject('Right arm', [-0.72, 1.35, 0], 1, ARM_SWING, ARM, 0.24),
    ],
    cameras: [
      camera('Three-quarter', [6.4, 3.7, 7.7], [-0.7, 1.3, 0.9], 45),
      camera('Side', [15.6, 3.1, 0.1], [0, 1.9, 0.1], 40),
      camera('Front', [1.3, 2.5, 10.3], [-0.5, 1.4, 0.15], 40),
    ],
    lights: [
      { name: 'Key', position: [6, 10, 7], color: [1, 0.96, 0.9], intensity: 1 },
      { name: 'Fill', position: [-7, 5, -3], color: [0.6, 0.7, 1], intensity: 0.45 },
    ],
  });
}
