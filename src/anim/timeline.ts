// A keyframe timeline: the original framework's sorted set of (frame, 4x4
// matrix) keys, each with the ease of the segment leaving it (ease.ts), plus
// the evaluation of any real-valued frame in any mode.
// Invariants: keys are sorted by strictly increasing integer frame, each
// matrix affine (last row 0 0 0 1), each ease valid (linear by default);
// there is always at least one key (removing the last one is refused);
// `version` grows on every edit (once per replaceKeys). The keys'
// decompositions, spline data and eases (keys.ts) are packed once after an
// edit (on the next evaluation), never per frame; a key whose matrix is
// unchanged keeps its decomposition (and, with the same neighbours, its
// tangents) across an edit (packKeys' memo), so moving keys in time costs
// no polar decompositions; a drag's live preview (retime.ts, which reads and
// installs the private packing fields below, so the first load carries none
// of it) goes further and re-derives only what the new order changes. A timeline whose keys are
// all linear takes exactly the code path of version 1 (bit-identical output).
// Cost: set/remove O(n) (array insert plus re-packing the keys); replaceKeys
// O(n log n); evaluate O(1) for sequential playback through a cached cursor,
// O(log n) after a seek, then, for an eased key, the bezier solve (a few
// Newton steps), then one small kernel per mode; no allocation.
import type { Mode } from './mode';
import { M, STRIDE, fillTangents, memoDescribes, packKeys, packMemo } from './keys';
import { type Segment, runKernel } from './kernels';
import { type Ease, HOLD_CURVE, LINEAR_CURVE, packEases, toEase } from './ease';
import { bezierEaseAt } from '../math';
import { copyMatrix } from './graph';

/**
 * A frame held in an object. Hot loops (the engine) pass frames this way:
 * handing a fractional number to a function the JIT does not inline boxes
 * it, one allocation per call; a field read allocates nothing.
 */
export interface FrameRef {
  frame: number;
}

/** One keyframe as given to a Timeline; `ease` defaults to linear. */
export interface KeyInput {
  frame: number;
  matrix: ArrayLike<number>;
  ease?: Ease;
}

/** One keyframe as a Timeline hands it out (copies). */
export interface Key {
  frame: number;
  matrix: Float64Array;
  ease: Ease;
}

/** Bound once: under Node's CommonJS transform each call through an import binding is a getter call. */
const run = runKernel;
const ease = bezierEaseAt;
const segment: Segment = { a: 0, b: 0, h: 0, t: 0 };
const at: FrameRef = { frame: 0 };

/** Keyframes of one object, sorted by frame; evaluates any frame in any mode. */
export class Timeline {
  /** Grows by one on every successful edit of any timeline: the engine's idle updates check this one number. */
  static edits = 0;
  /** Grows by one on every successful edit; the engine watches it. */
  version = 0;
  /**
   * After evaluate(): the index of the key whose matrix was returned as is
   * (a hold, an exact key frame, or step mode), or -1 for an in-between.
   * Two evaluations with the same held key and no edit give the same matrix.
   */
  heldKey = 0;
  // anim/retime.ts reads and writes keyFrames, matrices, eases, data, memo,
  // easeCurves, anyEase, stale, tangents, prepare() and edited() by name (its TimelineState).
  private keyFrames: number[] = [];
  private matrices: Float64Array[] = [];
  private eases: Ease[] = [];
  private data: Float64Array = new Float64Array(0);
  /** What packKeys keeps of the last packing (lets it reuse decompositions and tangents). */
  private readonly memo = packMemo();
  /** Packed eases (ease.ts packEases: a marker or a shared prepared curve per key), filled only when some key is eased. */
  private easeCurves: Float64Array[] = [];
  /** The key whose ease `curve` holds (-1: none yet), so sequential playback reads no per-key array. */
  private curveKey = -1;
  private curve: Float64Array = LINEAR_CURVE;
  private cursor = 0;
  private stale = true;
  /** Whether any key has an ease other than linear (set when packing). */
  private anyEase = false;
  /** Whether `data` holds the Catmull-Rom and squad fields (an adopted packing may leave them: keys.ts fillTangents). */
  private tangents = true;

  /**
   * Builds a timeline from at least one key (as replaceKeys: a repeated frame
   * keeps the last one). Throws RangeError for bad keys.
   */
  constructor(keys: Iterable<KeyInput>) {
    if (keys === ADOPTING) return; // adopt() sets the keys; the fields above give it the same shape
    this.replaceKeys(keys);
    this.version = 0;
  }

