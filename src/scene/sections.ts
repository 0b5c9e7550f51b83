// Readers for each part of a scene file (timeline, meshes, materials,
// objects with keyframes, cameras, lights); the version 2 timing fields are
// read by timing.ts. Each returns drafts
// of what it could read and records every problem it sees in the Checker;
// cross-references between parts are checked afterwards (references.ts).
// Invariants: a draft's fields are set only when valid; nothing here builds
// runtime objects (a failed load builds nothing). Cost: O(file size).
import { MODES, type Mode } from '../anim/mode';
import type { Checker } from './check';
import type { Json, JsonObject, PathStep } from './json';
import { parseObj } from './obj';
import { V2_KEYFRAME_KEYS, V2_TIMELINE_KEYS, readEase, readLoop, readPlayRange, readSpeed } from './timing';
import type { Ease } from '../anim/ease';
import { type Camera, type Light, type Material, type MeshDecl, PRIMITIVES, type SceneTimeline, DEFAULTS } from './model';

/** An object as read, before its references are checked. */
export interface ObjectDraft {
  name?: string;
  parent?: string | null;
  mesh?: string | null;
  material?: string | null;
  matrix?: Float64Array;
  keys: { frame: number; matrix: Float64Array; ease?: Ease }[];
  interpolation?: Mode | null;
}

/** Reads `timeline`; absent fields take their defaults (version 2 fields only in a version 2 file). */
export function readTimeline(c: Checker, v: Json | undefined, version: number): SceneTimeline {
  const tl: SceneTimeline = {
    fps: DEFAULTS.fps, start: DEFAULTS.start, end: DEFAULTS.end, interpolation: DEFAULTS.interpolation, loop: 'loop', speed: 1, playRange: null,
  };
  if (v === undefined) return tl;
  const obj = c.object(v, ['timeline']);
  if (!obj) return tl;
  const v1 = ['fps', 'start', 'end', 'interpolation'];
  if (version >= 2) c.knownKeys(obj, ['timeline'], [...v1, ...V2_TIMELINE_KEYS]);
  else c.knownKeys(obj, ['timeline'], v1, V2_TIMELINE_KEYS);
  const fps = obj.has('fps') ? c.number(obj.get('fps'), ['timeline', 'fps'], 'a positive number of frames per second', (x) => x > 0) : tl.fps;
  const start = obj.has('start') ? c.integer(obj.get('start'), ['timeline', 'start']) : tl.start;
  const end = obj.has('end') ? c.integer(obj.get('end'), ['timeline', 'end']) : tl.end;
  const mode = obj.has('interpolation') ? c.choice(obj.get('interpolation'), ['timeline', 'interpolation'], 'interpolation', MODES) : tl.interpolation;
  let ordered = true;
  if (start !== undefined && end !== undefined && !(end > start)) {
    const what = end === start ? 'the range is empty' : 'the range is inverted';
    c.add(['timeline', obj.has('end') ? 'end' : 'start'], `${what}: end (${end}) must be greater than start (${start})`);
    ordered = false;
  }
  const timing = version >= 2 ? readTiming(c, obj, ordered ? start : undefined, ordered ? end : undefined) : {};
  return {
    fps: fps ?? tl.fps, start: start ?? tl.start, end: end ?? tl.end, interpolation: mode ?? tl.interpolation,
    loop: timing.loop ?? tl.loop, speed: timing.speed ?? tl.speed, playRange: timing.playRange ?? tl.playRange,
  };
}

/** The version 2 fields of `timeline`, those present and valid. */
function readTiming(c: Checker, obj: JsonObject, start: number | undefined, end: number | undefined): Partial<SceneTimeline> {
  return {
    loop: obj.has('loop') ? readLoop(c, obj.get('loop'), ['timeline', 'loop']) : undefined,
    speed: obj.has('speed') ? readSpeed(c, obj.get('speed'), ['timeline', 'speed']) : undefined,
    playRange: obj.has('playRange') ? readPlayRange(c, obj.get('playRange'), ['timeline', 'playRange'], start, end) : undefined,
  };
}

/**
 * Applies `read` to each element of an optional array field, keeping indices
 * aligned with the file: an element that is not an object gets `empty()`.
 */
export function eachEntry<T>(
  c: Checker, v: Json | undefined, key: string, read: (o: JsonObject, path: PathStep[]) => T, empty: () => T,
): T[] {
  if (v === undefined) return [];
  const list = c.array(v, [key]);
  if (!list) return [];
  return list.map((item, i) => {
    const obj = c.object(item, [key, i]);
    return obj ? read(obj, [key, i]) : empty();
  });
}

/** Reads one declared mesh. */
export function readMesh(c: Checker, o: JsonObject, path: PathStep[]): Partial<MeshDecl> {
  c.knownKeys(o, path, ['name', 'obj', 'primitive']);
  const name = c.name(o.get('name'), [...path, 'name']);
  const hasObj = o.has('obj');
  const hasPrimitive = o.has('primitive');
  if (hasObj === hasPrimitive) {
    c.add(path, `expected exactly one of "obj" (OBJ text) or "primitive", got ${hasObj ? 'both' : 'neither'}`);
    return { name };
  }
  if (hasPrimitive) return { name, obj: null, primitive: c.choice(o.get('primitive'), [...path, 'primitive'], 'primitive', PRIMITIVES) };
  const text = c.string(o.get('obj'), [...path, 'obj'], 'a string of Wavefront OBJ text');
  if (text === undefined) return { name };
  const parsed = parseObj(text);
  if (!parsed.ok) for (const e of parsed.errors) c.add([...path, 'obj'], e);
  return { name, obj: parsed.ok ? text : undefined, primitive: null };
}

