// glTF in (design.md 3.7): names, parents, node.matrix kept as written, the
// fps rule, keys as the union of channel times, STEP and LINEAR exact,
// 180° rotation segments split in the file's direction, CUBICSPLINE kept or
// resampled with its deviation noted, meshes per material, skins noted.
// Fixtures are built here with glTF-Transform.
import { describe, expect, it } from 'vitest';
import { channel, gltfFiles, gltfJson, glb, load, newDoc, triangle, worldAt } from './fixtures';

const S = Math.SQRT1_2;

function close(actual: number[], expected: number[], eps = 1e-6): void {
  expect(actual.length).toBe(expected.length);
  actual.forEach((x, i) => expect(Math.abs(x - expected[i]), `entry ${i}: ${x} vs ${expected[i]}`).toBeLessThan(eps));
}

describe('glTF import: nodes', () => {
  it('names nodes by their unique names, else node<i>, and keeps the hierarchy', async () => {
    const { doc, scene } = newDoc();
    const a = doc.createNode('Arm');
    const b = doc.createNode('Twin');
    const c = doc.createNode('Twin');
    const d = doc.createNode('');
    a.addChild(b);
    b.addChild(d);
    scene.addChild(a).addChild(c);
    const r = await load([{ name: 'rig.glb', bytes: await glb(doc) }]);
    expect(r.scene.objects.map((o) => [o.name, o.parent])).toEqual([['Arm', null], ['node1', 'Arm'], ['node2', null], ['node3', 'node1']]);
    expect(r.scene.name).toBe('rig');
    expect(r.notes).toEqual([]);
  });

  it('keeps a static node.matrix exactly as written, shear and mirror included', async () => {
    const { doc, scene } = newDoc();
    scene.addChild(doc.createNode('Sheared'));
    const { json, resources } = await gltfJson(doc);
    const m = [-1, 0, 0, 0, 0.5, 2, 0, 0, 0, 0, 1, 0, 3, 4, 5, 1];
    json.nodes[0].matrix = m;
    const r = await load(gltfFiles(json, resources));
    expect(Array.from(r.scene.objects[0].matrix)).toEqual(m);
    expect(worldAt(r.scene, 'Sheared', 10)).toEqual(m);
  });

  it('brings triangles, flat normals for a mesh without normals, and base colours', async () => {
    const { doc, buffer, scene } = newDoc();
    const mesh = triangle(doc, buffer);
    mesh.listPrimitives()[0].setMaterial(doc.createMaterial('Red').setBaseColorFactor([0.8, 0.1, 0.2, 1]).setRoughnessFactor(0.5));
    scene.addChild(doc.createNode('T').setMesh(mesh));
    const r = await load([{ name: 'm.glb', bytes: await glb(doc) }]);
    expect(r.scene.meshes).toEqual([{ name: 'tri', obj: 'v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n', primitive: null }]);
    expect(r.scene.materials).toEqual([{ name: 'Red', color: [0.8, 0.1, 0.2], shininess: 6 }]);
    expect(r.scene.objects[0]).toMatchObject({ mesh: 'tri', material: 'Red' });
  });

  it('puts the primitives of a second material on a child object', async () => {
    const { doc, buffer, scene } = newDoc();
    const mesh = triangle(doc, buffer, 'body');
    const pos = mesh.listPrimitives()[0].getAttribute('POSITION')!;
    mesh.listPrimitives()[0].setMaterial(doc.createMaterial('paint'));
    mesh.addPrimitive(doc.createPrimitive().setAttribute('POSITION', pos).setMaterial(doc.createMaterial('glass')));
    scene.addChild(doc.createNode('Truck').setMesh(mesh));
    const r = await load([{ name: 'm.glb', bytes: await glb(doc) }]);
    expect(r.scene.objects.map((o) => [o.name, o.parent, o.mesh, o.material])).toEqual([['Truck', null, 'body', 'paint'], ['Truck#1', 'Truck', 'body#1', 'glass']]);
  });

  it('turns a camera node into a camera at its world matrix', async () => {
    const { doc, scene } = newDoc();
    const cam = doc.createCamera('Eye').setType('perspective').setYFov(Math.PI / 3).setZNear(0.5).setZFar(50);
    const parent = doc.createNode('Rig').setTranslation([0, 2, 0]);
    parent.addChild(doc.createNode('CamNode').setCamera(cam).setTranslation([0, 0, 10]));
    scene.addChild(parent);
    const r = await load([{ name: 'c.glb', bytes: await glb(doc) }]);
    expect(r.scene.cameras).toHaveLength(1);
    const c = r.scene.cameras[0];
    expect([c.name, c.near, c.far]).toEqual(['Eye', 0.5, 50]);
    expect(c.fovY).toBeCloseTo(60, 5);
    expect(Array.from(c.matrix)).toEqual([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 2, 10, 1]);
  });

  it('notes a skin and leaves its joints as animated objects', async () => {
    const { doc, buffer, scene } = newDoc();
    const joint = doc.createNode('Bone');
    const skinned = doc.createNode('Skinned').setMesh(triangle(doc, buffer)).setSkin(doc.createSkin('skin').addJoint(joint));
    channel(doc, buffer, joint, 'translation', 'LINEAR', [0, 1], [0, 0, 0, 0, 1, 0]);
    scene.addChild(joint).addChild(skinned);
    const r = await load([{ name: 'skin.glb', bytes: await glb(doc) }]);
    expect(r.scene.objects.find((o) => o.name === 'Bone')?.timeline.frames()).toEqual([0, 24]);
    expect(r.notes.map((n) => [n.object, n.kind])).toEqual([['Skinned', 'skin'], [null, 'skin']]);
  });
});

