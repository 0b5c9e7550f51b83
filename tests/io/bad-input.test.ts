// Bad input (design.md 3.7): every broken file gives a clear
// `FILE: path: problem` line (or a note when the scene can still load), never
// a crash and never a half-loaded scene. Fixtures are made here.
import { describe, expect, it } from 'vitest';
import { type InputFile, importFiles } from '../../src/io';
import { channel, gltfFiles, gltfJson, glb, newDoc, parseXml, triangle } from './fixtures';

async function errors(files: InputFile[]): Promise<string[]> {
  const r = await importFiles(files, { parseXml });
  expect(r.ok, 'the import should fail').toBe(false);
  expect('scene' in r).toBe(false);
  return r.ok ? [] : r.errors;
}

async function animated(): Promise<{ json: Record<string, any>; resources: Record<string, Uint8Array> }> {
  const { doc, buffer, scene } = newDoc();
  const n = doc.createNode('Box').setMesh(triangle(doc, buffer));
  scene.addChild(n);
  channel(doc, buffer, n, 'translation', 'LINEAR', [0, 1], [0, 0, 0, 1, 0, 0]);
  return gltfJson(doc);
}

async function animatedGlb(): Promise<Uint8Array> {
  const { doc, buffer, scene } = newDoc();
  const n = doc.createNode('Box').setMesh(triangle(doc, buffer));
  scene.addChild(n);
  channel(doc, buffer, n, 'translation', 'LINEAR', [0, 1], [0, 0, 0, 1, 0, 0]);
  return glb(doc);
}

const text = (s: string) => new TextEncoder().encode(s);
const xml = (body: string, name = 'scene.xml'): InputFile => ({ name, bytes: text(`<?xml version="1.0"?>\n<scene>${body}</scene>`) });

describe('bad GLB files', () => {
  it('wrong magic', async () => {
    const bytes = await animatedGlb();
    bytes.set(text('gLTF'), 0);
    expect(await errors([{ name: 'a.glb', bytes }])).toEqual(['a.glb: (root): not a GLB file: it starts with "gLTF", expected "glTF"']);
  });
  it('a text file named .glb', async () => {
    expect(await errors([{ name: 'a.glb', bytes: text('{"asset": {"version": "2.0"}}') }])).toEqual(['a.glb: (root): not a GLB file: it starts with "{"as", expected "glTF"']);
  });
  it('shorter than the header', async () => {
    expect(await errors([{ name: 'a.glb', bytes: text('glTF') }])).toEqual(['a.glb: (root): truncated GLB: 4 bytes, shorter than the 12-byte header']);
  });
  it('truncated', async () => {
    const bytes = await animatedGlb();
    const cut = bytes.slice(0, bytes.length - 10);
    expect(await errors([{ name: 'a.glb', bytes: cut }])).toEqual([`a.glb: (root): truncated GLB: the header says ${bytes.length} bytes, the file has ${cut.length}`]);
  });
  it('version 1', async () => {
    const bytes = await animatedGlb();
    new DataView(bytes.buffer).setUint32(4, 1, true);
    expect(await errors([{ name: 'a.glb', bytes }])).toEqual(['a.glb: (root): GLB version 1, expected 2']);
  });
  it('a JSON chunk longer than the file says', async () => {
    const bytes = await animatedGlb();
    new DataView(bytes.buffer).setUint32(12, bytes.length, true);
    expect(await errors([{ name: 'a.glb', bytes }])).toEqual([`a.glb: (root): truncated GLB: the JSON chunk needs ${bytes.length} bytes, ${bytes.length - 20} remain`]);
  });
});

