// glTF 2.0 -> Inbetween scene (design.md 3.7): one object per node, named by
// the node's name when present and unique in the file, else `node<i>`; the
// glTF parent is the object's parent; a static node.matrix is kept as is
// (det < 0 and shear included), otherwise the node's TRS. Triangle meshes
// (positions, normals) come as OBJ text, grouped per material: a mesh whose
// primitives use several materials puts the first group on the node's object
// and each other group on a child object `<name>#<g>`. Base colours come
// along; cameras become cameras at their node's frame-0 world matrix.
// Every animation plays at once; fps is `fps` or the smallest of 24, 25, 30,
// 50, 60 that puts every key time within 1e-3 frame of an integer (else 60,
// resampled). Keys: gltf-keys.ts. Skins, morph targets, textures, lights and
// extensions are left out with a note each.
// Invariants: the scene satisfies model.ts (unique names, parents exist,
// at least one key per object); a failure throws InputError and builds nothing.
// Cost: O(file size) + the key fitting of gltf-keys.ts.
import type { Accessor, Node, Root } from '@gltf-transform/core';
import { Timeline } from '../anim/timeline';
import type { Camera, Material, MeshDecl, Scene, SceneObject } from '../scene';
import { DEFAULTS } from '../scene';
import { primitivesToObj, isTriangles } from './gltf-mesh';
import { type InputFile, type GltfJson, nodeParents, readGltf } from './gltf-read';
import { nodeKeys } from './gltf-keys';
import { InputError, type NoteList } from './notes';
import { type Track, type TrsPath, normaliseQuat } from './sampler';
import { type Trs, createTrs } from './trs';

/** Options of a glTF import. */
export interface GltfImportOptions {
  /** Frames per second; otherwise chosen by the rule of design.md 3.7. */
  fps?: number;
}

/** The frame rates the importer tries, smallest first. */
export const FPS_CHOICES = [24, 25, 30, 50, 60] as const;

/** Reads a glTF file and builds the scene; throws InputError. */
export async function importGltf(main: InputFile, others: readonly InputFile[], options: GltfImportOptions, notes: NoteList): Promise<Scene> {
  const { json, doc } = await readGltf(main, others, notes);
  const root = doc.getRoot();
  checkFinite(main.name, root);
  const nodes = root.listNodes();
  const names = objectNames(json);
  const index = new Map<Node, number>(nodes.map((n, i) => [n, i]));
  const tracks = readTracks(main.name, root, index, names, notes);
  const times = [...tracks.values()].flatMap((list) => list.flatMap((t) => [...t.times]));
  const fps = chooseFps(options.fps, times, notes);
  const integral = times.every((t) => Math.abs(t * fps - Math.round(t * fps)) <= 1e-3);
  const parents = nodeParents(json);
  const meshes = new MeshTable(root, notes);
  const objects: SceneObject[] = [];
  let end = 0;
  nodes.forEach((node, i) => {
    const rest = restTrs(node);
    const object: SceneObject = {
      name: names[i],
      parent: parents[i] >= 0 ? names[parents[i]] : null,
      mesh: null,
      material: null,
      matrix: restMatrix(json, i, rest),
      timeline: new Timeline([{ frame: 0, matrix: restMatrix(json, i, rest) }]),
      interpolation: null,
    };
    const own = tracks.get(i);
    if (own) {
      const frameTracks = own.map((t) => toFrames(t, fps, integral));
      const fit = nodeKeys(frameTracks, rest, integral);
      object.timeline = new Timeline(fit.keys);
      object.interpolation = fit.mode === DEFAULTS.interpolation ? null : fit.mode;
      end = Math.max(end, object.timeline.lastFrame);
      if (fit.resampled) notes.add(object.name, 'resampled', `keyed at every frame ${fit.keys[0].frame} to ${object.timeline.lastFrame} (${describeTracks(own)} is not an Inbetween interpolation)`, fit.maxError);
    }
    objects.push(object);
    meshes.attach(objects, object, node);
    if (node.getSkin()) notes.add(object.name, 'skin', 'skinning is not supported: the mesh is drawn unskinned; its joints come in as animated objects');
  });
  const cameras = readCameras(nodes, objects, names, notes);
  noteFileFeatures(json, root, notes);
  return {
    name: stem(main.name),
    timeline: { fps, start: 0, end: end > 0 ? end : DEFAULTS.end, interpolation: DEFAULTS.interpolation },
    background: [...DEFAULTS.background],
    meshes: meshes.decls,
    materials: meshes.materials,
    objects,
    cameras,
    lights: [],
  };
}

