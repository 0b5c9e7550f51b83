import { describe, expect, it } from 'vitest';
import type { Mode } from '../../../src/anim';
import { robot } from '../../../src/cli/scenes/robot';
import { shear } from '../../../src/cli/scenes/studies';
import { emptyBox, unionTransformedBox } from '../../../src/render/framing';
import type { Pane } from '../../../src/render/frame';
import { createEngine, parseScene, type Scene } from '../../../src/scene';
import { CameraRig } from '../../../src/ui/viewport/camerarig';
import { DrawList } from '../../../src/ui/viewport/drawlist';
import { animatedObjects, frameBox, meshBox, sampleFrames, subjectBox, subtree } from '../../../src/ui/viewport/framing';
import { buildMeshes } from '../../../src/ui/viewport/meshes';
import { COMPARE_MODES } from '../../../src/ui/viz/viz';

const T = (x: number, y = 0, z = 0) => [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, y, z, 1];

function small() {
  const r = parseScene(JSON.stringify({
    format: 'inbetween-scene', version: 1, name: 'F',
    timeline: { fps: 24, start: 0, end: 10, interpolation: 'linear-matrix' },
    objects: [
      { name: 'Floor', parent: null, mesh: 'Plane', matrix: [20, 0, 0, 0, 0, 1, 0, 0, 0, 0, 20, 0, 0, 0, 0, 1] },
      { name: 'Pivot', parent: null, mesh: null, matrix: T(0), keyframes: [{ frame: 0, matrix: T(0) }, { frame: 10, matrix: T(10) }] },
      { name: 'Ball', parent: 'Pivot', mesh: 'Sphere', matrix: T(1, 2, 0) },
      { name: 'Empty', parent: null, mesh: null, matrix: T(3, 4, 5) },
    ],
    cameras: [{ name: 'C', matrix: T(0, 0, 30), fovY: 45, near: 0.1, far: 100 }],
  }), 'f.json');
  if (!r.ok) throw new Error('scene');
  const engine = createEngine(r.scene);
  engine.update();
  return { scene: r.scene, engine, meshes: buildMeshes(r.scene) };
}

describe('what gets framed', () => {
  it('a subtree, the moving objects, the sampled frames', () => {
    const { engine } = small();
    expect(subtree(engine, 1)).toEqual([1, 2]);
    expect(subtree(engine, 0)).toEqual([0]);
    expect(animatedObjects(engine)).toEqual([1, 2]);
    expect(sampleFrames(0, 10)).toEqual([0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]);
    expect(sampleFrames(0, 1000, 5)).toEqual([0, 250, 500, 750, 1000]);
    expect(sampleFrames(3, 3)).toEqual([3]);
  });

  it('the box swept over the animation: mesh boxes under world matrices, once per mesh', () => {
    const { engine, scene, meshes } = small();
    const box = subjectBox(engine, scene, meshes, [1, 2]);
    [0.5, 1.5, -0.5, 11.5, 2.5, 0.5].forEach((v, i) => expect(box[i]).toBeCloseTo(v, 6));
    expect(meshBox(meshes.get('Sphere')!)).toBe(meshBox(meshes.get('Sphere')!));
    const floor = subjectBox(engine, scene, meshes, [0]);
    [-10, 0, -10, 10, 0, 10].forEach((v, i) => expect(floor[i]).toBeCloseTo(v, 6));
    // no mesh anywhere in the set: the origins
    expect(Array.from(subjectBox(engine, scene, meshes, [3]))).toEqual([3, 4, 5, 3, 4, 5]);
    expect(Array.from(subjectBox(engine, scene, meshes, []))).toEqual([Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity]);
  });

  it('a live pose counts too', () => {
    const { engine, scene, meshes } = small();
    engine.setPose(1, Float64Array.from(T(0, 50, 0)));
    engine.update();
    expect(subjectBox(engine, scene, meshes, [2])[4]).toBeCloseTo(52.5, 6);
  });

  it('frame selected: the rig looks at the box centre from the fit distance, same direction', () => {
    const { engine, scene, meshes } = small();
    const rig = new CameraRig();
    rig.setCameras(scene.cameras.map((c) => ({ ...c })));
    expect(frameBox(rig, subjectBox(engine, scene, meshes, [1, 2]), 1)).toBe(true);
    const m = rig.cameraMatrix(new Float64Array(16));
    // box centre (6, 2, 0), half diagonal sqrt(11² + 1² + 1²) / 2; fov 45, square: d = r / sin(22.5°)
    const r = Math.sqrt(123) / 2, d = r / Math.sin(Math.PI / 8);
    [1, 0, 0, 0, 1, 0, 0, 0, 1].forEach((v, i) => expect(m[4 * Math.floor(i / 3) + (i % 3)]).toBeCloseTo(v, 9));
    [6, 2, d].forEach((v, i) => expect(m[12 + i]).toBeCloseTo(v, 9));
    expect(frameBox(rig, emptyBox(), 1)).toBe(false);
  });
});

