// The fast path of the parse worker: scene text -> the packed wire
// (wire.ts) directly, for a file that is valid, with no Timeline built and
// no key matrix copied more than once; the text may arrive in chunks
// (ScenePacker.push), each object read as soon as its text is complete
// (objectsplit.ts), so a download and its parse overlap. The engine's
// JSON.parse reads each object and, at the end, the rest of the file;
// everything but the objects' keyframes is handed, as Json (Maps), to the
// validator parseScene uses (load.ts checkRoot); the keyframes are checked
// and written straight into the wire's key blocks, each object's keys packed
// in place (anim/keys.ts packKeys on a view of its block).
// Invariants: returns null whenever the file might not be valid or might not
// be read exactly as parseScene reads it (then the caller runs parseScene,
// whose errors stay the only ones ever reported); otherwise the wire holds
// what toWire(parseScene(text).scene) holds, bit for bit, whatever the
// chunks, but for the Catmull-Rom and squad fields: the keys are packed
// without them (`tangents: false`; about a fifth of the packing's time, and
// only catmull-rom reads them), and each timeline fills them in, with the
// same numbers, when first evaluated in that mode. It gives up (null) on: text JSON.parse refuses; a repeated key
// (JSON.parse keeps the last silently; found by counting ':' in the text
// against the properties plus the colons inside strings of the parsed tree,
// exact when no string can hold an escaped colon: so in a text with a
// backslash any string holding a colon makes it give up); any problem the
// validator records; any keyframe that is not exactly what parseScene
// accepts; keyframes out of frame order (valid, but parseScene's sorting is
// left to parseScene); an "ease" in a version 1 file; anything thrown.
// Cost: one pass over the text, JSON.parse per object, one polar
// decomposition per key; allocations per object, none per key.
import { copyMatrix } from '../anim/graph';
import { STRIDE, packKeys, packMemo } from '../anim/keys';
import { type Ease, toEase } from '../anim/ease';
import { Checker } from './check';
import type { Json, JsonObject } from './json';
import { ObjectSplitter } from './objectsplit';
import { checkRoot, objectFields, withObjects } from './load';
import { type KeyBlock, type SceneWire, type WireObject, wireTransfer } from './wire';
import { readEase } from './timing';

/** What JSON.parse returns for an object. */
type Raw = Record<string, unknown>;

/** A key with no keyframe field can hold this ease and nothing else. */
const NO_EASE: Ease = 'linear';

/** The wire and the buffers to transfer. */
export type Packed = { wire: SceneWire; transfer: ArrayBuffer[] };

/** The packed wire for valid scene text, or null (see the header: then parseScene decides). */
export function packScene(text: string, fileName: string): Packed | null {
  const p = new ScenePacker();
  p.push(text);
  return p.finish(fileName);
}

/**
 * packScene for text arriving in chunks: each object is read and its keys
 * packed as soon as its text is complete (objectsplit.ts), so most of the
 * work is done by the time the last chunk arrives; finish() reads the rest
 * of the file and checks it all. The result is packScene's for the joined
 * chunks.
 */
export class ScenePacker {
  private readonly tally = new Tally();
  private readonly keys = new KeyArrays();
  private readonly objects: Json[] = [];
  private readonly split = new ObjectSplitter((text) => this.object(text));
  /** Keys written before the file's version is known: whether one has an "ease" (version 2 only). */
  private easeField = false;
  /** Objects without keyframes: their one key's index (its frame is the timeline's start, read last). */
  private readonly unkeyed: number[] = [];

  /** Takes the next chunk of text. */
  push(chunk: string): void {
    try {
      this.split.push(chunk);
    } catch {
      this.split.fail();
    }
  }

  /** The packed wire once every chunk is in, or null. */
  finish(fileName: string): Packed | null {
    try {
      return this.end(fileName);
    } catch {
      return null;
    }
  }

