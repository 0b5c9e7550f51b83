// The example scenes: the committed files are exactly what the builders
// write, each loads, bakes, and shows what it was built to show.
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { exampleFiles } from '../../src/cli/examples';
import { EXAMPLES } from '../../src/cli/scenes';
import { main } from '../../src/cli/bake';
import { type Scene, createEngine, parseScene, serializeScene } from '../../src/scene';
import { perspective, viewFromCamera } from '../../src/render/camera';
import { buildMeshes } from '../../src/ui/viewport/meshes';
import { meshBox } from '../../src/ui/viewport/framing';

/** The studio's viewport at the 1280 x 800 page the goldens use (CSS pixels). */
const VIEWPORT = { width: 802, height: 761 };

/** NDC extent [minX, maxX, minY, maxY] of every mesh object but the floor, over the whole animation, seen by the scene's first camera. */
function subjectExtent(scene: Scene): number[] {
  const e = createEngine(scene);
  const meshes = buildMeshes(scene);
  const cam = scene.cameras[0];
  const view = viewFromCamera(new Float64Array(16), cam.matrix);
  const proj = perspective(new Float64Array(16), cam.fovY, VIEWPORT.width / VIEWPORT.height, cam.near, cam.far);
  const local = new Float64Array(16 * e.size), world = new Float64Array(16 * e.size);
  const out = [Infinity, -Infinity, Infinity, -Infinity];
  for (let f = e.start; f <= e.end; f++) {
    e.evaluateAll(f, local, world);
    scene.objects.forEach((o, i) => {
      if (o.mesh === null || o.name === 'Floor') return;
      const b = meshBox(meshes.get(o.mesh)!);
      for (let c = 0; c < 8; c++) {
        // a corner of the mesh's box, in object space, to world, to camera space
        const q = [b[c & 1 ? 3 : 0], b[c & 2 ? 4 : 1], b[c & 4 ? 5 : 2]];
        const p = [0, 1, 2].map((k) => world[16 * i + k] * q[0] + world[16 * i + 4 + k] * q[1] + world[16 * i + 8 + k] * q[2] + world[16 * i + 12 + k]);
        const v = [0, 1, 2].map((k) => view[k] * p[0] + view[4 + k] * p[1] + view[8 + k] * p[2] + view[12 + k]);
        const x = (proj[0] * v[0]) / -v[2], y = (proj[5] * v[1]) / -v[2];
        out[0] = Math.min(out[0], x); out[1] = Math.max(out[1], x);
        out[2] = Math.min(out[2], y); out[3] = Math.max(out[3], y);
      }
    });
  }
  return out;
}

const dir = join(import.meta.dirname, '../../public/scenes');
const read = (file: string) => readFileSync(join(dir, file), 'utf8');

function load(file: string): Scene {
  const r = parseScene(read(file), file);
  if (!r.ok) throw new Error(r.errors.map((e) => `${e.path}: ${e.message}`).join('\n'));
  return r.scene;
}

function det3(m: ArrayLike<number>): number {
  return m[0] * (m[5] * m[10] - m[9] * m[6]) - m[4] * (m[1] * m[10] - m[9] * m[2]) + m[8] * (m[1] * m[6] - m[5] * m[2]);
}