/** Largest |NDC| of the world boxes of `nodes` at every frame in the pane's own mode, projected through the pane's view and projection. */
function extentInPane(pane: Pane, scene: Scene, nodes: readonly number[], mode: Mode): number {
  const engine = createEngine(scene);
  const meshes = buildMeshes(scene);
  const local = new Float64Array(16 * engine.size), world = new Float64Array(16 * engine.size);
  let worst = 0;
  for (let f = engine.start; f <= engine.end; f++) {
    engine.evaluateAll(f, local, world, mode);
    for (const i of nodes) {
      const mesh = scene.objects[i].mesh;
      if (mesh === null) continue;
      const b = unionTransformedBox(emptyBox(), meshBox(meshes.get(mesh)!), world, 16 * i);
      for (let c = 0; c < 8; c++) {
        const p = [b[c & 1 ? 3 : 0], b[c & 2 ? 4 : 1], b[c & 4 ? 5 : 2]];
        const v = [0, 1, 2, 3].map((k) => pane.view[k] * p[0] + pane.view[4 + k] * p[1] + pane.view[8 + k] * p[2] + pane.view[12 + k]);
        const clip = [0, 1, 3].map((k) => pane.proj[k] * v[0] + pane.proj[4 + k] * v[1] + pane.proj[8 + k] * v[2] + pane.proj[12 + k] * v[3]);
        if (!(clip[2] > 0)) return Infinity; // behind the camera
        worst = Math.max(worst, Math.abs(clip[0] / clip[2]), Math.abs(clip[1] / clip[2]));
      }
    }
  }
  return worst;
}

describe('compare panes frame the selection for their own aspect', () => {
  for (const [build, name] of [[robot, 'Left arm'], [robot, 'Hips'], [shear, 'Shear box'], [shear, 'Stretch ball'], [shear, null]] as const) {
    it(`${build.name}: ${name ?? 'nothing selected (the moving objects)'} lies inside every pane over the whole animation`, () => {
      const scene = build();
      const engine = createEngine(scene);
      engine.update();
      const meshes = buildMeshes(scene);
      const rig = new CameraRig();
      rig.setCameras(scene.cameras.map((c) => ({ ...c })));
      const draw = new DrawList();
      draw.setScene(scene, engine);
      draw.layout(COMPARE_MODES);
      const nodes = name === null ? animatedObjects(engine) : subtree(engine, engine.indexOf(name));
      const width = 1280 - 2 * 230, height = 800 - 90;
      const panes = () => draw.build(width, height, 1, true, rig.matricesFn, null, [], -1).panes;
      // the scene camera, at a third of the width, cuts the subject off
      const before = panes().map((p, k) => extentInPane(p, scene, nodes, COMPARE_MODES[k]));
      expect(Math.max(...before)).toBeGreaterThan(1);
      frameBox(rig, subjectBox(engine, scene, meshes, nodes, COMPARE_MODES), width / 3 / height);
      const after = panes().map((p, k) => extentInPane(p, scene, nodes, COMPARE_MODES[k]));
      for (const e of after) expect(e).toBeLessThanOrEqual(1);
      expect(Math.max(...after)).toBeGreaterThan(0.4); // and it is not lost in the distance
    });
  }
});