  /**
   * A timeline over keys that were already checked and packed (by another
   * Timeline of the same keys, e.g. on a worker): `frames` increasing
   * integers, one affine `matrices[k]` and ease per key, `data` the packKeys
   * output for them (packedData() of the original), `flips` its
   * packedFlips(). Adopts the arrays as they are (no copy, no
   * decomposition); evaluation is bit-identical to a timeline built from the
   * keys, and so is every later edit's packing, which (with the flips)
   * re-decomposes only the keys whose matrices it changed. `tangents`
   * false: `data` was packed without the Catmull-Rom and squad fields
   * (packKeys' `tangents`), filled in when first needed.
   */
  static adopt(frames: number[], matrices: Float64Array[], eases: Ease[], data: Float64Array, flips?: Uint8Array, tangents = true): Timeline {
    const t = new Timeline(ADOPTING); // same shape as every timeline; checks, copies and packs nothing
    t.keyFrames = frames;
    t.matrices = matrices;
    t.eases = eases;
    t.data = data;
    if (flips && flips.length === frames.length) {
      t.memo.flips = flips;
      t.memo.frames = new Float64Array(frames);
    }
    t.anyEase = t.eased;
    if (t.anyEase) t.easeCurves = packEases(t.easeCurves, eases);
    t.curveKey = -1;
    t.stale = false;
    t.tangents = tangents;
    return t;
  }

  /** Fills in the Catmull-Rom and squad fields of an adopted packing that left them out (catmull-rom reads them). */
  ensureTangents(): void {
    if (this.tangents) return;
    if (this.stale) return this.prepare(); // a repack writes every field
    fillTangents(this.data, this.keyFrames);
    this.tangents = true;
  }

  /** The packed key data (keys.ts layout, STRIDE numbers per key), packing first if needed; do not write. */
  packedData(): Float64Array {
    if (this.stale) this.prepare();
    this.ensureTangents();
    return this.data;
  }

  /** Per key of packedData(): 1 where packing negated its quaternion to align it (what adopt takes back); do not write. */
  packedFlips(): Uint8Array {
    if (this.stale || this.memo.flips.length !== this.keyFrames.length) this.prepare(); // adopted without flips: pack once to know them
    return this.memo.flips;
  }

  /** Number of keys (at least 1). */
  get size(): number {
    return this.keyFrames.length;
  }

  /** Frame of the first key. */
  get firstFrame(): number {
    return this.keyFrames[0];
  }

  /** Frame of the last key. */
  get lastFrame(): number {
    return this.keyFrames[this.keyFrames.length - 1];
  }

  /**
   * Adds a key at an integer frame, or replaces the matrix of the key already
   * there. Keys are affine transforms: the last row is stored as 0 0 0 1 (so
   * rounding noise from an inverse cannot make a scene file unloadable).
   * `ease` sets the key's ease; omitted, a new key is linear and a replaced
   * key keeps its ease. Throws RangeError for a fractional frame, not 16
   * numbers or a bad ease (and then changes nothing).
   */
  set(frame: number, matrix: ArrayLike<number>, ease?: Ease): void {
    checkKey(frame, matrix);
    const e = ease === undefined ? undefined : toEase(ease);
    const i = this.search(frame);
    const m = new Float64Array(matrix); // never written in place: a RetimeBase may share the old one
    if (i < this.keyFrames.length && this.keyFrames[i] === frame) {
      this.matrices[i] = m;
      if (e !== undefined) this.eases[i] = e;
    } else {
      this.keyFrames.splice(i, 0, frame);
      this.matrices.splice(i, 0, m);
      this.eases.splice(i, 0, e ?? 'linear');
    }
    affine(m);
    this.edited();
  }

  /**
   * Replaces every key at once (for dope-sheet drags and pastes of many keys):
   * sorts once, a repeated frame keeps the last entry, `version` grows by one.
   * Throws RangeError (changing nothing) for no keys or any bad key.
   */
  replaceKeys(keys: Iterable<KeyInput>): void {
    const list: Key[] = [];
    let sorted = true;
    for (const k of keys) {
      checkKey(k.frame, k.matrix);
      const ease = k.ease === undefined || k.ease === 'linear' ? 'linear' : toEase(k.ease);
      if (list.length > 0 && list[list.length - 1].frame >= k.frame) sorted = false;
      list.push({ frame: k.frame, matrix: affine(new Float64Array(k.matrix)), ease });
    }
    if (list.length === 0) throw new RangeError('a timeline needs at least one keyframe');
    const kept = sorted ? list : dedupe(list);
    this.keyFrames = kept.map((k) => k.frame);
    this.matrices = kept.map((k) => k.matrix);
    this.eases = kept.map((k) => k.ease);
    this.edited();
  }

