// The example scenes shipped in public/scenes/, with the titles and
// descriptions the studio's example menu shows (public/scenes/index.json).
import type { Scene } from '../../scene';
import { robot } from './robot';
import { solar } from './solar';
import { mirror, shear, spline, turn } from './studies';

/** One example: its file name, menu name, one-line description and builder. */
export interface Example {
  file: string;
  name: string;
  description: string;
  build: () => Scene;
}

/** Every example, in menu order; robot.json is the studio's default scene. */
export const EXAMPLES: readonly Example[] = [
  { file: 'robot.json', name: 'Robot walk', description: 'A hierarchy of 8 objects: a robot walking across the floor, limbs keyed as turns about their joints.', build: robot },
  { file: 'solar.json', name: 'Solar system', description: 'Nested rotations: orbit pivots carry the Earth, its Moon and Mars; the Earth spins about a tilted axis.', build: solar },
  { file: 'shear.json', name: 'Shear and stretch', description: 'Non-uniform scale and shear: polar decomposition splits each key into a rotation and a symmetric stretch.', build: shear },
  { file: 'mirror.json', name: 'Mirrored keys', description: 'Negative determinants: a flip from a normal to a mirrored F, and an F that stays mirrored while it turns.', build: mirror },
  { file: 'turn.json', name: 'Half turn', description: 'A 180° turn in each mode side by side: linear-matrix collapses to a flat line halfway.', build: turn },
  { file: 'spline.json', name: 'Spline path', description: 'A dart flying a figure eight through 17 unevenly spaced keys: catmull-rom against polar-slerp.', build: spline },
];
