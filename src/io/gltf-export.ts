// Inbetween scene -> glTF 2.0 binary (.glb) through glTF-Transform
// (design.md 3.7). Every object is a node named after it whose world matrix
// is the object's at every frame (export-plan.ts decides the channels; helper
// nodes are named `<object>#trs`); meshes (built-ins generated, OBJ parsed)
// with positions, normals and indices; materials as baseColorFactor with
// metallic 0 and a roughness matched to the shininess; cameras as perspective
// cameras on their own nodes. glTF time 0 is the earlier of the timeline's
// start and the first key. Lights are not written (core glTF has none).
// Invariants: output validates with the Khronos validator (tests check);
// names of helper nodes never equal an object's. Cost: O(meshes + keys +
// frames of objects that must be keyed at every frame).
import { type Accessor, Document, type Material as GltfMaterial, type Mesh, type Node, WebIO } from '@gltf-transform/core';
import type { Mode } from '../anim/mode';
import { builtinMeshes } from '../render/primitives';
import type { MeshData } from '../render/mesh';
import { type Scene, type SceneObject, resolveMesh } from '../scene';
import { type ObjectPlan, type PlannedNode, planObject } from './export-plan';
import type { NoteList } from './notes';
import type { Track } from './sampler';
import { createTrs, toTrs } from './trs';

/** The colour the studio draws objects without a material in (ui/drawlist's DEFAULT_MATERIAL). */
export const DEFAULT_COLOR = [0.72, 0.72, 0.75] as const;

/** A roughness for a Phong exponent (the inverse of the importer's 2/r² − 2). */
export function roughnessFromShininess(shininess: number): number {
  return Math.min(1, Math.sqrt(2 / (Math.max(0, shininess) + 2)));
}

/** Builds the glTF Document for a scene, adding notes for what it cannot carry exactly. */
export function sceneToDocument(scene: Scene, notes: NoteList): Document {
  const doc = new Document();
  doc.getRoot().getAsset().generator = 'Inbetween';
  const buffer = doc.createBuffer('data');
  const gltfScene = doc.createScene(scene.name);
  const meshes = new MeshWriter(doc, scene, buffer, notes);
  const origin = Math.min(scene.timeline.start, ...scene.objects.map((o) => o.timeline.firstFrame));
  const fps = scene.timeline.fps;
  const taken = new Set(scene.objects.map((o) => o.name));
  const anim = doc.createAnimation('Inbetween');
  const nodes = new Map<string, Node>();
  for (const o of scene.objects) nodes.set(o.name, doc.createNode(o.name));
  for (const o of scene.objects) {
    const mode: Mode = o.interpolation ?? scene.timeline.interpolation;
    const plan = planObject(o.timeline, mode);
    if (plan.loss) notes.add(o.name, 'keyed-every-frame', plan.loss.reason, plan.loss.maxError);
    const inner = nodes.get(o.name) as Node;
    setNode(doc, anim, buffer, inner, plan.inner, origin, fps);
    let top = inner;
    if (plan.outer) {
      const helper = doc.createNode(uniqueName(`${o.name}#trs`, taken));
      setNode(doc, anim, buffer, helper, plan.outer, origin, fps);
      helper.addChild(inner);
      top = helper;
    }
    const parent = o.parent === null ? null : nodes.get(o.parent);
    if (parent) parent.addChild(top);
    else gltfScene.addChild(top);
    const mesh = meshes.meshFor(o);
    if (mesh) inner.setMesh(mesh);
  }
  if (anim.listChannels().length === 0) anim.dispose();
  writeCameras(doc, scene, gltfScene, taken, notes);
  for (const l of scene.lights) notes.add(l.name, 'light', 'lights are not written (core glTF 2.0 has none; KHR_lights_punctual is not used)');
  if (origin !== 0) notes.add(null, 'timeline', `glTF time 0 is frame ${origin}`);
  return doc;
}

/** The scene as .glb bytes. */
export async function writeGlb(scene: Scene, notes: NoteList): Promise<Uint8Array> {
  const doc = sceneToDocument(scene, notes);
  return new WebIO().writeBinary(doc);
}

/** The scene as .gltf JSON text plus its resources (the .bin, named `<basename>.bin`). */
export async function writeGltf(scene: Scene, basename: string, notes: NoteList): Promise<{ json: string; resources: Record<string, Uint8Array> }> {
  const doc = sceneToDocument(scene, notes);
  const out = await new WebIO().writeJSON(doc, { basename });
  return { json: JSON.stringify(out.json, null, 2), resources: out.resources };
}

function uniqueName(base: string, taken: Set<string>): string {
  let name = base;
  for (let i = 2; taken.has(name); i++) name = `${base}${i}`;
  taken.add(name);
  return name;
}