describe('example scenes', () => {
  it('the committed files are up to date (npx tsx src/cli/examples.ts)', () => {
    for (const [file, text] of exampleFiles()) expect(read(file), file).toBe(text);
  });

  it('the index lists every example, robot first', () => {
    const index = JSON.parse(read('index.json'));
    expect(index.scenes.map((s: { file: string }) => s.file)).toEqual(EXAMPLES.map((e) => e.file));
    expect(index.scenes[0]).toMatchObject({ file: 'robot.json', name: 'Robot walk' });
  });

  for (const example of EXAMPLES) {
    it(`${example.file} loads, saves canonically, has a camera, lights, a floor (but in space), and bakes`, () => {
      const scene = load(example.file);
      expect(serializeScene(scene)).toBe(read(example.file));
      expect(scene.cameras.length).toBeGreaterThan(0);
      expect(scene.lights.length).toBeGreaterThan(0);
      expect(scene.objects.some((o) => o.mesh === 'Plane')).toBe(example.file !== 'solar.json');
      let out = '';
      const code = main([example.file, '--world'], {
        stdout: (t) => { out += t; }, stderr: (t) => { throw new Error(t); },
        readFile: (p) => read(p), writeFile: () => {},
      });
      expect(code).toBe(0);
      const baked = JSON.parse(out);
      expect(baked.frames).toHaveLength(scene.timeline.end - scene.timeline.start + 1);
      expect(Object.keys(baked.world)).toEqual(scene.objects.map((o) => o.name));
    });
  }

  for (const example of EXAMPLES) {
    it(`${example.file}: the first camera shows the whole subject over its motion, filling most of the view`, () => {
      const [x0, x1, y0, y1] = subjectExtent(load(example.file));
      for (const v of [x0, x1, y0, y1]) expect(Math.abs(v)).toBeLessThan(0.95);
      expect(Math.max(x1 - x0, y1 - y0)).toBeGreaterThan(1.6); // over 80% of the width or the height
    });
  }

  it('robot: keys every 12 frames, with turns large enough that the modes differ halfway between keys', () => {
    const scene = load('robot.json');
    for (const o of scene.objects.filter((o) => o.timeline.size > 1 && o.name !== 'Head')) {
      expect(o.timeline.frames(), o.name).toEqual([0, 12, 24, 36, 48, 60, 72, 84, 96]);
    }
    const arm = scene.objects.find((o) => o.name === 'Left arm')!.timeline;
    const m = new Float64Array(16);
    const at6 = (mode: 'linear-matrix' | 'polar-slerp' | 'catmull-rom') => {
      arm.evaluate(m, 6, mode);
      return [Math.hypot(m[4], m[5], m[6]), (Math.atan2(m[6], m[5]) * 180) / Math.PI];
    };
    // 70° at frame 0, 0° at 12: linear-matrix shrinks the arm (length 1.2) to 1.2 cos 35°;
    // polar-slerp turns at constant speed (35°); catmull-rom eases out of the extreme (39.375°).
    const [linLen, linDeg] = at6('linear-matrix'), [polLen, polDeg] = at6('polar-slerp'), [crLen, crDeg] = at6('catmull-rom');
    expect(linLen).toBeCloseTo(1.2 * Math.cos((35 * Math.PI) / 180), 5);
    expect(polLen).toBeCloseTo(1.2, 5);
    expect(crLen).toBeCloseTo(1.2, 5);
    expect(linDeg).toBeCloseTo(-35, 4);
    expect(polDeg).toBeCloseTo(-35, 4);
    expect(crDeg).toBeCloseTo(-39.375, 4);
  });

  it('robot: 5-8 objects in a hierarchy, feet on the floor while walking', () => {
    const scene = load('robot.json');
    expect(scene.objects.length).toBeGreaterThanOrEqual(5);
    expect(scene.objects.length).toBeLessThanOrEqual(8);
    expect(scene.objects.filter((o) => o.parent === 'Hips').length).toBe(6);
    const e = createEngine(scene);
    const legs = [e.indexOf('Left leg'), e.indexOf('Right leg')];
    const w = new Float64Array(16);
    for (let f = 0; f <= 96; f += 0.5) {
      // The lowest foot (bottom centre of the leg cylinder: local (0, -0.5, 0)) is near the floor.
      const low = Math.min(...legs.map((i) => {
        e.evaluateWorld(w, i, f);
        return w[13] - 0.5 * w[5];
      }));
      expect(low).toBeGreaterThan(-0.02);
      expect(low).toBeLessThan(0.12);
    }
  });

  it('mirror: keys with negative determinants', () => {
    const scene = load('mirror.json');
    const flip = scene.objects.find((o) => o.name === 'Flip')!;
    expect(det3(flip.timeline.matrixAt(48)!)).toBeLessThan(0);
    expect(det3(flip.timeline.matrixAt(0)!)).toBeGreaterThan(0);
  });

  it('turn: linear-matrix collapses halfway through the 180° turn, polar-slerp does not', () => {
    const scene = load('turn.json');
    const e = createEngine(scene);
    const m = new Float64Array(16);
    e.evaluateWorld(m, e.indexOf('Linear matrix'), 24);
    expect(Math.abs(det3(m))).toBeLessThan(1e-9);
    e.evaluateWorld(m, e.indexOf('Polar slerp'), 24);
    expect(det3(m)).toBeCloseTo(3 * 0.35 * 0.6, 5);
  });

  it('spline: many unevenly spaced keys played with catmull-rom', () => {
    const scene = load('spline.json');
    const dart = scene.objects.find((o) => o.name === 'Dart')!;
    const frames = dart.timeline.frames();
    expect(frames.length).toBeGreaterThanOrEqual(12);
    expect(new Set(frames.slice(1).map((f, i) => f - frames[i])).size).toBeGreaterThan(3);
    expect(scene.timeline.interpolation).toBe('catmull-rom');
  });
});
