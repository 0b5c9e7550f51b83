// glTF out (design.md 3.7): the six example scenes validate with 0 errors,
// play back with every world matrix at every frame (scene -> .glb -> scene,
// float32 tolerance 1e-5) and keep the key count of every object whose keys
// glTF can carry; three.js's GLTFLoader and AnimationMixer, as an outside
// reader, see the same world matrices, shear and mirrors included; a glTF
// built here round-trips (glTF -> scene -> .glb) valid and playing the same.
import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { AnimationMixer, LoopOnce, type Object3D, PropertyBinding } from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { describe, expect, it } from 'vitest';
import { exportGlb } from '../../src/io';
import { type Scene, createEngine, parseScene } from '../../src/scene';
import { channel, glb, load, newDoc, range, triangle, validate, worldDifference } from './fixtures';

const dir = join(import.meta.dirname, '../../public/scenes');
const examples = readdirSync(dir).filter((f) => f.endsWith('.json') && f !== 'index.json').sort();

function example(file: string): Scene {
  const r = parseScene(readFileSync(join(dir, file), 'utf8'), file);
  if (!r.ok) throw new Error(file);
  return r.scene;
}

/** Objects whose keys stay keys in the export (the others are noted and keyed at every frame). */
const KEPT: Record<string, string[]> = {
  'mirror.json': ['Floor', 'Reference', 'Mirrored turn'],
  'robot.json': ['Floor', 'Hips', 'Body', 'Left leg', 'Right leg', 'Left arm', 'Right arm'],
  'shear.json': ['Floor', 'Tower top'],
  'solar.json': ['Sun', 'Earth orbit', 'Earth', 'Moon orbit', 'Moon', 'Mars orbit', 'Mars'],
  'spline.json': ['Floor', 'Dart (polar-slerp)', 'Key markers'],
  'turn.json': ['Floor', 'Step'],
};

describe('glTF export of the example scenes', () => {
  it('covers all six examples', () => {
    expect(examples).toEqual(Object.keys(KEPT));
  });
  for (const file of examples) {
    it(`${file}: validates, plays back the same, keeps carryable keys`, async () => {
      const scene = example(file);
      const out = await exportGlb(scene);
      const report = await validate(out.bytes);
      expect(report.issues.numErrors, JSON.stringify(report.issues.messages.slice(0, 3))).toBe(0);
      const back = (await load([{ name: 'x.glb', bytes: out.bytes }], scene.timeline.fps)).scene;
      const names = scene.objects.map((o) => o.name);
      expect(worldDifference(scene, back, names, range(scene.timeline.start, scene.timeline.end))).toBeLessThan(1e-5);
      const noted = new Set(out.notes.filter((n) => n.kind === 'keyed-every-frame').map((n) => n.object));
      const kept = names.filter((n) => !noted.has(n));
      expect(kept).toEqual(KEPT[file].filter((n) => n !== 'Key markers').concat(file === 'spline.json' ? names.filter((n) => n.startsWith('Key')) : []).sort((a, b) => names.indexOf(a) - names.indexOf(b)));
      for (const name of kept) {
        const a = scene.objects.find((o) => o.name === name)!;
        const b = back.objects.find((o) => o.name === name)!;
        expect(b.timeline.frames(), name).toEqual(a.timeline.frames());
      }
      for (const n of out.notes.filter((x) => x.kind === 'keyed-every-frame')) expect(n.maxError).toBeGreaterThanOrEqual(0);
    });
  }

  it('turn.json: step keys become STEP, the 180° polar turn and the squad rotations are noted', async () => {
    const out = await exportGlb(example('turn.json'));
    const kinds = out.notes.filter((n) => n.kind === 'keyed-every-frame').map((n) => [n.object, n.message.split(':')[0]]);
    expect(kinds).toEqual([
      ['Linear matrix', 'linear-matrix interpolation is not a glTF interpolation'],
      ['Polar slerp', 'a 180° turn between two keys has no direction in glTF'],
      ['Catmull-Rom', 'squad rotations (catmull-rom) are not a glTF interpolation'],
    ]);
    const back = (await load([{ name: 'x.glb', bytes: out.bytes }])).scene;
    expect(back.objects.find((o) => o.name === 'Step')?.interpolation).toBe('step');
  });
});