/** Sets a node's rest TRS and adds its tracks to the animation. */
function setNode(doc: Document, anim: ReturnType<Document['createAnimation']>, buffer: ReturnType<Document['createBuffer']>, node: Node, planned: PlannedNode, origin: number, fps: number): void {
  const { t, q, s } = planned.rest;
  node.setTranslation([t[0], t[1], t[2]]).setRotation([q[0], q[1], q[2], q[3]]).setScale([s[0], s[1], s[2]]);
  for (const tr of planned.tracks) {
    const input = doc.createAccessor().setType('SCALAR').setBuffer(buffer)
      .setArray(Float32Array.from(tr.times, (f) => (f - origin) / fps));
    const output = doc.createAccessor().setType(tr.size === 4 ? 'VEC4' : 'VEC3').setBuffer(buffer).setArray(outputValues(tr, fps));
    const sampler = doc.createAnimationSampler().setInput(input).setOutput(output).setInterpolation(tr.interpolation);
    anim.addSampler(sampler);
    anim.addChannel(doc.createAnimationChannel().setTargetNode(node).setTargetPath(tr.path).setSampler(sampler));
  }
}

/** Sampler output values: CUBICSPLINE tangents go from per frame to per second. */
function outputValues(tr: Track, fps: number): Float32Array {
  const out = Float32Array.from(tr.values);
  if (tr.interpolation !== 'CUBICSPLINE') return out;
  const s = tr.size;
  for (let k = 0; k < tr.times.length; k++) for (const slot of [0, 2]) for (let i = 0; i < s; i++) out[(3 * k + slot) * s + i] = tr.values[(3 * k + slot) * s + i] * fps;
  return out;
}

/** glTF meshes per (mesh, material) pair over accessors shared per mesh. */
class MeshWriter {
  private readonly builtins = builtinMeshes();
  private readonly data = new Map<string, { position: Accessor; normal: Accessor; indices: Accessor } | null>();
  private readonly materials = new Map<string, GltfMaterial>();
  private readonly meshes = new Map<string, Mesh>();

  constructor(private readonly doc: Document, private readonly scene: Scene, private readonly buffer: ReturnType<Document['createBuffer']>, private readonly notes: NoteList) {}

  meshFor(o: SceneObject): Mesh | null {
    if (o.mesh === null) return null;
    const accessors = this.accessors(o.mesh);
    if (!accessors) return null;
    const key = `${o.mesh}\u0000${o.material ?? ''}`;
    let mesh = this.meshes.get(key);
    if (!mesh) {
      const prim = this.doc.createPrimitive().setAttribute('POSITION', accessors.position).setAttribute('NORMAL', accessors.normal)
        .setIndices(accessors.indices).setMaterial(this.material(o.material));
      mesh = this.doc.createMesh(o.mesh).addPrimitive(prim);
      this.meshes.set(key, mesh);
    }
    return mesh;
  }

  private accessors(name: string): { position: Accessor; normal: Accessor; indices: Accessor } | null {
    if (this.data.has(name)) return this.data.get(name) ?? null;
    const source = resolveMesh(this.scene, name);
    let mesh: MeshData | undefined;
    if (source?.kind === 'obj') mesh = source.data;
    else if (source?.kind === 'primitive') mesh = this.builtins.get(source.primitive[0].toUpperCase() + source.primitive.slice(1));
    if (!mesh || mesh.indices.length === 0) {
      this.notes.add(name, 'mesh', 'the mesh could not be read or is empty; objects using it are written without a mesh');
      this.data.set(name, null);
      return null;
    }
    const count = mesh.positions.length / 3;
    const indices = count < 65536 ? Uint16Array.from(mesh.indices) : Uint32Array.from(mesh.indices);
    const acc = {
      position: this.doc.createAccessor(`${name}:position`).setType('VEC3').setBuffer(this.buffer).setArray(Float32Array.from(mesh.positions)),
      normal: this.doc.createAccessor(`${name}:normal`).setType('VEC3').setBuffer(this.buffer).setArray(Float32Array.from(mesh.normals)),
      indices: this.doc.createAccessor(`${name}:indices`).setType('SCALAR').setBuffer(this.buffer).setArray(indices),
    };
    this.data.set(name, acc);
    return acc;
  }

  private material(name: string | null): GltfMaterial {
    const key = name ?? '';
    let m = this.materials.get(key);
    if (m) return m;
    const decl = name === null ? undefined : this.scene.materials.find((x) => x.name === name);
    const color = decl?.color ?? DEFAULT_COLOR;
    m = this.doc.createMaterial(decl?.name ?? 'Inbetween default')
      .setBaseColorFactor([color[0], color[1], color[2], 1]).setMetallicFactor(0)
      .setRoughnessFactor(roughnessFromShininess(decl?.shininess ?? 32));
    this.materials.set(key, m);
    return m;
  }
}

function writeCameras(doc: Document, scene: Scene, gltfScene: ReturnType<Document['createScene']>, taken: Set<string>, notes: NoteList): void {
  for (const c of scene.cameras) {
    const trs = createTrs();
    if (!toTrs(trs, c.matrix)) notes.add(c.name, 'camera', 'the camera matrix is not T·R·S; its stretch is written as a scale');
    const camera = doc.createCamera(c.name).setType('perspective').setYFov((c.fovY * Math.PI) / 180).setZNear(c.near).setZFar(c.far);
    const node = doc.createNode(uniqueName(c.name, taken)).setCamera(camera)
      .setTranslation([trs.t[0], trs.t[1], trs.t[2]]).setRotation([trs.q[0], trs.q[1], trs.q[2], trs.q[3]]).setScale([trs.s[0], trs.s[1], trs.s[2]]);
    gltfScene.addChild(node);
  }
}

export type { ObjectPlan };
