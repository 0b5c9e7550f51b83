// The course framework's scene XML -> Inbetween scene (design.md 3.7; the
// format as the framework's Java code reads it is described in the course
// samples' FORMAT.md, which lives outside the repo).
// Objects land at the framework's own matrices: <matrix> replaces the local
// transform, <translation>/<rotation>/<scale> apply after it in document
// order (rotation in degrees, X then Y then Z); the parent is named (World or
// none = root). Framework primitives are 2 units across, Inbetween's 1: the
// object keeps its matrix and gets a child `<name>#mesh` scaled by 2 that
// draws the primitive, so children and keys are untouched. OBJ files come
// from the dropped files (the caller resolves paths against the folder
// holding data/, then the XML's folder); a missing one, a texture, a cubemap
// or an ambient light is noted, never fatal. Cameras and lights take their
// world matrix. Timeline: 24 fps, frames 0 to 100, one key at frame 0 per
// object (as the framework makes them). An element the framework has no
// setter for fails the load, as it does there.
// Invariants: names are taken verbatim; an unresolved mesh or material hides
// the object (as in the framework), with a note. Cost: O(file + OBJ text).
import { Timeline } from '../anim/timeline';
import { mat3FromQuat } from '../math';
import { type Camera, type Light, type Material, type MeshDecl, type Scene, type SceneObject, DEFAULTS, parseObj } from '../scene';
import type { InputFile } from './gltf-read';
import { InputError, type NoteList } from './notes';
import { type Located, type XmlParse, attribute, children, numbers, parseRoot, tag, text } from './xml-dom';

const FRAMEWORK_PRIMITIVES: Record<string, string> = { sphere: 'Sphere', cylinder: 'Cylinder', cube: 'Cube', plane: 'Plane' };
const SCENE_ELEMENTS = ['background', 'texture', 'cubemap', 'mesh', 'material', 'object'];
const OBJECT_ELEMENTS = ['matrix', 'translation', 'rotation', 'scale', 'parent', 'mesh', 'material'];
const CAMERA_ELEMENTS = ['zplanes', 'perspective', 'orthographic', 'exposure'];
const LIGHT_ELEMENTS = ['intensity', 'isambient'];
const LIMIT_ELEMENTS = ['rotatex', 'rotatey', 'rotatez', 'enablescale', 'enabletranslate'];

interface Draft {
  name: string;
  kind: 'object' | 'camera' | 'light';
  path: string;
  matrix: Float64Array;
  parent: string;
  mesh: string | null;
  material: string | null;
  zPlanes: number[];
  size: number[];
  orthographic: boolean;
  intensity: number[];
  ambient: boolean;
}

type MeshKind = { primitive: string } | { obj: string };

/** Reads an XML scene; `others` supply OBJ files (by the path the XML gives, or by file name). Throws InputError. */
export function importXml(main: InputFile, others: readonly InputFile[], parse: XmlParse, notes: NoteList): Scene {
  const file = main.name;
  const root = parseRoot(file, new TextDecoder().decode(main.bytes), parse);
  const meshes = new Map<string, MeshKind>(Object.values(FRAMEWORK_PRIMITIVES).map((p) => [p, { primitive: p }]));
  const materials = new Map<string, Material>([['Generic', { name: 'Generic', color: [211 / 255, 211 / 255, 211 / 255], shininess: 50 }]]);
  const drafts = new Map<string, Draft>();
  let background: [number, number, number] = [...DEFAULTS.background];
  for (const e of children(root)) {
    const t = tag(e);
    if (!SCENE_ELEMENTS.includes(t)) throw unknown(file, e);
    if (t === 'background') background = readBackground(file, e, notes);
    else if (t === 'texture' || t === 'cubemap') notes.add(nameOf(file, e), t, `the ${t} is left out (Inbetween draws base colours only)`);
    else if (t === 'mesh') readMesh(file, e, others, meshes, notes);
    else if (t === 'material') readMaterial(file, e, materials, notes);
    else {
      const d = readObject(file, e, notes);
      if (drafts.has(d.name)) notes.add(d.name, 'duplicate', `a second object named "${d.name}" replaces the first`);
      drafts.set(d.name, d);
    }
  }
  return buildScene(file, [...drafts.values()], meshes, materials, background, notes);
}