function stem(file: string): string {
  const base = (file.split(/[\\/]/).pop() ?? '').replace(/\.[^.]*$/, '');
  return base.length > 0 ? base : DEFAULTS.name;
}

/** Every float accessor must hold finite numbers. */
function checkFinite(file: string, root: Root): void {
  root.listAccessors().forEach((acc, i) => {
    const array = acc.getArray();
    if (!(array instanceof Float32Array)) return;
    for (let k = 0; k < array.length; k++) {
      if (!Number.isFinite(array[k])) {
        const e = acc.getElementSize();
        throw new InputError(file, `accessors[${i}]`, `element ${Math.floor(k / e)} holds ${array[k]} (accessor values must be finite numbers)`);
      }
    }
  });
}

/** Object names: the node's name when present and unique, else `node<i>` (made unique if a name already takes it). */
function objectNames(json: GltfJson): string[] {
  const nodes = json.nodes ?? [];
  const count = new Map<string, number>();
  for (const n of nodes) if (typeof n.name === 'string' && n.name.length > 0) count.set(n.name, (count.get(n.name) ?? 0) + 1);
  const taken = new Set<string>();
  const named = nodes.map((n) => (typeof n.name === 'string' && count.get(n.name) === 1 ? n.name : null));
  for (const n of named) if (n) taken.add(n);
  return named.map((n, i) => {
    if (n) return n;
    let name = `node${i}`;
    while (taken.has(name)) name += '_';
    taken.add(name);
    return name;
  });
}

/** The TRS channels per node index, from every animation (the first channel per node and path wins). */
function readTracks(file: string, root: Root, index: Map<Node, number>, names: string[], notes: NoteList): Map<number, Track[]> {
  const out = new Map<number, Track[]>();
  root.listAnimations().forEach((anim, a) => {
    const samplers = anim.listSamplers();
    anim.listChannels().forEach((channel, c) => {
      const node = channel.getTargetNode();
      const path = channel.getTargetPath();
      const sampler = channel.getSampler();
      if (!node || !sampler) return;
      const i = index.get(node) as number;
      if (path === 'weights') {
        notes.add(names[i], 'morph', 'morph target weights are not supported; the base shape is drawn');
        return;
      }
      if (path !== 'translation' && path !== 'rotation' && path !== 'scale') return;
      const list = out.get(i) ?? [];
      if (list.some((t) => t.path === path)) {
        notes.add(names[i], 'channel', `animations[${a}].channels[${c}]: a second ${path} channel for this node is ignored`);
        return;
      }
      list.push(readTrack(file, `animations[${a}].samplers[${samplers.indexOf(sampler)}]`, path, sampler.getInterpolation(), sampler.getInput(), sampler.getOutput()));
      out.set(i, list);
    });
  });
  return out;
}

function readTrack(file: string, where: string, path: TrsPath, interpolation: string, input: Accessor | null, output: Accessor | null): Track {
  if (!input || !output) throw new InputError(file, where, 'a sampler needs an input and an output accessor');
  const interp = interpolation === 'STEP' || interpolation === 'CUBICSPLINE' ? interpolation : 'LINEAR';
  const size = path === 'rotation' ? 4 : 3;
  const n = input.getCount();
  if (output.getElementSize() !== size) throw new InputError(file, `${where}.output`, `a ${path} output holds ${size} numbers per element, got ${output.getElementSize()}`);
  const want = interp === 'CUBICSPLINE' ? 3 * n : n;
  if (output.getCount() !== want) throw new InputError(file, `${where}.output`, `${want} elements for ${n} key times (${interp}), got ${output.getCount()}`);
  const times = new Float64Array(n);
  const el: number[] = [];
  for (let k = 0; k < n; k++) {
    times[k] = input.getElement(k, el)[0];
    if (k > 0 && !(times[k] > times[k - 1])) throw new InputError(file, `${where}.input`, `key times must increase: element ${k} is ${times[k]} after ${times[k - 1]}`);
  }
  const values = new Float64Array(want * size);
  for (let k = 0; k < want; k++) values.set(output.getElement(k, el), k * size);
  if (path === 'rotation' && interp !== 'CUBICSPLINE') for (let k = 0; k < n; k++) normaliseQuat(values.subarray(4 * k, 4 * k + 4));
  return { path, interpolation: interp, times, values, size };
}

/** fps by the rule of design.md 3.7. */
function chooseFps(given: number | undefined, times: readonly number[], notes: NoteList): number {
  if (given !== undefined) return given;
  for (const fps of FPS_CHOICES) if (times.every((t) => Math.abs(t * fps - Math.round(t * fps)) <= 1e-3)) return fps;
  notes.add(null, 'fps', 'no frame rate of 24, 25, 30, 50 or 60 puts every key time on a frame: 60 fps, animated nodes keyed at every frame');
  return 60;
}

