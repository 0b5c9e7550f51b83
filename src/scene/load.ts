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
  if (!readHeader(c, root)) return { ok: false, errors: c.errors };
  const scene = readBody(c, root, fileName, root.get('version') as number);
  return scene && c.errors.length === 0 ? { ok: true, scene } : { ok: false, errors: c.errors };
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

function readBody(c: Checker, root: JsonObject, fileName: string, version: number): Scene | undefined {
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
    objects: objects.map((o) => buildObject(o, timeline.start)),
    cameras: cameras as Camera[],
    lights: lights as Light[],
  };
}

/** Builds a validated object; an object without keyframes gets one at `start` holding its matrix. */
function buildObject(o: ObjectDraft, start: number): SceneObject {
  const matrix = o.matrix as Float64Array;
  const keys = o.keys.length > 0 ? o.keys : [{ frame: start, matrix }];
  return {
    name: o.name as string,
    parent: o.parent ?? null,
    mesh: o.mesh ?? null,
    material: o.material ?? null,
    matrix,
    timeline: new Timeline(keys),
    interpolation: o.interpolation ?? null,
  };
}

function defaultName(fileName: string): string {
  const base = fileName.split(/[\\/]/).pop() ?? '';
  const stem = base.replace(/\.[^.]*$/, '');
  return stem.length > 0 ? stem : DEFAULTS.name;
}
