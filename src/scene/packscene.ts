// The fast path of the parse worker: scene text -> the packed wire
// (wire.ts) directly, for a file that is valid, with no Timeline built and
// no key matrix copied more than once. The engine's JSON.parse reads the
// text; everything but the objects' keyframes is handed, as Json (Maps),
// to the validator parseScene uses (load.ts checkRoot); the keyframes are
// checked and written straight into the wire's typed arrays, each object's
// keys packed in place (anim/keys.ts packKeys on a view of keyData).
// Invariants: returns null whenever the file might not be valid or might not
// be read exactly as parseScene reads it (then the caller runs parseScene,
// whose errors stay the only ones ever reported); otherwise the wire equals
// toWire(parseScene(text).scene) bit for bit. It gives up (null) on: text
// JSON.parse refuses; a repeated key (JSON.parse keeps the last silently;
// found by counting ':' in the text against the properties plus the colons
// inside strings of the parsed tree, exact when no string can hold an
// escaped colon: so in a text with a backslash any string holding a colon
// makes it give up); any problem the validator records, any keyframe that is not
// exactly what parseScene accepts, keyframes out of frame order (valid, but
// parseScene's sorting is left to parseScene), or anything thrown.
// Cost: one JSON.parse, one pass over the parsed tree, one polar
// decomposition per key; allocations per object, none per key.
import { STRIDE, packKeys } from '../anim/keys';
import { type Ease, toEase } from '../anim/ease';
import { Checker } from './check';
import type { Json, JsonObject } from './json';
import { checkRoot, objectFields, withObjects } from './load';
import type { SceneWire, WireObject } from './wire';
import { readEase } from './timing';

/** What JSON.parse returns for an object. */
type Raw = Record<string, unknown>;

/** A key with no keyframe field can hold this ease and nothing else. */
const NO_EASE: Ease = 'linear';

/** The packed wire for valid scene text, or null (see the header: then parseScene decides). */
export function packScene(text: string, fileName: string): { wire: SceneWire; transfer: ArrayBuffer[] } | null {
  try {
    return pack(text, fileName);
  } catch {
    return null;
  }
}

function pack(text: string, fileName: string): { wire: SceneWire; transfer: ArrayBuffer[] } | null {
  let raw: unknown;
  try {
    raw = JSON.parse(text.charCodeAt(0) === 0xfeff ? text.slice(1) : text);
  } catch {
    return null;
  }
  if (!isRaw(raw)) return null;
  const tally = new Tally(text.indexOf('\\') >= 0);
  const rawObjects = raw.objects;
  if (!Array.isArray(rawObjects)) return null; // objects is required and an array (else parseScene reports it)
  const keyframes: unknown[] = new Array(rawObjects.length);
  const root = tally.object(raw, 'objects');
  root.set('objects', rawObjects.map((o, i) => {
    if (!isRaw(o)) return tally.json(o);
    if (Object.hasOwn(o, 'keyframes')) {
      keyframes[i] = o.keyframes;
      tally.props++;
    }
    return tally.object(o, 'keyframes');
  }));
  tally.props++; // root's own "objects"
  const c = new Checker();
  const parts = checkRoot(c, root, fileName);
  if (!parts || c.errors.length > 0) return null;
  const version = root.get('version') as number;
  const keys = packKeyframes(parts.objects.map((o) => o.matrix as Float64Array), keyframes, parts.timeline.start, version, tally);
  if (!keys || tally.unsure || tally.props + tally.colons !== countColons(text)) return null;
  const objects: WireObject[] = parts.objects.map(objectFields);
  const wire: SceneWire = { scene: withObjects(parts, objects), ...keys };
  return { wire, transfer: [keys.keyStart.buffer, keys.keyFrames.buffer, keys.keyMatrices.buffer, keys.keyData.buffer] as ArrayBuffer[] };
}

/** Counts what the parsed tree holds that shows as ':' in the text, converting values to Json on the way. */
class Tally {
  /** Properties seen (each has one ':' after its name in the text). */
  props = 0;
  /** Colons inside the strings seen (names and values). */
  colons = 0;
  /** Set when a string holds a colon in a text with escapes (one could be an escaped colon, not in the text as ':'). */
  unsure = false;

  /** `escapes`: whether the text holds a backslash. */
  constructor(private readonly escapes: boolean) {}

  /** A Json value for a parsed one (objects as Maps). */
  json(v: unknown): Json {
    if (typeof v === 'string') {
      this.see(v);
      return v;
    }
    if (Array.isArray(v)) return v.map((x) => this.json(x));
    if (isRaw(v)) return this.object(v);
    return v as Json;
  }

  /** A parsed object as a Map, leaving out the field `skip` (neither converted nor counted). */
  object(o: Raw, skip?: string): JsonObject {
    const map: JsonObject = new Map();
    for (const key of Object.keys(o)) {
      if (key === skip) continue;
      this.props++;
      this.see(key);
      map.set(key, this.json(o[key]));
    }
    return map;
  }

  private see(s: string): void {
    const n = countColons(s);
    this.colons += n;
    if (n > 0 && this.escapes) this.unsure = true;
  }
}