/** A track with times in frames (rounded when `integral`) and tangents per frame. */
function toFrames(tr: Track, fps: number, integral: boolean): Track {
  const times = tr.times.map((t) => (integral ? Math.round(t * fps) : t * fps));
  const values = tr.values.slice();
  if (tr.interpolation === 'CUBICSPLINE') {
    const s = tr.size;
    for (let k = 0; k < tr.times.length; k++) {
      for (const slot of [0, 2]) for (let i = 0; i < s; i++) values[(3 * k + slot) * s + i] /= fps;
    }
  }
  return { ...tr, times, values };
}

function describeTracks(tracks: readonly Track[]): string {
  return tracks.map((t) => `${t.interpolation} ${t.path}`).join(', ');
}

function restTrs(node: Node): Trs {
  const trs = createTrs();
  trs.t.set(node.getTranslation());
  trs.q.set(node.getRotation());
  trs.s.set(node.getScale());
  const n = Math.hypot(...trs.q);
  if (n > 0) for (let i = 0; i < 4; i++) trs.q[i] /= n;
  return trs;
}

/** The node's local matrix: its JSON matrix as written (any affine matrix), else T·R·S. */
function restMatrix(json: GltfJson, i: number, rest: Trs): Float64Array {
  const m = json.nodes?.[i]?.matrix;
  if (Array.isArray(m) && m.length === 16 && m.every((x) => typeof x === 'number' && Number.isFinite(x))) {
    const out = Float64Array.from(m as number[]);
    out[3] = out[7] = out[11] = 0;
    out[15] = 1;
    return out;
  }
  const out = new Float64Array(16);
  const { t, q, s } = rest;
  const x = q[0], y = q[1], z = q[2], w = q[3];
  out.set([
    (1 - 2 * (y * y + z * z)) * s[0], 2 * (x * y + w * z) * s[0], 2 * (x * z - w * y) * s[0], 0,
    2 * (x * y - w * z) * s[1], (1 - 2 * (x * x + z * z)) * s[1], 2 * (y * z + w * x) * s[1], 0,
    2 * (x * z + w * y) * s[2], 2 * (y * z - w * x) * s[2], (1 - 2 * (x * x + y * y)) * s[2], 0,
    t[0], t[1], t[2], 1,
  ]);
  return out;
}

/** Meshes and materials of the file, declared once each, attached to objects. */
class MeshTable {
  readonly decls: MeshDecl[] = [];
  readonly materials: Material[] = [];
  private readonly groups = new Map<object, { mesh: string; material: string | null }[]>();
  private readonly materialNames = new Map<object, string>();

  constructor(private readonly root: Root, private readonly notes: NoteList) {
    const list = root.listMaterials();
    const used = uniqueNames(list.map((m) => m.getName()), 'material');
    list.forEach((m, j) => {
      const [r, g, b] = m.getBaseColorFactor();
      const rough = m.getRoughnessFactor();
      this.materials.push({ name: used[j], color: [clamp01(r), clamp01(g), clamp01(b)], shininess: shininessFromRoughness(rough) });
      this.materialNames.set(m, used[j]);
      if (m.getBaseColorTexture()) notes.add(used[j], 'texture', 'the base colour texture is left out; its base colour factor is used');
    });
    const meshes = root.listMeshes();
    const meshNames = uniqueNames(meshes.map((m) => m.getName()), 'mesh');
    meshes.forEach((mesh, i) => this.declare(mesh, meshNames[i]));
  }

  private declare(mesh: ReturnType<Root['listMeshes']>[number], base: string): void {
    const byMaterial = new Map<object | null, ReturnType<typeof mesh.listPrimitives>>();
    for (const p of mesh.listPrimitives()) {
      if (!isTriangles(p)) {
        this.notes.add(base, 'primitive', `a primitive of mode ${p.getMode()} (points or lines) is left out`);
        continue;
      }
      if (p.listTargets().length > 0) this.notes.add(base, 'morph', 'morph targets are left out; the base shape is kept');
      const key = p.getMaterial();
      byMaterial.set(key, [...(byMaterial.get(key) ?? []), p]);
    }
    const groups: { mesh: string; material: string | null }[] = [];
    [...byMaterial.entries()].forEach(([material, prims], g) => {
      const name = g === 0 ? base : `${base}#${g}`;
      this.decls.push({ name, obj: primitivesToObj(prims), primitive: null });
      groups.push({ mesh: name, material: material ? (this.materialNames.get(material) ?? null) : null });
    });
    this.groups.set(mesh, groups);
  }

