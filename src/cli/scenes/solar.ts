// Example: a solar system of nested rotations. Orbit pivots (empty groups)
// turn about the Sun; the Moon's orbit pivot rides on the Earth's orbit; the
// Earth spins about its tilted axis. Keys are evenly spaced equal turns, so
// polar-slerp and catmull-rom both play them at constant speed.
import { type M4, axisAngle, camera, every, makeScene, mul, trs } from './build';
import type { Scene } from '../../scene';

const END = 240;
const Y: [number, number, number] = [0, 1, 0];

/** Keys every `step` frames of a steady turn of `turns` revolutions over the timeline about y. */
function spin(step: number, turns: number, after: (turn: M4) => M4 = (m) => m): [number, M4][] {
  return every(step, END).map((f) => [f, after(trs([0, 0, 0], axisAngle(Y, (360 * turns * f) / END)))]);
}

/** The solar system scene. */
export function solar(): Scene {
  const tilt = trs([9, 0, 0], axisAngle([0, 0, 1], 23.4));
  return makeScene({
    name: 'Solar system',
    timeline: { fps: 24, start: 0, end: END, interpolation: 'polar-slerp' },
    background: [0.02, 0.02, 0.06],
    materials: [
      { name: 'Sun', color: [1, 0.78, 0.22], shininess: 2 },
      { name: 'Earth', color: [0.16, 0.42, 0.9], shininess: 40 },
      { name: 'Moon', color: [0.72, 0.72, 0.7], shininess: 8 },
      { name: 'Mars', color: [0.82, 0.34, 0.18], shininess: 12 },
    ],
    objects: [
      { name: 'Sun', mesh: 'Sphere', material: 'Sun', keys: spin(30, 1, (m) => mul(m, trs([0, 0, 0], undefined, [4, 4, 4]))) },
      { name: 'Earth orbit', mesh: null, keys: spin(30, 1) },
      { name: 'Earth', parent: 'Earth orbit', mesh: 'Sphere', material: 'Earth', keys: spin(5, 8, (m) => mul(mul(tilt, m), trs([0, 0, 0], undefined, [1.6, 1.6, 1.6]))) },
      { name: 'Moon orbit', parent: 'Earth orbit', mesh: null, keys: spin(10, 4, (m) => mul(trs([9, 0, 0]), m)) },
      { name: 'Moon', parent: 'Moon orbit', mesh: 'Sphere', material: 'Moon', matrix: trs([2, 0, 0], undefined, [0.5, 0.5, 0.5]) },
      { name: 'Mars orbit', mesh: null, keys: spin(30, 0.53) },
      { name: 'Mars', parent: 'Mars orbit', mesh: 'Sphere', material: 'Mars', matrix: trs([14, 0, 0], undefined, [1.1, 1.1, 1.1]) },
    ],
    cameras: [
      camera('Overview', [-0.2, 25.1, 30.2], [-0.2, -1.5, -0.4], 45),
      camera('Top', [0, 38.5, -1.699], [0, 0, -1.7], 45, [0, 0, -1]),
      camera('Low', [34.3, 4, 20.7], [0.3, -0.3, -2], 40),
    ],
    lights: [
      { name: 'Sunlight', position: [0, 0, 0], color: [1, 0.95, 0.85], intensity: 1 },
      { name: 'Glow', position: [0, 13, 25], color: [1, 0.97, 0.9], intensity: 0.9 },
    ],
  });
}