  private object(text: string): void {
    const o: unknown = JSON.parse(text);
    if (!isRaw(o)) return this.split.fail();
    const tally = this.tally;
    let list: unknown = undefined;
    if (Object.hasOwn(o, 'keyframes')) {
      list = o.keyframes;
      tally.props++;
    }
    this.objects.push(tally.object(o, 'keyframes'));
    const keys = this.keys;
    const unkeyed = list === undefined || (Array.isArray(list) && list.length === 0);
    if (!unkeyed && !Array.isArray(list)) return this.split.fail();
    const n = unkeyed ? 1 : (list as unknown[]).length;
    keys.grow(n);
    const first = keys.count - n; // in the file
    if (unkeyed) {
      if (!readMatrix(o.matrix, keys.matrices, first - keys.base)) return this.split.fail();
      this.unkeyed.push(first);
    } else {
      for (let k = 0; k < n; k++) {
        const e = readKey((list as unknown[])[k], keys, first + k, k > 0, tally);
        if (e === null) return this.split.fail();
        if (e === undefined) continue;
        this.easeField = true;
        if (e !== NO_EASE) {
          keys.eases[first + k] = e;
          keys.eased = true;
        }
      }
    }
    keys.pack(first);
  }

  private end(fileName: string): Packed | null {
    const split = this.split;
    const text = split.root();
    if (text === null) return null;
    const raw: unknown = JSON.parse(text);
    if (!isRaw(raw)) return null;
    const tally = this.tally;
    const root = tally.object(raw, 'objects');
    root.set('objects', this.objects);
    tally.props++; // the root's own "objects"
    const c = new Checker();
    const parts = checkRoot(c, root, fileName);
    if (!parts || c.errors.length > 0) return null;
    if (this.easeField && (root.get('version') as number) < 2) return null;
    if (tally.props + tally.colons !== split.colons || (split.backslash && tally.colonInString)) return null;
    const keys = this.keys.done(this.objects.length, this.unkeyed, parts.timeline.start);
    const objects: WireObject[] = parts.objects.map(objectFields);
    const wire: SceneWire = { scene: withObjects(parts, objects), ...keys, tangents: false };
    return { wire, transfer: wireTransfer(wire) };
  }
}

/** Counts what the parsed tree holds that shows as ':' in the text, converting values to Json on the way. */
class Tally {
  /** Properties seen (each has one ':' after its name in the text). */
  props = 0;
  /** Colons inside the strings seen (names and values). */
  colons = 0;
  /** Whether a string seen holds a colon (in a text with escapes it could be an escaped one, not a ':' in the text). */
  colonInString = false;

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
    if (n > 0) this.colonInString = true;
  }
}

/** An empty memo's arrays: packKeys remembers nothing from them. */
const NO_FLIPS = new Uint8Array(0);
const NO_FRAMES = new Float64Array(0);

/** Keys per block of KeyArrays (an object with more keys gets a block of its own). */
const BLOCK = 8192;

/**
 * Every key read so far in wire layout: frames in one array that grows
 * (doubling), matrices and packed data in blocks of BLOCK keys (an
 * object's keys are never split between blocks: packKeys writes them in
 * place) that the wire carries as they are: the key count is unknown until
 * the file is read, and copying blocks into one array would touch all that
 * memory once more.
 */
class KeyArrays {
  /** Keys added, in all blocks. */
  count = 0;
  /** Every key's frame (file index; grows). */
  frames = new Int32Array(1024);
  /** The current block: key j of the file is at j - base in it. */
  matrices = new Float64Array(0);
  data = new Float64Array(0);
  flips = new Uint8Array(0);
  base = 0;
  eases: Ease[] = [];
  eased = false;
  /** The first key of each object. */
  private readonly starts: number[] = [];
  private readonly blocks: { first: number; matrices: Float64Array; data: Float64Array; flips: Uint8Array }[] = [];
  private readonly scratch = new Scratch();
  /** Where packKeys reports each object's flips (emptied before each object, so it recalls nothing). */
  private readonly memo = packMemo();