  /** Gives the object its node's mesh; extra material groups become child objects. */
  attach(objects: SceneObject[], object: SceneObject, node: Node): void {
    const mesh = node.getMesh();
    const groups = mesh ? this.groups.get(mesh) : undefined;
    if (!groups || groups.length === 0) return;
    object.mesh = groups[0].mesh;
    object.material = groups[0].material;
    groups.slice(1).forEach((g, k) => {
      const identity = Float64Array.of(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
      objects.push({
        name: `${object.name}#${k + 1}`, parent: object.name, mesh: g.mesh, material: g.material,
        matrix: identity, timeline: new Timeline([{ frame: 0, matrix: identity }]), interpolation: null,
      });
    });
  }
}

function clamp01(x: number): number {
  return Math.min(1, Math.max(0, x));
}

/** A Phong exponent for a roughness (the Blinn-Phong / Beckmann match, 2/r² − 2), within [1, 1000]. */
export function shininessFromRoughness(r: number): number {
  const s = 2 / Math.max(r * r, 1e-3) - 2;
  return Math.round(Math.min(1000, Math.max(1, s)) * 100) / 100;
}

/** Names that are unique: a present, unique name, else `<kind><i>`. */
function uniqueNames(names: string[], kind: string): string[] {
  const count = new Map<string, number>();
  for (const n of names) if (n) count.set(n, (count.get(n) ?? 0) + 1);
  const taken = new Set(names.filter((n) => n && count.get(n) === 1));
  return names.map((n, i) => {
    if (n && count.get(n) === 1) return n;
    let name = `${kind}${i}`;
    while (taken.has(name)) name += '_';
    taken.add(name);
    return name;
  });
}

/** World matrix of the named object at frame 0. */
function worldAtStart(objects: readonly SceneObject[], name: string): Float64Array {
  const byName = new Map(objects.map((o) => [o.name, o]));
  const object = byName.get(name) as SceneObject;
  let m = object.timeline.evaluate(new Float64Array(16), 0, 'step');
  for (let p = object.parent; p !== null; p = byName.get(p)?.parent ?? null) {
    const parent = (byName.get(p) as SceneObject).timeline.evaluate(new Float64Array(16), 0, 'step');
    m = multiply(parent, m);
  }
  return m;
}

function multiply(a: Float64Array, b: Float64Array): Float64Array {
  const out = new Float64Array(16);
  for (let c = 0; c < 4; c++) for (let r = 0; r < 4; r++) {
    out[c * 4 + r] = a[r] * b[c * 4] + a[4 + r] * b[c * 4 + 1] + a[8 + r] * b[c * 4 + 2] + a[12 + r] * b[c * 4 + 3];
  }
  return out;
}

function readCameras(nodes: Node[], objects: SceneObject[], names: string[], notes: NoteList): Camera[] {
  const out: Camera[] = [];
  const taken = new Set<string>();
  nodes.forEach((node, i) => {
    const cam = node.getCamera();
    if (!cam) return;
    let name = cam.getName() || names[i];
    while (taken.has(name)) name += '_';
    taken.add(name);
    const matrix = worldAtStart(objects, names[i]);
    const near = cam.getZNear() > 0 ? cam.getZNear() : 0.1;
    const zfar = cam.getZFar();
    const far = zfar !== null && zfar !== undefined && zfar > near ? zfar : Math.max(1000, near * 10);
    let fovY = (cam.getYFov() * 180) / Math.PI;
    if (cam.getType() === 'orthographic') {
      fovY = 45;
      notes.add(name, 'camera', 'an orthographic camera becomes a 45° perspective camera');
    }
    if (!(fovY > 0 && fovY < 180)) fovY = 45;
    if (objects.find((o) => o.name === names[i])?.timeline.size !== 1) notes.add(name, 'camera', 'Inbetween cameras do not move: the camera keeps its node\'s pose at frame 0');
    out.push({ name, matrix, fovY, near, far });
  });
  return out;
}

function noteFileFeatures(json: GltfJson, root: Root, notes: NoteList): void {
  const used = Array.isArray(json.extensionsUsed) ? (json.extensionsUsed as unknown[]) : [];
  for (const ext of used) notes.add(null, 'extension', `the extension ${String(ext)} is not read`);
  if (root.listSkins().length > 0) notes.add(null, 'skin', `${root.listSkins().length} skin(s) left out: meshes are drawn unskinned, joints come in as animated objects`);
}
