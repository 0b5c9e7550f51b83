// The example scenes: the committed files are exactly what the builders
// write, each loads, bakes, and shows what it was built to show.
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { exampleFiles } from '../../src/cli/examples';
import { EXAMPLES } from '../../src/cli/scenes';
import { main } from '../../src/cli/bake';
import { type Scene, createEngine, parseScene, serializeScene } from '../../src/scene';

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