describe('shear and mirrors', () => {
  it('a static shear is two nested nodes whose inner one has the object\'s world matrix', async () => {
    const scene = example('turn.json');
    const m = Float64Array.of(1, 0, 0, 0, 0.75, 1, 0, 0, 0, 0, -1, 0, 2, 0, 0, 1);
    scene.objects[0].matrix = m;
    scene.objects[0].timeline.set(0, m);
    const out = await exportGlb(scene);
    expect((await validate(out.bytes)).issues.numErrors).toBe(0);
    const back = (await load([{ name: 'x.glb', bytes: out.bytes }])).scene;
    expect(back.objects.find((o) => o.name === 'Floor')?.parent).toBe('Floor#trs');
    expect(worldDifference(scene, back, ['Floor'], [0])).toBeLessThan(1e-6);
  });
});

/** World matrices of named nodes at `seconds`, as three.js plays the file. */
async function threeWorlds(bytes: Uint8Array, names: string[], seconds: number[]): Promise<Map<string, number[][]>> {
  const ab = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer;
  const gltf = await new GLTFLoader().parseAsync(ab, '');
  const mixer = new AnimationMixer(gltf.scene);
  // Played once and clamped: looping would wrap the clip's last instant back to its first.
  for (const clip of gltf.animations) {
    const action = mixer.clipAction(clip).setLoop(LoopOnce, 1);
    action.clampWhenFinished = true;
    action.play();
  }
  const byName = new Map<string, Object3D>();
  gltf.scene.traverse((o) => byName.set(o.name, o));
  const out = new Map<string, number[][]>(names.map((n) => [n, []]));
  for (const t of seconds) {
    mixer.setTime(t);
    gltf.scene.updateMatrixWorld(true);
    for (const n of names) {
      const o = byName.get(PropertyBinding.sanitizeNodeName(n));
      if (!o) throw new Error(`three.js has no node ${n}`);
      out.get(n)!.push(o.matrixWorld.elements.slice());
    }
  }
  return out;
}

describe('three.js as the outside reader', () => {
  for (const file of ['shear.json', 'mirror.json', 'robot.json']) {
    it(`${file}: GLTFLoader + AnimationMixer give Inbetween's world matrices at every frame`, async () => {
      const scene = example(file);
      const out = await exportGlb(scene);
      const names = scene.objects.map((o) => o.name);
      const frames = range(scene.timeline.start, scene.timeline.end);
      const worlds = await threeWorlds(out.bytes, names, frames.map((f) => (f - scene.timeline.start) / scene.timeline.fps));
      const engine = createEngine(scene);
      const w = new Float64Array(16);
      let worst = 0;
      for (const name of names) {
        frames.forEach((f, k) => {
          engine.evaluateWorld(w, engine.indexOf(name), f);
          const m = worlds.get(name)![k];
          const size = Math.max(1, ...Array.from(w, Math.abs));
          for (let i = 0; i < 16; i++) worst = Math.max(worst, Math.abs(m[i] - w[i]) / size);
        });
      }
      expect(worst).toBeLessThan(1e-5);
    });
  }
});

describe('glTF -> scene -> .glb', () => {
  it('validates and plays the same as the source file', async () => {
    const { doc, buffer, scene } = newDoc();
    const parent = doc.createNode('Base').setMesh(triangle(doc, buffer)).setScale([-1, 1, 1]);
    const child = doc.createNode('Arm').setMesh(triangle(doc, buffer, 'arm')).setTranslation([0, 1, 0]);
    parent.addChild(child);
    scene.addChild(parent);
    channel(doc, buffer, parent, 'rotation', 'LINEAR', [0, 1, 2], [0, 0, 0, 1, 0, 0, Math.SQRT1_2, Math.SQRT1_2, 0, 0, 1, 0]);
    channel(doc, buffer, child, 'scale', 'STEP', [0, 0.5], [1, 1, 1, 2, 2, 2]);
    const source = await glb(doc);
    const first = (await load([{ name: 'src.glb', bytes: source }])).scene;
    const out = await exportGlb(first);
    expect((await validate(out.bytes)).issues.numErrors).toBe(0);
    expect(out.notes).toEqual([]);
    const seconds = range(0, 2, 1 / 96);
    const a = await threeWorlds(source, ['Base', 'Arm'], seconds);
    const b = await threeWorlds(out.bytes, ['Base', 'Arm'], seconds);
    let worst = 0;
    for (const n of ['Base', 'Arm']) a.get(n)!.forEach((m, k) => m.forEach((x, i) => (worst = Math.max(worst, Math.abs(x - b.get(n)![k][i])))));
    expect(worst).toBeLessThan(1e-6);
  });
});