  /** Removes the key at `frame`; refuses (returns false) when there is none or it is the last one. */
  remove(frame: number): boolean {
    if (this.keyFrames.length <= 1) return false;
    const i = this.search(frame);
    if (i >= this.keyFrames.length || this.keyFrames[i] !== frame) return false;
    this.keyFrames.splice(i, 1);
    this.matrices.splice(i, 1);
    this.eases.splice(i, 1);
    this.edited();
    return true;
  }

  /** The ease of the key at `frame`, or null when there is no key there. */
  easeAt(frame: number): Ease | null {
    const i = this.indexOf(frame);
    return i >= 0 ? this.eases[i] : null;
  }

  /**
   * Sets the ease of the key at `frame`; returns false (changing nothing) when
   * there is no key there. Throws RangeError for a bad ease.
   */
  setEase(frame: number, ease: Ease): boolean {
    const e = toEase(ease);
    const i = this.indexOf(frame);
    if (i < 0) return false;
    this.eases[i] = e;
    this.edited();
    return true;
  }

  /** Every key in frame order, as copies: { frame, matrix, ease }. */
  keys(): Key[] {
    return this.keyFrames.map((frame, i) => ({ frame, matrix: new Float64Array(this.matrices[i]), ease: this.eases[i] }));
  }

  /** Whether any key has an ease other than linear (a version 2 scene). */
  get eased(): boolean {
    return this.eases.some((e) => e !== 'linear');
  }

  /** The key frames in increasing order (a new array). */
  frames(): number[] {
    return this.keyFrames.slice();
  }

  /** Whether a key sits exactly at `frame`. */
  has(frame: number): boolean {
    return this.indexOf(frame) >= 0;
  }

  /** A copy of the key's matrix at `frame`, or null when there is no key there. */
  matrixAt(frame: number): Float64Array | null {
    const i = this.indexOf(frame);
    return i >= 0 ? new Float64Array(this.matrices[i]) : null;
  }

  /** Frame of the nearest key strictly before `frame`, or null. */
  prevKey(frame: number): number | null {
    const i = this.search(frame);
    return i > 0 ? this.keyFrames[i - 1] : null;
  }

  /** Frame of the nearest key strictly after `frame`, or null. */
  nextKey(frame: number): number | null {
    let i = this.search(frame);
    if (i < this.keyFrames.length && this.keyFrames[i] <= frame) i++;
    return i < this.keyFrames.length ? this.keyFrames[i] : null;
  }

  /**
   * Writes the local matrix at a real-valued `frame` into `out` and returns it.
   * Before the first key it holds the first key's matrix, after the last the
   * last's; exactly on a key it returns that key's matrix in every mode.
   */
  evaluate(out: Float64Array, frame: number, mode: Mode): Float64Array {
    at.frame = frame;
    return this.evaluateAt(out, at, mode);
  }

  /** evaluate() with the frame read from `ref.frame` (allocation-free in hot loops). */
  evaluateAt(out: Float64Array, ref: FrameRef, mode: Mode): Float64Array {
    if (this.stale) this.prepare();
    const frame = ref.frame;
    const frames = this.keyFrames;
    const last = frames.length - 1;
    if (!(frame > frames[0])) return this.hold(out, 0);
    if (frame >= frames[last]) return this.hold(out, last);
    const k = this.locate(ref);
    // step holds the segment's first key: its matrix, copied as the step kernel would.
    if (frame === frames[k] || mode === 'step') return this.hold(out, k);
    const seg = segment;
    seg.a = k * STRIDE;
    seg.b = seg.a + STRIDE;
    seg.h = frames[k + 1] - frames[k];
    seg.t = (frame - frames[k]) / seg.h;
    let over = false;
    if (this.anyEase) {
      if (k !== this.curveKey) {
        this.curveKey = k;
        this.curve = this.easeCurves[k];
      }
      const curve = this.curve;
      if (curve === HOLD_CURVE) return this.hold(out, k);
      if (curve !== LINEAR_CURVE) {
        ease(seg, curve, 0);
        over = !(seg.t >= 0 && seg.t <= 1);
      }
    }
    if (!this.tangents && mode === 'catmull-rom') this.ensureTangents();
    run(out, this.data, seg, mode, over);
    this.heldKey = -1;
    return out;
  }