describe('bad glTF JSON', () => {
  it('missing .bin', async () => {
    const { json } = await animated();
    expect(await errors(gltfFiles(json, {}))).toEqual(['model.gltf: buffers[0].uri: the file "model.bin" is missing (open or drop it together with model.gltf)']);
  });
  it('not JSON', async () => {
    const e = await errors([{ name: 'model.gltf', bytes: text('{"asset": ') }]);
    expect(e).toHaveLength(1);
    expect(e[0]).toMatch(/^model\.gltf: \(root\): not valid JSON: /);
  });
  it('no asset.version', async () => {
    expect(await errors([{ name: 'm.gltf', bytes: text('{"nodes": []}') }])).toEqual(['m.gltf: asset.version: missing (is this a glTF 2.0 file?)']);
  });
  it('glTF 1.0', async () => {
    expect(await errors([{ name: 'm.gltf', bytes: text('{"asset": {"version": "1.0"}}') }])).toEqual(['m.gltf: asset.version: glTF 1.0 is not supported, only 2.x']);
  });
  it('an accessor out of range', async () => {
    const { json, resources } = await animated();
    json.accessors[0].count = 1000;
    const view = json.bufferViews[json.accessors[0].bufferView];
    expect(await errors(gltfFiles(json, resources))).toEqual([`model.gltf: accessors[0]: 1000 elements of VEC3 need 12000 bytes of bufferView ${json.accessors[0].bufferView}, which has ${view.byteLength}`]);
  });
  it('an accessor naming a missing bufferView', async () => {
    const { json, resources } = await animated();
    json.accessors[1].bufferView = 99;
    expect(await errors(gltfFiles(json, resources))).toEqual([`model.gltf: accessors[1].bufferView: no bufferView 99 (the file has ${json.bufferViews.length})`]);
  });
  it('a bufferView outside its buffer', async () => {
    const { json, resources } = await animated();
    json.bufferViews[0].byteOffset = 1_000_000;
    const size = json.buffers[0].byteLength;
    expect(await errors(gltfFiles(json, resources))).toEqual([`model.gltf: bufferViews[0]: bytes 1000000 to ${1_000_000 + json.bufferViews[0].byteLength} are outside buffer 0 (${size} bytes)`]);
  });
  it('a .bin shorter than its byteLength', async () => {
    const { json, resources } = await animated();
    const bin = resources['model.bin'];
    expect(await errors(gltfFiles(json, { 'model.bin': bin.slice(0, 8) }))).toEqual([`model.gltf: buffers[0]: byteLength is ${bin.length} but the data has only 8 bytes`]);
  });
  it('NaN in an accessor', async () => {
    const { json, resources } = await animated();
    const bin = resources['model.bin'].slice();
    const acc = json.accessors[0];
    const offset = (json.bufferViews[acc.bufferView].byteOffset ?? 0) + (acc.byteOffset ?? 0);
    new DataView(bin.buffer).setFloat32(offset + 4, NaN, true);
    expect(await errors(gltfFiles(json, { 'model.bin': bin }))).toEqual(['model.gltf: accessors[0]: element 0 holds NaN (accessor values must be finite numbers)']);
  });
  it('Infinity in an animation output', async () => {
    const { json, resources } = await animated();
    const bin = resources['model.bin'].slice();
    const out = json.animations[0].samplers[0].output;
    const acc = json.accessors[out];
    const offset = (json.bufferViews[acc.bufferView].byteOffset ?? 0) + (acc.byteOffset ?? 0);
    new DataView(bin.buffer).setFloat32(offset + 12, Infinity, true);
    expect(await errors(gltfFiles(json, { 'model.bin': bin }))).toEqual([`model.gltf: accessors[${out}]: element 1 holds Infinity (accessor values must be finite numbers)`]);
  });
  it('a node cycle', async () => {
    const json = { asset: { version: '2.0' }, nodes: [{ children: [1] }, { children: [2] }, { children: [0] }] };
    expect(await errors(gltfFiles(json, {}))).toEqual(['model.gltf: nodes[0]: node 0 is its own ancestor (a cycle in nodes[].children)']);
  });
  it('a node that is its own child', async () => {
    const json = { asset: { version: '2.0' }, nodes: [{ children: [0] }] };
    expect(await errors(gltfFiles(json, {}))).toEqual(['model.gltf: nodes[0].children[0]: node 0 is its own child (a cycle)']);
  });
  it('a node with two parents', async () => {
    const json = { asset: { version: '2.0' }, nodes: [{ children: [2] }, { children: [2] }, {}] };
    expect(await errors(gltfFiles(json, {}))).toEqual(['model.gltf: nodes[1].children[0]: node 2 already has parent 0 (a node has at most one parent)']);
  });
  it('a child index out of range', async () => {
    const json = { asset: { version: '2.0' }, nodes: [{ children: [5] }] };
    expect(await errors(gltfFiles(json, {}))).toEqual(['model.gltf: nodes[0].children[0]: no node 5 (the file has 1)']);
  });
  it('key times that do not increase', async () => {
    const { doc, buffer, scene } = newDoc();
    const n = doc.createNode('Box');
    scene.addChild(n);
    channel(doc, buffer, n, 'translation', 'LINEAR', [0, 1, 1], [0, 0, 0, 1, 0, 0, 2, 0, 0]);
    expect(await errors([{ name: 'a.glb', bytes: await glb(doc) }])).toEqual(['a.glb: animations[0].samplers[0].input: key times must increase: element 2 is 1 after 1']);
  });
  it('a sampler output with the wrong count', async () => {
    const { doc, buffer, scene } = newDoc();
    const n = doc.createNode('Box');
    scene.addChild(n);
    channel(doc, buffer, n, 'translation', 'CUBICSPLINE', [0, 1], [0, 0, 0, 1, 0, 0]);
    expect(await errors([{ name: 'a.glb', bytes: await glb(doc) }])).toEqual(['a.glb: animations[0].samplers[0].output: 6 elements for 2 key times (CUBICSPLINE), got 2']);
  });
  it('no scene file among the files', async () => {
    expect(await errors([{ name: 'notes.txt', bytes: text('hi') }])).toEqual(['notes.txt: (root): not a scene file (expected .json, .gltf, .glb or .xml)']);
  });
  it('a missing image is a note, and the scene loads', async () => {
    const { doc, buffer, scene } = newDoc();
    const tex = doc.createTexture('t').setImage(new Uint8Array([1, 2, 3])).setMimeType('image/png').setURI('pic.png');
    const mesh = triangle(doc, buffer);
    mesh.listPrimitives()[0].setMaterial(doc.createMaterial('m').setBaseColorTexture(tex));
    scene.addChild(doc.createNode('T').setMesh(mesh));
    const { json, resources } = await gltfJson(doc);
    delete resources['pic.png'];
    const r = await importFiles(gltfFiles(json, resources), {});
    expect(r.ok).toBe(true);
    if (r.ok) expect(r.notes.map((n) => n.kind)).toEqual(['missing-image', 'texture']);
  });
});