function unknown(file: string, e: Located): InputError {
  return new InputError(file, e.path, `unknown element <${e.node.nodeName}> (the framework fails to load such a file)`);
}

function part(file: string, e: Located, name: string): Located | null {
  const found = children(e).filter((c) => tag(c) === name);
  return found.length > 0 ? found[found.length - 1] : null;
}

function nameOf(file: string, e: Located): string {
  const n = part(file, e, 'name');
  if (!n) throw new InputError(file, e.path, `a <${e.node.nodeName}> needs a <name>`);
  const value = text(n);
  if (value.length === 0) throw new InputError(file, n.path, 'the name is empty');
  return value;
}

function readBackground(file: string, e: Located, notes: NoteList): [number, number, number] {
  const v = numbers(file, e, 3);
  if (v.some((x) => x < 0 || x > 1)) notes.add(null, 'background', 'the background colour is clamped to [0, 1]');
  return [clamp(v[0]), clamp(v[1]), clamp(v[2])];
}

function clamp(x: number): number {
  return Math.min(1, Math.max(0, x));
}

function baseName(path: string): string {
  return path.split(/[\\/]/).pop() ?? path;
}

function readMesh(file: string, e: Located, others: readonly InputFile[], meshes: Map<string, MeshKind>, notes: NoteList): void {
  const name = nameOf(file, e);
  const data = part(file, e, 'data');
  if (!data) throw new InputError(file, e.path, 'a <mesh> needs a <data>');
  const fileEl = part(file, data, 'file');
  const gen = part(file, data, 'generator');
  if (fileEl) {
    const path = text(fileEl).trim();
    const found = others.find((f) => f.name === path) ?? others.find((f) => baseName(f.name) === baseName(path));
    if (!found) {
      notes.add(name, 'missing-file', `the OBJ file "${path}" is missing: objects using this mesh are not drawn`);
      return;
    }
    const objText = new TextDecoder().decode(found.bytes);
    const parsed = parseObj(objText);
    if (!parsed.ok) notes.add(name, 'bad-obj', `"${path}": ${parsed.errors[0]}: objects using this mesh are not drawn`);
    else meshes.set(name, { obj: objText });
  } else if (gen) {
    const type = (attribute(gen, 'type') ?? '').split('.').pop() ?? '';
    const primitive = FRAMEWORK_PRIMITIVES[type.replace(/^MeshGen/, '').toLowerCase()];
    if (primitive) meshes.set(name, { primitive });
    else notes.add(name, 'generator', `the mesh generator "${type}" makes no mesh here (the framework's torus is an empty TODO): not drawn`);
  } else throw new InputError(file, data.path, 'a mesh <data> needs a <file> or a <generator>');
}

function readMaterial(file: string, e: Located, materials: Map<string, Material>, notes: NoteList): void {
  const name = nameOf(file, e);
  const data = part(file, e, 'data');
  let color: [number, number, number] = [211 / 255, 211 / 255, 211 / 255];
  let shininess = 50;
  if (data) {
    const diffuse = part(file, data, 'diffuse');
    const c = diffuse ? part(file, diffuse, 'color') : null;
    if (c) {
      const v = numbers(file, c, 4);
      color = [clamp(v[0] / 255), clamp(v[1] / 255), clamp(v[2] / 255)];
    } else if (diffuse && part(file, diffuse, 'texture')) notes.add(name, 'texture', 'the diffuse texture is left out: drawn in the framework\'s default grey');
    const s = part(file, data, 'shininess');
    if (s) shininess = Math.max(0, numbers(file, s, 1)[0]);
  }
  materials.set(name, { name, color, shininess });
}

function readObject(file: string, e: Located, notes: NoteList): Draft {
  const name = nameOf(file, e);
  const d: Draft = {
    name, kind: 'object', path: e.path, matrix: identity(), parent: 'World', mesh: null, material: null,
    zPlanes: [0.01, 1000], size: [0.02, 0.02], orthographic: false, intensity: [1, 1, 1], ambient: false,
  };
  for (const c of children(e)) {
    const t = tag(c);
    if (t === 'name') continue;
    if (t !== 'data') throw unknown(file, c);
    const type = (attribute(c, 'type') ?? 'SceneObject').split('.').pop();
    if (type === 'SceneCamera') d.kind = 'camera';
    else if (type === 'SceneLight') d.kind = 'light';
    else if (type !== 'SceneObject') throw new InputError(file, c.path, `unknown object type "${attribute(c, 'type')}"`);
    for (const x of children(c)) readObjectPart(file, x, d, notes);
  }
  return d;
}