/** Reads one material. */
export function readMaterial(c: Checker, o: JsonObject, path: PathStep[]): Partial<Material> {
  c.knownKeys(o, path, ['name', 'color', 'shininess']);
  const shininess = o.has('shininess')
    ? c.number(o.get('shininess'), [...path, 'shininess'], 'a number >= 0', (x) => x >= 0)
    : DEFAULTS.shininess;
  return { name: c.name(o.get('name'), [...path, 'name']), color: c.color(o.get('color'), [...path, 'color']), shininess };
}

const OBJECT_KEYS = ['name', 'parent', 'mesh', 'material', 'matrix', 'keyframes', 'interpolation'];

/** Reads one object and its keyframes (with eases in a version 2 file). */
export function readObject(c: Checker, o: JsonObject, path: PathStep[], version: number): ObjectDraft {
  c.knownKeys(o, path, OBJECT_KEYS);
  const draft: ObjectDraft = {
    name: c.name(o.get('name'), [...path, 'name']),
    parent: c.nullableName(o.get('parent'), [...path, 'parent']),
    mesh: c.nullableName(o.get('mesh'), [...path, 'mesh']),
    material: c.nullableName(o.get('material'), [...path, 'material'], null),
    matrix: c.matrix(o.get('matrix'), [...path, 'matrix']),
    keys: readKeyframes(c, o.get('keyframes'), [...path, 'keyframes'], version),
    interpolation: null,
  };
  const mode = o.get('interpolation');
  const modePath = [...path, 'interpolation'];
  if (typeof mode === 'string') draft.interpolation = c.choice(mode, modePath, 'interpolation', MODES);
  else if (mode !== undefined && mode !== null) draft.interpolation = c.expected(modePath, `null or one of ${MODES.join(', ')}`, mode);
  return draft;
}

function readKeyframes(c: Checker, v: Json | undefined, path: PathStep[], version: number): ObjectDraft['keys'] {
  if (v === undefined) return [];
  const list = c.array(v, path, 'an array of keyframes');
  if (!list) return [];
  const keys: ObjectDraft['keys'] = [];
  const seen = new Map<number, number>();
  list.forEach((item, i) => {
    const o = c.object(item, [...path, i]);
    if (!o) return;
    if (version >= 2) c.knownKeys(o, [...path, i], ['frame', 'matrix', ...V2_KEYFRAME_KEYS]);
    else c.knownKeys(o, [...path, i], ['frame', 'matrix'], V2_KEYFRAME_KEYS);
    const frame = c.integer(o.get('frame'), [...path, i, 'frame']);
    const matrix = c.matrix(o.get('matrix'), [...path, i, 'matrix']);
    const ease = version >= 2 && o.has('ease') ? readEase(c, o.get('ease'), [...path, i, 'ease']) : 'linear';
    if (frame === undefined) return;
    const first = seen.get(frame);
    if (first !== undefined) {
      c.add([...path, i, 'frame'], `duplicate keyframe at frame ${frame} (also keyframes[${first}])`);
      return;
    }
    seen.set(frame, i);
    if (matrix && ease) keys.push({ frame, matrix, ease });
  });
  return keys;
}

/** Reads one camera. */
export function readCamera(c: Checker, o: JsonObject, path: PathStep[]): Partial<Camera> {
  c.knownKeys(o, path, ['name', 'matrix', 'fovY', 'near', 'far']);
  const fovY = c.number(o.get('fovY'), [...path, 'fovY'], 'degrees between 0 and 180 (exclusive)', (x) => x > 0 && x < 180);
  const near = c.number(o.get('near'), [...path, 'near'], 'a positive distance', (x) => x > 0);
  const farValue = o.get('far');
  let far = c.number(farValue, [...path, 'far'], 'a positive distance', (x) => x > 0);
  if (far !== undefined && near !== undefined && !(far > near)) {
    c.add([...path, 'far'], `must be greater than near (${near}), got ${far}`);
    far = undefined;
  }
  return { name: c.name(o.get('name'), [...path, 'name']), matrix: c.matrix(o.get('matrix'), [...path, 'matrix']), fovY, near, far };
}

/** Reads one light. */
export function readLight(c: Checker, o: JsonObject, path: PathStep[]): Partial<Light> {
  c.knownKeys(o, path, ['name', 'position', 'color', 'intensity']);
  return {
    name: c.name(o.get('name'), [...path, 'name']),
    position: c.vec3(o.get('position'), [...path, 'position']),
    color: c.color(o.get('color'), [...path, 'color']),
    intensity: c.number(o.get('intensity'), [...path, 'intensity'], 'a number >= 0', (x) => x >= 0),
  };
}