describe('bad XML files', () => {
  it('malformed XML', async () => {
    const e = await errors([{ name: 'bad.xml', bytes: text('<scene><object></scene>') }]);
    expect(e).toHaveLength(1);
    expect(e[0]).toMatch(/^bad\.xml: \(root\): malformed XML: /);
  });
  it('an unknown element in the scene', async () => {
    expect(await errors([xml('<teapot/>')])).toEqual(['scene.xml: scene.teapot[0]: unknown element <teapot> (the framework fails to load such a file)']);
  });
  it('an unknown element in an object', async () => {
    expect(await errors([xml('<object><name>A</name><data><colour>1</colour></data></object>')])).toEqual(['scene.xml: scene.object[0].data[0].colour[0]: unknown element <colour> (the framework fails to load such a file)']);
  });
  it('a matrix of 15 numbers', async () => {
    expect(await errors([xml('<object><name>A</name><data><matrix>1 0 0 0 0 1 0 0 0 0 1 0 0 0 0</matrix></data></object>')])).toEqual(['scene.xml: scene.object[0].data[0].matrix[0]: expected 16 numbers, got 15']);
  });
  it('a word where a number belongs', async () => {
    expect(await errors([xml('<object><name>A</name><data><translation>1 two 3</translation></data></object>')])).toEqual(['scene.xml: scene.object[0].data[0].translation[0]: "two" is not a number']);
  });
  it('an unknown object type', async () => {
    expect(await errors([xml('<object><name>A</name><data type="SceneSpeaker"></data></object>')])).toEqual(['scene.xml: scene.object[0].data[0]: unknown object type "SceneSpeaker"']);
  });
  it('an object without a name', async () => {
    expect(await errors([xml('<object><data/></object>')])).toEqual(['scene.xml: scene.object[0]: a <object> needs a <name>']);
  });
  it('a cycle of parents', async () => {
    expect(await errors([xml('<object><name>A</name><data><parent>B</parent></data></object><object><name>B</name><data><parent>A</parent></data></object>')])).toEqual(['scene.xml: scene.object[0]: "A" is its own ancestor (a cycle of <parent>s)']);
  });
  it('a missing OBJ file is a note; the object is not drawn, the rest loads', async () => {
    const r = await importFiles([xml('<mesh><name>Head</name><data><file>data/meshes/head.obj</file></data></mesh><object><name>H</name><data><mesh>Head</mesh></data></object>')], { parseXml });
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.scene.objects.map((o) => [o.name, o.mesh])).toEqual([['H', null]]);
    expect(r.notes.map((n) => [n.object, n.kind])).toEqual([['Head', 'missing-file'], ['H', 'unresolved']]);
  });
  it('a broken OBJ file is a note', async () => {
    const r = await importFiles([xml('<mesh><name>Head</name><data><file>data/meshes/head.obj</file></data></mesh>'), { name: 'head.obj', bytes: text('v 1 2\n') }], { parseXml });
    expect(r.ok).toBe(true);
    if (r.ok) expect(r.notes).toEqual([{ object: 'Head', kind: 'bad-obj', message: '"data/meshes/head.obj": line 1: "v" needs 3 to 7 numbers, got 2: objects using this mesh are not drawn' }]);
  });
});