function readObjectPart(file: string, x: Located, d: Draft, notes: NoteList): void {
  const t = tag(x);
  const allowed = [...OBJECT_ELEMENTS, ...(d.kind === 'camera' ? CAMERA_ELEMENTS : []), ...(d.kind === 'light' ? LIGHT_ELEMENTS : []), ...LIMIT_ELEMENTS];
  if (!allowed.includes(t)) throw unknown(file, x);
  if (t === 'matrix') d.matrix = Float64Array.from(numbers(file, x, 16));
  else if (t === 'translation') d.matrix = multiply(translation(numbers(file, x, 3)), d.matrix);
  else if (t === 'rotation') d.matrix = multiply(rotation(numbers(file, x, 3)), d.matrix);
  else if (t === 'scale') d.matrix = multiply(scaling(numbers(file, x, 3)), d.matrix);
  else if (t === 'parent') d.parent = text(x);
  else if (t === 'mesh') d.mesh = text(x);
  else if (t === 'material') d.material = text(x);
  else if (t === 'zplanes') d.zPlanes = numbers(file, x, 2);
  else if (t === 'perspective') d.size = numbers(file, x, 2);
  else if (t === 'orthographic') { d.size = numbers(file, x, 2); d.orthographic = true; }
  else if (t === 'intensity') d.intensity = numbers(file, x, 3);
  else if (t === 'isambient') d.ambient = /^true$/i.test(text(x).trim());
  else if (LIMIT_ELEMENTS.includes(t)) notes.add(d.name, 'limits', 'the 2019 manipulator limits (rotateX/Y/Z, enableScale, enableTranslate) are ignored');
}

