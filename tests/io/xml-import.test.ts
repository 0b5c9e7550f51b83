// Course framework XML in (design.md 3.7), on hand-written files: placement
// rules (matrix replaces, translation/rotation/scale apply after it in
// document order, rotation in degrees X then Y then Z), framework primitives
// drawn at 2 units by a scaled child, OBJ meshes by path or file name,
// cameras and lights at world matrices, the framework's timeline.
import { describe, expect, it } from 'vitest';
import type { InputFile } from '../../src/io';
import { load, worldAt } from './fixtures';

const text = (s: string) => new TextEncoder().encode(s);
const xml = (body: string): InputFile => ({ name: 'scenes/Test.xml', bytes: text(`\uFEFF<?xml version="1.0" encoding="UTF-8"?>\n<scene>${body}</scene>`) });

function close(actual: ArrayLike<number>, expected: number[]): void {
  Array.from(actual).forEach((x, i) => expect(Math.abs(x - expected[i]), `entry ${i}`).toBeLessThan(1e-12));
}

describe('course framework XML import', () => {
  it('applies translation, rotation and scale after what came before, in document order', async () => {
    const a = await load([xml('<object><name>A</name><data><scale>2 2 2</scale><translation>1 0 0</translation></data></object><object><name>B</name><data><translation>1 0 0</translation><scale>2 2 2</scale></data></object>')]);
    close(a.scene.objects[0].matrix, [2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 1, 0, 0, 1]);
    close(a.scene.objects[1].matrix, [2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 2, 0, 0, 1]);
  });

  it('rotates in degrees, X first, then Y, then Z; <matrix> replaces', async () => {
    const r = await load([xml('<object><name>R</name><data><translation>5 5 5</translation><matrix>1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1</matrix><rotation>90 90 0</rotation></data></object>')]);
    // Rx(90) sends +y to +z, then Ry(90) sends +z to +x: M = Ry·Rx, columns x -> -z, y -> x, z -> -y.
    close(r.scene.objects[0].matrix, [0, 0, -1, 0, 1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 0, 1]);
  });

  it('draws framework primitives 2 units across through a scaled child, keeping children and keys', async () => {
    const r = await load([xml('<object><name>Torso</name><data><mesh>Cylinder</mesh><material>Generic</material><translation>0 3 0</translation></data></object><object><name>Head</name><data><parent>Torso</parent><translation>0 2 0</translation></data></object>')]);
    expect(r.scene.objects.map((o) => [o.name, o.parent, o.mesh, o.material])).toEqual([
      ['Torso', null, null, null], ['Torso#mesh', 'Torso', 'Cylinder', 'Generic'], ['Head', 'Torso', null, null],
    ]);
    close(r.scene.objects[1].matrix, [2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1]);
    expect(worldAt(r.scene, 'Head', 0)).toEqual([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 5, 0, 1]);
    expect(r.scene.timeline).toEqual({ fps: 24, start: 0, end: 100, interpolation: 'polar-slerp' });
    expect(r.scene.objects.map((o) => o.timeline.frames())).toEqual([[0], [0], [0]]);
    expect(r.scene.materials).toEqual([{ name: 'Generic', color: [211 / 255, 211 / 255, 211 / 255], shininess: 50 }]);
  });

  it('reads OBJ meshes, colours and shininess; OBJ objects are not rescaled', async () => {
    const obj = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n';
    const r = await load([
      xml('<mesh><name>Tri.obj</name><data><file>data/meshes/tri.obj</file></data></mesh><material><name>Red</name><data><type>Phong</type><diffuse><color>255 0 51 255</color></diffuse><shininess>20</shininess></data></material><object><name>T</name><data><mesh>Tri.obj</mesh><material>Red</material></data></object>'),
      { name: 'data/meshes/tri.obj', bytes: text(obj) },
    ]);
    expect(r.scene.meshes).toEqual([{ name: 'Tri.obj', obj, primitive: null }]);
    expect(r.scene.objects.map((o) => [o.name, o.mesh, o.material])).toEqual([['T', 'Tri.obj', 'Red']]);
    expect(r.scene.materials).toEqual([{ name: 'Red', color: [1, 0, 0.2], shininess: 20 }]);
    expect(r.notes).toEqual([]);
  });

  it('takes names verbatim: a padded material name hides the object, as in the framework', async () => {
    const r = await load([xml('<object><name>O</name><data><mesh>Cube</mesh><material> Generic </material></data></object>')]);
    expect(r.scene.objects.map((o) => [o.name, o.mesh])).toEqual([['O', null]]);
    expect(r.notes).toEqual([{ object: 'O', kind: 'unresolved', message: 'the material " Generic " does not exist: the framework does not draw this object' }]);
  });

  it('puts cameras and lights at their world matrices', async () => {
    const r = await load([xml('<object><name>Rig</name><data><translation>0 1 0</translation></data></object><object><name>Cam</name><data type="cs4620.common.SceneCamera"><parent>Rig</parent><zPlanes>0.02 100</zPlanes><perspective>0.04 0.04</perspective><translation>0 0 10</translation></data></object><object><name>Lamp</name><data type="SceneLight"><parent>Rig</parent><translation>3 0 0</translation><intensity>2 1 0</intensity></data></object><object><name>Amb</name><data type="common.SceneLight"><isAmbient>TRUE</isAmbient></data></object>')]);
    expect(r.scene.cameras).toHaveLength(1);
    expect(Array.from(r.scene.cameras[0].matrix)).toEqual([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 1, 10, 1]);
    expect(r.scene.cameras[0].fovY).toBeCloseTo(90, 12);
    expect([r.scene.cameras[0].near, r.scene.cameras[0].far]).toEqual([0.02, 100]);
    expect(r.scene.lights).toEqual([{ name: 'Lamp', position: [3, 1, 0], color: [1, 0.5, 0], intensity: 2 }]);
    expect(r.scene.objects.map((o) => o.name)).toEqual(['Rig']);
    expect(r.notes.map((n) => [n.object, n.kind])).toEqual([['Amb', 'ambient-light']]);
  });

  it('keeps an object whose parent is missing at the root, undrawn, with a note', async () => {
    const r = await load([xml('<object><name>Lost</name><data><parent>Nobody</parent><mesh>Sphere</mesh></data></object>')]);
    expect(r.scene.objects.map((o) => [o.name, o.parent, o.mesh])).toEqual([['Lost', null, null]]);
    expect(r.notes.map((n) => n.kind)).toEqual(['parent']);
  });
});