  /**
   * For the engine's playback path, after an evaluateAt that found an
   * in-between (not a hold, an exact key frame or step mode): writes that
   * segment's first and last frame, their distance and its packed offset
   * (k·STRIDE) into span[o..o+4), its packed ease (LINEAR_CURVE when linear)
   * into curves[i], and returns the packed data; otherwise returns null.
   * While the frame stays strictly inside the span and the timeline's
   * version does not change, the engine evaluates it with evaluateAt's own
   * operations (bit-identical) without the search.
   */
  playbackSpan(span: Float64Array, o: number, curves: Float64Array[], i: number): Float64Array | null {
    if (this.heldKey !== -1 || this.stale) return null;
    const k = this.cursor;
    const frames = this.keyFrames;
    span[o] = frames[k];
    span[o + 1] = frames[k + 1];
    span[o + 2] = frames[k + 1] - frames[k];
    span[o + 3] = k * STRIDE;
    curves[i] = this.anyEase ? this.easeCurves[k] : LINEAR_CURVE;
    return this.data;
  }

  /** Copies key k's matrix into out. */
  private hold(out: Float64Array, k: number): Float64Array {
    this.heldKey = k;
    copyMatrix(out, 0, this.data, k * STRIDE + M);
    return out;
  }

  /** Index of the segment [k, k+1) holding the frame, for frames[0] < frame < frames[last]. */
  private locate(ref: FrameRef): number {
    const frame = ref.frame;
    const frames = this.keyFrames;
    let k = this.cursor;
    if (k < frames.length - 1 && frames[k] <= frame) {
      if (frame < frames[k + 1]) return k;
      if (k + 2 < frames.length && frame < frames[k + 2]) return (this.cursor = k + 1);
    }
    k = this.search(frame);
    if (k === frames.length || frames[k] > frame) k--;
    return (this.cursor = k);
  }

  /** First index whose frame is >= `frame` (binary search). */
  private search(frame: number): number {
    const frames = this.keyFrames;
    let lo = 0;
    let hi = frames.length;
    while (lo < hi) {
      const mid = (lo + hi) >>> 1;
      if (frames[mid] < frame) lo = mid + 1;
      else hi = mid;
    }
    return lo;
  }

  /** Index of the key at exactly `frame`, or -1. */
  private indexOf(frame: number): number {
    const i = this.search(frame);
    return i < this.keyFrames.length && this.keyFrames[i] === frame ? i : -1;
  }

  private edited(): void {
    this.version++;
    Timeline.edits++;
    this.stale = true;
    this.curveKey = -1;
    if (this.cursor >= this.keyFrames.length - 1) this.cursor = 0;
  }

  private prepare(): void {
    // A packing without tangents is completed first when the repack will reuse its fields (the memo
    // describes it: its frames are the old keys'); else the repack is fresh and writes them all.
    if (!this.tangents) {
      if (memoDescribes(this.data, this.memo)) fillTangents(this.data, this.memo.frames);
      this.tangents = true;
    }
    this.data = packKeys(this.data, this.keyFrames, this.matrices, this.memo);
    this.anyEase = this.eased;
    if (this.anyEase) this.easeCurves = packEases(this.easeCurves, this.eases);
    this.curveKey = -1;
    this.stale = false;
  }
}

/** The constructor's argument from adopt(): build the fields only (adopt fills them). */
const ADOPTING: Iterable<KeyInput> = [];

/** Keys sorted by frame; of keys with the same frame the last one given stays. */
function dedupe(list: Key[]): Key[] {
  const order = list.map((_, i) => i).sort((a, b) => list[a].frame - list[b].frame || b - a);
  return order.filter((i, j) => j === 0 || list[order[j - 1]].frame !== list[i].frame).map((i) => list[i]);
}

/** Throws RangeError unless the frame is an integer and the matrix has 16 numbers. */
function checkKey(frame: number, matrix: ArrayLike<number>): void {
  if (!Number.isInteger(frame)) throw new RangeError(`keyframe frames are integers, got ${frame}`);
  if (matrix.length !== 16) throw new RangeError(`a keyframe matrix has 16 numbers, got ${matrix.length}`);
}

/** Stores the last row as 0 0 0 1; returns m. */
function affine(m: Float64Array): Float64Array {
  m[3] = m[7] = m[11] = 0;
  m[15] = 1;
  return m;
}