function identity(): Float64Array {
  return Float64Array.of(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
}

function translation(v: number[]): Float64Array {
  const m = identity();
  m[12] = v[0]; m[13] = v[1]; m[14] = v[2];
  return m;
}

function scaling(v: number[]): Float64Array {
  const m = identity();
  m[0] = v[0]; m[5] = v[1]; m[10] = v[2];
  return m;
}

/** Rz·Ry·Rx from degrees (X applied first). */
function rotation(v: number[]): Float64Array {
  const axis = (i: number, deg: number) => {
    const h = (deg * Math.PI) / 360;
    const q = [0, 0, 0, Math.cos(h)];
    q[i] = Math.sin(h);
    const r = mat3FromQuat(new Float64Array(9), q);
    const m = identity();
    for (let c = 0; c < 3; c++) for (let k = 0; k < 3; k++) m[c * 4 + k] = r[c * 3 + k];
    return m;
  };
  return multiply(axis(2, v[2]), multiply(axis(1, v[1]), axis(0, v[0])));
}

function multiply(a: Float64Array, b: Float64Array): Float64Array {
  const out = new Float64Array(16);
  for (let c = 0; c < 4; c++) for (let r = 0; r < 4; r++) {
    out[c * 4 + r] = a[r] * b[c * 4] + a[4 + r] * b[c * 4 + 1] + a[8 + r] * b[c * 4 + 2] + a[12 + r] * b[c * 4 + 3];
  }
  out[3] = out[7] = out[11] = 0;
  out[15] = 1;
  return out;
}

function buildScene(file: string, drafts: Draft[], meshes: Map<string, MeshKind>, materials: Map<string, Material>, background: Scene['background'], notes: NoteList): Scene {
  const byName = new Map(drafts.map((d) => [d.name, d]));
  const parentOf = (d: Draft): string | null => (d.parent === 'World' || !byName.has(d.parent) ? null : d.parent);
  checkCycles(file, drafts, byName);
  const world = (d: Draft): Float64Array => {
    const p = parentOf(d);
    return p === null ? d.matrix : multiply(world(byName.get(p) as Draft), d.matrix);
  };
  const usedAsParent = new Set(drafts.map(parentOf).filter((p): p is string => p !== null));
  const objects: SceneObject[] = [];
  const cameras: Camera[] = [];
  const lights: Light[] = [];
  const decls: MeshDecl[] = [];
  const declared = new Set<string>();
  const usedMaterials = new Set<string>();
  for (const d of drafts) {
    if (d.parent !== 'World' && !byName.has(d.parent)) notes.add(d.name, 'parent', `the parent "${d.parent}" does not exist: the framework never draws this object; it is kept at the root, not drawn`);
    const hidden = d.parent !== 'World' && !byName.has(d.parent);
    if (d.kind === 'camera') cameras.push(camera(d, world(d), notes));
    if (d.kind === 'light') {
      if (d.ambient) notes.add(d.name, 'ambient-light', 'an ambient light has no Inbetween equivalent and is left out');
      else lights.push(light(d, world(d)));
    }
    if (d.kind !== 'object' && !usedAsParent.has(d.name)) continue;
    const object = keyed(d.name, parentOf(d), d.matrix);
    objects.push(object);
    if (d.kind !== 'object' || d.mesh === null || hidden) continue;
    const kind = meshes.get(d.mesh);
    const material = d.material === null ? 'Generic' : d.material;
    if (!kind || !materials.has(material)) {
      const what = !kind ? `mesh "${d.mesh}"` : `material "${material}"`;
      notes.add(d.name, 'unresolved', `the ${what} does not exist: the framework does not draw this object`);
      continue;
    }
    usedMaterials.add(material);
    if ('obj' in kind) {
      if (!declared.has(d.mesh)) decls.push({ name: d.mesh, obj: kind.obj, primitive: null });
      declared.add(d.mesh);
      object.mesh = d.mesh;
      object.material = material;
    } else objects.push({ ...keyed(`${d.name}#mesh`, d.name, scaling([2, 2, 2])), mesh: kind.primitive, material });
  }
  return {
    name: stem(file),
    timeline: { fps: 24, start: 0, end: 100, interpolation: DEFAULTS.interpolation },
    background, meshes: decls, materials: [...materials.values()].filter((m) => usedMaterials.has(m.name)),
    objects: uniqueHelpers(objects), cameras, lights,
  };
}

function keyed(name: string, parent: string | null, matrix: Float64Array): SceneObject {
  return { name, parent, mesh: null, material: null, matrix, timeline: new Timeline([{ frame: 0, matrix }]), interpolation: null };
}

/** Keeps helper names (`X#mesh`) from colliding with an object of the same name. */
function uniqueHelpers(objects: SceneObject[]): SceneObject[] {
  const taken = new Set<string>();
  for (const o of objects) {
    if (!taken.has(o.name)) { taken.add(o.name); continue; }
    let name = `${o.name}_`;
    while (taken.has(name)) name += '_';
    o.name = name;
    taken.add(name);
  }
  return objects;
}

function checkCycles(file: string, drafts: Draft[], byName: Map<string, Draft>): void {
  for (const d of drafts) {
    let p: Draft | undefined = d;
    for (let steps = 0; p && p.parent !== 'World'; steps++) {
      p = byName.get(p.parent);
      if (p === d || steps > drafts.length) throw new InputError(file, d.path, `"${d.name}" is its own ancestor (a cycle of <parent>s)`);
    }
  }
}

function camera(d: Draft, world: Float64Array, notes: NoteList): Camera {
  let [near, far] = d.zPlanes;
  if (!(near > 0)) near = 0.01;
  if (!(far > near)) far = near * 1000;
  let fovY = (2 * Math.atan(d.size[1] / (2 * near)) * 180) / Math.PI;
  if (d.orthographic) {
    notes.add(d.name, 'camera', 'an orthographic camera becomes a 45° perspective camera');
    fovY = 45;
  }
  if (!(fovY > 0 && fovY < 180)) fovY = 45;
  return { name: d.name, matrix: world, fovY, near, far };
}

function light(d: Draft, world: Float64Array): Light {
  const max = Math.max(...d.intensity.map((x) => Math.max(0, x)));
  const color: [number, number, number] = max > 0 ? [d.intensity[0] / max, d.intensity[1] / max, d.intensity[2] / max].map(clamp) as [number, number, number] : [1, 1, 1];
  return { name: d.name, position: [world[12], world[13], world[14]], color, intensity: max };
}

function stem(file: string): string {
  const base = baseName(file).replace(/\.[^.]*$/, '');
  return base.length > 0 ? base : DEFAULTS.name;
}