/** The keys of every object in wire layout, or null when any keyframe is not plainly valid and in order. */
function packKeyframes(
  matrices: Float64Array[], lists: unknown[], start: number, version: number, tally: Tally,
): Pick<SceneWire, 'keyStart' | 'keyFrames' | 'keyMatrices' | 'keyEases' | 'keyData'> | null {
  const n = lists.length;
  const keyStart = new Int32Array(n + 1);
  for (let i = 0; i < n; i++) {
    const list = lists[i];
    if (list !== undefined && !Array.isArray(list)) return null;
    keyStart[i + 1] = keyStart[i] + Math.max(1, list === undefined ? 0 : list.length);
  }
  const total = keyStart[n];
  const keyFrames = new Int32Array(total);
  const keyMatrices = new Float64Array(16 * total);
  const keyData = new Float64Array(STRIDE * total);
  const eases: Ease[] = new Array<Ease>(total).fill(NO_EASE);
  const scratch = new Scratch();
  let eased = false;
  for (let i = 0; i < n; i++) {
    const a = keyStart[i], count = keyStart[i + 1] - a;
    const list = lists[i] as unknown[] | undefined;
    if (list === undefined || list.length === 0) {
      keyFrames[a] = start;
      keyMatrices.set(matrices[i], 16 * a);
      affine(keyMatrices, 16 * a);
    } else {
      for (let k = 0; k < count; k++) {
        const e = readKey(list[k], keyFrames, keyMatrices, a + k, k > 0, version, tally);
        if (e === null) return null;
        if (e !== NO_EASE) {
          eases[a + k] = e;
          eased = true;
        }
      }
    }
    const frames = scratch.frames(keyFrames, a, count);
    const view = keyData.subarray(STRIDE * a, STRIDE * (a + count));
    const data = packKeys(view, frames, scratch.matrices(keyMatrices, a, count));
    if (data !== view) view.set(data);
  }
  return { keyStart, keyFrames, keyMatrices, keyEases: eased ? eases : null, keyData };
}

/**
 * Checks keyframe `o` (written as key j) exactly as sections.ts readKeyframes
 * would accept it, with a frame after key j - 1's when `after`; writes its
 * frame and affine matrix; returns its ease as a Timeline keeps it, or null.
 */
function readKey(o: unknown, frames: Int32Array, out: Float64Array, j: number, after: boolean, version: number, tally: Tally): Ease | null {
  if (!isRaw(o)) return null;
  let fields = 0;
  for (const key in o) {
    if (key !== 'frame' && key !== 'matrix' && !(key === 'ease' && version >= 2)) return null;
    fields++;
  }
  tally.props += fields;
  const frame = o.frame;
  if (typeof frame !== 'number' || !Number.isInteger(frame) || frame > 0x7fffffff || frame < -0x80000000) return null;
  if (after && !(frame > frames[j - 1])) return null;
  frames[j] = frame;
  const m = o.matrix;
  if (!Array.isArray(m) || m.length !== 16) return null;
  const b = 16 * j;
  for (let i = 0; i < 16; i++) {
    const x: unknown = m[i];
    if (typeof x !== 'number' || !Number.isFinite(x)) return null;
    out[b + i] = x;
  }
  if (out[b + 3] !== 0 || out[b + 7] !== 0 || out[b + 11] !== 0 || out[b + 15] !== 1) return null;
  affine(out, b);
  if (!('ease' in o)) return NO_EASE;
  const c = new Checker();
  const ease = readEase(c, tally.json(o.ease), []);
  if (ease === undefined || c.errors.length > 0) return null;
  return ease === 'linear' ? NO_EASE : toEase(ease);
}

/** Per-object arrays handed to packKeys, reused from object to object (packKeys keeps neither). */
class Scratch {
  private readonly pool: Float64Array[] = [];

  /** Frames a .. a + count - 1 as a new array of exactly `count` (packKeys reads its length). */
  frames(keyFrames: Int32Array, a: number, count: number): number[] {
    const out: number[] = new Array(count);
    for (let k = 0; k < count; k++) out[k] = keyFrames[a + k];
    return out;
  }

  /** Matrices a .. a + count - 1, copied into pooled arrays (a list of exactly `count`). */
  matrices(keyMatrices: Float64Array, a: number, count: number): Float64Array[] {
    while (this.pool.length < count) this.pool.push(new Float64Array(16));
    for (let k = 0; k < count; k++) {
      const m = this.pool[k];
      for (let i = 0, o = 16 * (a + k); i < 16; i++) m[i] = keyMatrices[o + i];
    }
    return this.pool.length === count ? this.pool : this.pool.slice(0, count);
  }
}

/** Stores the last row as 0 0 0 1 (as a Timeline stores a key: -0 becomes 0). */
function affine(m: Float64Array, o: number): void {
  m[o + 3] = m[o + 7] = m[o + 11] = 0;
  m[o + 15] = 1;
}

function isRaw(v: unknown): v is Raw {
  return typeof v === 'object' && v !== null && !Array.isArray(v);
}

function countColons(s: string): number {
  let n = 0;
  for (let i = s.indexOf(':'); i >= 0; i = s.indexOf(':', i + 1)) n++;
  return n;
}