  /** Makes room for an object of n keys at index count (in the current block or a new one). */
  grow(n: number): void {
    const need = this.count + n;
    if (need > this.frames.length) {
      const frames = new Int32Array(Math.max(need, 2 * this.frames.length));
      frames.set(this.frames);
      this.frames = frames;
    }
    if (need - this.base > this.matrices.length / 16) {
      const size = Math.max(n, BLOCK);
      this.base = this.count;
      this.matrices = new Float64Array(16 * size);
      this.data = new Float64Array(STRIDE * size);
      this.flips = new Uint8Array(size);
      this.blocks.push({ first: this.base, matrices: this.matrices, data: this.data, flips: this.flips });
    }
    this.starts.push(this.count);
    for (let k = 0; k < n; k++) this.eases.push(NO_EASE);
    this.count = need;
  }

  /** Packs the keys of the object whose first key is `first` (the last one added). */
  pack(first: number): void {
    const count = this.count - first, a = first - this.base;
    const frames = this.scratch.frames(this.frames, first, count);
    const view = this.data.subarray(STRIDE * a, STRIDE * (a + count));
    const memo = this.memo;
    memo.flips = NO_FLIPS;
    memo.frames = NO_FRAMES;
    const data = packKeys(view, frames, this.scratch.matrices(this.matrices, a, count), memo, false); // no tangents: see the header
    if (data !== view) view.set(data);
    this.flips.set(memo.flips, a);
  }

  /** The wire's key arrays; the objects without keyframes (file key indices) get their key at `start`. */
  done(objects: number, unkeyed: readonly number[], start: number): Pick<SceneWire, 'keyStart' | 'keyFrames' | 'keyEases' | 'keyBlocks'> {
    const n = this.count;
    const keyStart = new Int32Array(objects + 1);
    keyStart.set(this.starts);
    keyStart[objects] = n;
    const keyFrames = this.frames.slice(0, n);
    for (const k of unkeyed) keyFrames[k] = start;
    const keyBlocks: KeyBlock[] = this.blocks.map((b, i) => {
      const count = (i + 1 < this.blocks.length ? this.blocks[i + 1].first : n) - b.first;
      if (i + 1 < this.blocks.length) return { ...b, count };
      return { first: b.first, count, matrices: b.matrices.slice(0, 16 * count), data: b.data.slice(0, STRIDE * count), flips: b.flips.slice(0, count) }; // the last block trimmed: a small file sends no spare room
    });
    return { keyStart, keyFrames, keyEases: this.eased ? this.eases : null, keyBlocks };
  }
}

/** Reads 16 finite numbers with last row 0 0 0 1 into key j's matrix, stored affine (as Checker.matrix, then a Timeline, would). */
function readMatrix(m: unknown, out: Float64Array, j: number): boolean {
  if (!Array.isArray(m) || m.length !== 16) return false;
  const b = 16 * j;
  for (let i = 0; i < 16; i++) {
    const x: unknown = m[i];
    if (typeof x !== 'number' || !Number.isFinite(x)) return false;
    out[b + i] = x;
  }
  if (out[b + 3] !== 0 || out[b + 7] !== 0 || out[b + 11] !== 0 || out[b + 15] !== 1) return false;
  affine(out, b);
  return true;
}

/**
 * Checks keyframe `o` (written as key j of the file) exactly as sections.ts readKeyframes
 * would accept it, with a frame after key j - 1's when `after`; writes its
 * frame and matrix; returns its ease as a Timeline keeps it (undefined when
 * it has no "ease" field, allowed in version 2 only), or null.
 */
function readKey(o: unknown, keys: KeyArrays, j: number, after: boolean, tally: Tally): Ease | undefined | null {
  if (!isRaw(o)) return null;
  let fields = 0;
  for (const key in o) {
    if (key !== 'frame' && key !== 'matrix' && key !== 'ease') return null;
    fields++;
  }
  tally.props += fields;
  const frame = o.frame;
  if (typeof frame !== 'number' || !Number.isInteger(frame) || frame > 0x7fffffff || frame < -0x80000000) return null;
  if (after && !(frame > keys.frames[j - 1])) return null;
  keys.frames[j] = frame;
  if (!readMatrix(o.matrix, keys.matrices, j - keys.base)) return null;
  if (!('ease' in o)) return undefined;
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
    for (let k = 0; k < count; k++) copyMatrix(this.pool[k], 0, keyMatrices, 16 * (a + k));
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