describe('glTF import: animation', () => {
  it('LINEAR translation: keys at the channel times, polar-slerp, exact in between', async () => {
    const { doc, buffer, scene } = newDoc();
    const n = doc.createNode('Box');
    scene.addChild(n);
    channel(doc, buffer, n, 'translation', 'LINEAR', [0, 1, 2], [0, 0, 0, 2, 0, 0, 2, 4, 0]);
    const r = await load([{ name: 'a.glb', bytes: await glb(doc) }]);
    const o = r.scene.objects[0];
    expect(r.scene.timeline).toEqual({ fps: 24, start: 0, end: 48, interpolation: 'polar-slerp' });
    expect(o.timeline.frames()).toEqual([0, 24, 48]);
    expect(o.interpolation).toBeNull();
    close(worldAt(r.scene, 'Box', 6), [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.5, 0, 0, 1]);
    close(worldAt(r.scene, 'Box', 30), [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 2, 1, 0, 1]);
    expect(r.notes).toEqual([]);
  });

  it('STEP scale: step mode, the key held up to the next', async () => {
    const { doc, buffer, scene } = newDoc();
    const n = doc.createNode('Box');
    scene.addChild(n);
    channel(doc, buffer, n, 'scale', 'STEP', [0, 0.5], [1, 1, 1, 2, 3, 4]);
    const r = await load([{ name: 'a.glb', bytes: await glb(doc) }]);
    expect(r.scene.objects[0].interpolation).toBe('step');
    expect(r.scene.objects[0].timeline.frames()).toEqual([0, 12]);
    close(worldAt(r.scene, 'Box', 11.5), [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
    close(worldAt(r.scene, 'Box', 12), [2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 0, 0, 0, 1]);
  });

  it('keys are the union of the channels\' times; a channel that ended holds', async () => {
    const { doc, buffer, scene } = newDoc();
    const n = doc.createNode('Box');
    scene.addChild(n);
    channel(doc, buffer, n, 'translation', 'LINEAR', [0, 2], [0, 0, 0, 4, 0, 0]);
    channel(doc, buffer, n, 'scale', 'LINEAR', [0, 0.5], [1, 1, 1, 3, 1, 1]);
    const r = await load([{ name: 'a.glb', bytes: await glb(doc) }]);
    expect(r.scene.objects[0].timeline.frames()).toEqual([0, 12, 48]);
    close(worldAt(r.scene, 'Box', 6), [2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.5, 0, 0, 1]);
    close(worldAt(r.scene, 'Box', 24), [3, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 2, 0, 0, 1]);
  });

  it('a 180° LINEAR rotation is split at its middle frame and turns the way the file says', async () => {
    const { doc, buffer, scene } = newDoc();
    const n = doc.createNode('Spin');
    scene.addChild(n);
    channel(doc, buffer, n, 'rotation', 'LINEAR', [0, 1], [0, 0, 0, 1, 0, 1, 0, 0]);
    const r = await load([{ name: 'a.glb', bytes: await glb(doc) }]);
    expect(r.scene.objects[0].timeline.frames()).toEqual([0, 12, 24]);
    // +90° about y at frame 12: x -> -z.
    close(worldAt(r.scene, 'Spin', 12), [0, 0, -1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1]);
    close(worldAt(r.scene, 'Spin', 6), [S, 0, -S, 0, 0, 1, 0, 0, S, 0, S, 0, 0, 0, 0, 1]);
    expect(r.notes).toEqual([]);
  });

  it('chooses the smallest fitting fps, honours --fps, and resamples at 60 when none fits', async () => {
    const make = async (times: number[]) => {
      const { doc, buffer, scene } = newDoc();
      const n = doc.createNode('Box');
      scene.addChild(n);
      channel(doc, buffer, n, 'translation', 'LINEAR', times, times.flatMap((t) => [t, 0, 0]));
      return [{ name: 'a.glb', bytes: await glb(doc) }];
    };
    expect((await load(await make([0, 0.04, 0.2]))).scene.timeline.fps).toBe(25);
    expect((await load(await make([0, 1 / 30]))).scene.timeline.fps).toBe(30);
    const given = await load(await make([0, 1]), 10);
    expect([given.scene.timeline.fps, given.scene.objects[0].timeline.frames()]).toEqual([10, [0, 10]]);
    const odd = await load(await make([0, 0.0123, 0.5]));
    expect(odd.scene.timeline.fps).toBe(60);
    expect(odd.scene.objects[0].timeline.size).toBe(31);
    expect(odd.notes.map((n) => n.kind)).toEqual(['fps', 'resampled']);
  });

  it('CUBICSPLINE with Catmull-Rom tangents stays three keys in catmull-rom', async () => {
    const { doc, buffer, scene } = newDoc();
    const n = doc.createNode('Ball');
    scene.addChild(n);
    // Keys 0, 1, 2 s at x = 0, 2, 6; per-second tangents (Catmull-Rom, end rule): 1, 3, 2.
    channel(doc, buffer, n, 'translation', 'CUBICSPLINE', [0, 1, 2], [1, 0, 0, 0, 0, 0, 1, 0, 0, 3, 0, 0, 2, 0, 0, 3, 0, 0, 2, 0, 0, 6, 0, 0, 2, 0, 0]);
    const r = await load([{ name: 'a.glb', bytes: await glb(doc) }]);
    expect(r.scene.objects[0].interpolation).toBe('catmull-rom');
    expect(r.scene.objects[0].timeline.frames()).toEqual([0, 24, 48]);
    // Hermite at u = 0.5 of [0, 2] with tangents 1 and 3 (per second, segment 1 s): 1 + (1 - 3)/8 = 0.75.
    close(worldAt(r.scene, 'Ball', 12), [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.75, 0, 0, 1]);
    expect(r.notes).toEqual([]);
  });

  it('other CUBICSPLINE curves are keyed at every frame with the deviation noted', async () => {
    const { doc, buffer, scene } = newDoc();
    const n = doc.createNode('Ball');
    scene.addChild(n);
    channel(doc, buffer, n, 'translation', 'CUBICSPLINE', [0, 1], [0, 0, 0, 0, 0, 0, 24, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]);
    const r = await load([{ name: 'a.glb', bytes: await glb(doc) }]);
    expect(r.scene.objects[0].timeline.size).toBe(25);
    // On a frame the key holds the cubic's value: h10(½)·1 s·24 = 3.
    close(worldAt(r.scene, 'Ball', 12), [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 3, 0, 0, 1]);
    expect(r.notes).toHaveLength(1);
    expect(r.notes[0]).toMatchObject({ object: 'Ball', kind: 'resampled' });
    // Between frames the piecewise-linear keys miss the cubic by a little: largest near u = 0.1 and 0.9.
    expect(r.notes[0].maxError).toBeGreaterThan(0.01);
    expect(r.notes[0].maxError).toBeLessThan(0.2);
  });
});
