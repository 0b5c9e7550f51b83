// parseScene: text of a version 1 or 2 scene file -> the runtime Scene, or every
// problem found, each at its JSON path. formatErrors turns problems into the
// `FILE: path: message` lines the studio and the bake command print.
// Invariants: never throws on any input; a failed parse returns errors and
// builds nothing (no Timeline, no Scene); a success satisfies every invariant
// in model.ts. Cost: O(file size) plus OBJ parsing of declared meshes.
import { Timeline } from '../anim/timeline';
import { Checker, type SceneError } from './check';
import { type JsonObject, describeType, readJson } from './json';
import { type Camera, type Light, type Material, type MeshDecl, type Scene, type SceneObject, DEFAULTS, FORMAT, SUPPORTED_VERSIONS } from './model';
import { checkReferences } from './references';
import { type ObjectDraft, eachEntry, readCamera, readLight, readMaterial, readMesh, readObject, readTimeline } from './sections';

/** Result of {@link parseScene}. */
export type SceneResult = { ok: true; scene: Scene } | { ok: false; errors: SceneError[] };

const ROOT_KEYS = ['format', 'version', 'name', 'timeline', 'background', 'meshes', 'materials', 'objects', 'cameras', 'lights'];

/**
 * Validates and loads a scene file. `fileName` only supplies the default scene
 * name. Problems are reported with paths such as `objects[2].keyframes[1].matrix`;
 * problems with the file as a whole (not JSON, not an object) have path `(root)`.
 */
export function parseScene(text: string, fileName: string): SceneResult {
  const json = readJson(text);
  if (!json.ok) {
    const message = `not valid JSON: line ${json.line}, column ${json.column}: ${json.message}`;
    return { ok: false, errors: [{ path: '(root)', message }] };
  }
  const c = new Checker();
  for (const d of json.duplicates) c.add([...d.path, d.key], `the field "${d.key}" appears more than once in the same object`);
  const root = json.value;
  if (!(root instanceof Map)) {
    c.add([], `expected a JSON object (an Inbetween scene), got ${describeType(root)}`);
    return { ok: false, errors: c.errors };
  }
  const parts = checkRoot(c, root, fileName);
  if (!parts || c.errors.length > 0) return { ok: false, errors: c.errors };
  return { ok: true, scene: withObjects(parts, parts.objects.map((o) => buildObject(o, parts.timeline.start))) };
}

/** A scene file's validated parts: the Scene's fields, the objects still as drafts (keys read, no Timeline built). */
export type SceneParts = Omit<Scene, 'objects'> & { objects: ObjectDraft[] };

/**
 * Validates a parsed scene file (header, then body), recording every problem
 * in `c`; returns the parts, or undefined when it found a problem (some
 * problems are recorded without making the parts undefined: check c.errors).
 */
export function checkRoot(c: Checker, root: JsonObject, fileName: string): SceneParts | undefined {
  if (!readHeader(c, root)) return undefined;
  return readBody(c, root, fileName, root.get('version') as number);
}

/** The parts with `objects` in place of the drafts, fields in the Scene's order. */
export function withObjects<O>(p: SceneParts, objects: O[]): Omit<Scene, 'objects'> & { objects: O[] } {
  return { name: p.name, timeline: p.timeline, background: p.background, meshes: p.meshes, materials: p.materials, objects, cameras: p.cameras, lights: p.lights };
}

/** A validated object's fields other than its timeline, in the SceneObject's order (timeline after matrix). */
export function objectFields(o: ObjectDraft): Omit<SceneObject, 'timeline'> {
  return { name: o.name as string, parent: o.parent ?? null, mesh: o.mesh ?? null, material: o.material ?? null, matrix: o.matrix as Float64Array, interpolation: o.interpolation ?? null };
}

/** Formats problems as `FILE: json.path: what is wrong` lines. */
export function formatErrors(fileName: string, errors: readonly SceneError[]): string[] {
  return errors.map((e) => `${fileName}: ${e.path}: ${e.message}`);
}

function readHeader(c: Checker, root: JsonObject): boolean {
  const before = c.errors.length;
  const format = root.get('format');
  if (format === undefined) {
    c.add(['format'], `missing; expected "${FORMAT}" (is this an Inbetween scene file?)`);
  } else if (format !== FORMAT) {
    const got = typeof format === 'string' ? JSON.stringify(format) : describeType(format);
    c.add(['format'], `expected "${FORMAT}", got ${got}`);
  }
  const version = root.get('version');
  const supported = `supported versions: ${SUPPORTED_VERSIONS.join(', ')}`;
  if (typeof version !== 'number') c.expected(['version'], `a version number (${supported})`, version);
  else if (!SUPPORTED_VERSIONS.includes(version)) c.add(['version'], `unsupported version ${version} (${supported})`);
  return c.errors.length === before;
}

function readBody(c: Checker, root: JsonObject, fileName: string, version: number): SceneParts | undefined {
  c.knownKeys(root, [], ROOT_KEYS);
  const name = root.has('name') ? c.string(root.get('name'), ['name']) : defaultName(fileName);
  const timeline = readTimeline(c, root.get('timeline'), version);
  const background = root.has('background') ? c.color(root.get('background'), ['background']) : [...DEFAULTS.background];
  const meshes = eachEntry(c, root.get('meshes'), 'meshes', (o, p) => readMesh(c, o, p), () => ({}));
  const materials = eachEntry(c, root.get('materials'), 'materials', (o, p) => readMaterial(c, o, p), () => ({}));
  if (!root.has('objects')) c.expected(['objects'], 'an array of objects', undefined);
  const objects = eachEntry(c, root.get('objects'), 'objects', (o, p) => readObject(c, o, p, version), (): ObjectDraft => ({ keys: [] }));
  const cameras = eachEntry(c, root.get('cameras'), 'cameras', (o, p) => readCamera(c, o, p), () => ({}));
  const lights = eachEntry(c, root.get('lights'), 'lights', (o, p) => readLight(c, o, p), () => ({}));
  checkReferences(c, { meshes, materials, objects, cameras, lights });
  if (c.errors.length > 0 || name === undefined || background === undefined) return undefined;
  return {
    name,
    timeline,
    background: [background[0], background[1], background[2]],
    meshes: meshes as MeshDecl[],
    materials: materials as Material[],
    objects,
    cameras: cameras as Camera[],
    lights: lights as Light[],
  };
}

/** Builds a validated object; an object without keyframes gets one at `start` holding its matrix. */
function buildObject(o: ObjectDraft, start: number): SceneObject {
  const matrix = o.matrix as Float64Array;
  const keys = o.keys.length > 0 ? o.keys : [{ frame: start, matrix }];
  const f = objectFields(o);
  return { name: f.name, parent: f.parent, mesh: f.mesh, material: f.material, matrix, timeline: new Timeline(keys), interpolation: f.interpolation };
}

function defaultName(fileName: string): string {
  const base = fileName.split(/[\\/]/).pop() ?? '';
  const stem = base.replace(/\.[^.]*$/, '');
  return stem.length > 0 ? stem : DEFAULTS.name;
}
