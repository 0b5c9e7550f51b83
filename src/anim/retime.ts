// Frames-only retiming of a timeline's keys (a dope-sheet drag's live
// preview): the keys and their packing are frozen once at the press (a
// RetimeBase); each pointer move then says which base
// keys stay, in which order, at which frames, and retime writes the packing
// of that key list into the timeline
// by copying each key's packed data (decomposition, matrix, tangents, arcs,
// packed ease) from the base and re-deriving only what depends on the new
// order: the quaternion's sign alignment, and the tangents, squad points and
// arcs of keys whose neighbours, their distances in frames or their aligned
// quaternions differ from the base's.
// Invariants: the output is exactly (bit for bit) what packKeys and
// packEases give for the same keys from scratch (tests/anim/repack.test.ts);
// the base is never written; the retimed keys and packing live in the
// base's work arrays (the timeline adopts them; views of `count` keys), so a
// move allocates no key lists and no buffers. Only the dope sheet imports
// this module, so it stays out of the studio's first load.
// Cost: O(count) copies of STRIDE numbers plus one tangent and arc solve per
// key whose neighbourhood changed (a block of moved keys: its keys and the
// two around each end); no polar decomposition.
import type { Ease } from './ease';
import { ARC, Q, QIN, QOUT, STRIDE, align, packArc, packSingle, packTangents, type PackMemo } from './keys';
import type { Timeline } from './timeline';

/**
 * The Timeline's private packing state, by name (timeline.ts keeps these
 * names): read and installed here rather than through methods, so the
 * studio's first load (which has Timeline) carries none of the retiming.
 * The property tests (tests/anim/repack.test.ts) fail if a name drifts.
 */
interface TimelineState {
  keyFrames: number[];
  matrices: Float64Array[];
  eases: Ease[];
  data: Float64Array;
  readonly memo: PackMemo;
  easeCurves: Float64Array[];
  anyEase: boolean;
  stale: boolean;
  tangents: boolean;
  prepare(): void;
  edited(): void;
}

const state = (t: Timeline) => t as unknown as TimelineState;

/** A timeline's keys and packing at one moment, to retime from; never written after it is made. */
export interface RetimeBase {
  /** The keys' frames, increasing. */
  readonly frames: readonly number[];
  readonly matrices: readonly Float64Array[];
  readonly eases: readonly Ease[];
  /** packKeys' output for the keys (quaternions aligned). */
  readonly data: Float64Array;
  /** Per key: whether alignment negated its quaternion in `data`. */
  readonly flips: Uint8Array;
  /** packEases' output for the keys, or empty when every key is linear. */
  readonly easeCurves: readonly Float64Array[];
  /** What a retimed timeline holds (capacity: every key); the timeline adopts it. */
  readonly work: RetimeWork;
}

/** The arrays a retimed timeline is given, sized for every base key. */
export interface RetimeWork {
  readonly keyFrames: number[];
  readonly matrices: Float64Array[];
  readonly eases: Ease[];
  readonly data: Float64Array;
  readonly flips: Uint8Array;
  readonly frames: Float64Array;
  readonly easeCurves: Float64Array[];
}

/**
 * Freezes a timeline's keys and packing (packing first if needed; after
 * Timeline.adopt that is one polar decomposition per key, once). O(keys) copy.
 */
export function retimeBase(t: Timeline): RetimeBase {
  t.ensureTangents(); // the base's tangents and squad points are copied into every retimed packing
  const p = state(t);
  if (p.stale || p.memo.flips.length !== p.keyFrames.length) p.prepare();
  const n = p.keyFrames.length;
  const easeCurves = p.anyEase ? p.easeCurves.slice(0, n) : [];
  const work: RetimeWork = {
    keyFrames: [], matrices: [], eases: [],
    data: new Float64Array(n * STRIDE), flips: new Uint8Array(n), frames: new Float64Array(n), easeCurves: easeCurves.slice(),
  };
  return { frames: p.keyFrames.slice(), matrices: p.matrices.slice(), eases: p.eases.slice(), data: p.data.slice(0, n * STRIDE), flips: p.memo.flips.slice(0, n), easeCurves, work };
}

/**
 * Sets t's keys to the base's keys order[0..count) at frames[0..count)
 * (strictly increasing integers; each key keeps its matrix and ease), as one
 * edit, without decomposing anything or allocating key lists: the packing is
 * copied from the base and re-derived only where neighbours or spacing
 * changed, bit-identical to a timeline built from those keys. `base` should
 * be t's (any base works: t takes its keys). Throws RangeError (changing
 * nothing) for a bad order or frames.
 */
export function retime(t: Timeline, base: RetimeBase, order: ArrayLike<number>, frames: ArrayLike<number>, count: number): void {
  checkRetime(base, order, frames, count);
  packRetimed(base, order, frames, count);
  const w = base.work;
  const kf = w.keyFrames, ms = w.matrices, es = w.eases;
  if (kf.length > count) kf.length = ms.length = es.length = count;
  let eased = false;
  for (let k = 0; k < count; k++) {
    const j = order[k];
    if (k < kf.length) {
      kf[k] = frames[k]; ms[k] = base.matrices[j]; es[k] = base.eases[j];
    } else {
      kf.push(frames[k]); ms.push(base.matrices[j]); es.push(base.eases[j]);
    }
    eased ||= es[k] !== 'linear';
  }
  const s = state(t);
  s.keyFrames = kf;
  s.matrices = ms;
  s.eases = es;
  s.data = w.data.subarray(0, count * STRIDE);
  s.memo.flips = w.flips.subarray(0, count);
  s.memo.frames = w.frames.subarray(0, count);
  s.anyEase = eased;
  if (eased) {
    w.easeCurves.length = count;
    s.easeCurves = w.easeCurves;
  }
  s.edited();
  s.stale = false;
  s.tangents = true;
}

/**
 * Packs base keys order[0..count) at frames[0..count) into base.work's
 * data, flips, frames and easeCurves (the first `count` keys of each).
 */
function packRetimed(base: RetimeBase, order: ArrayLike<number>, frames: ArrayLike<number>, count: number): void {
  const { data, flips, frames: at } = base.work;
  copyKeys(base, order, count);
  for (let k = 0; k < count; k++) {
    at[k] = frames[k];
    flips[k] = k > 0 && align(data, k * STRIDE + Q) ? 1 : 0;
  }
  if (count === 1) packSingle(data);
  else for (let k = 0; k < count; k++) if (!sameNeighbourhood(base, order, frames, k, count)) packTangents(data, frames, k, count);
  for (let k = 0; k + 1 < count; k++) if (!sameSegment(base, order, k)) packArc(data, k);
  data.fill(0, (count - 1) * STRIDE + ARC, (count - 1) * STRIDE + ARC + 4); // as a fresh packing: no segment leaves the last key
}

/** Throws RangeError unless 1 <= count <= base keys, each order[k] is a base key's index and the frames increase strictly in integers. */
function checkRetime(base: RetimeBase, order: ArrayLike<number>, frames: ArrayLike<number>, count: number): void {
  const n = base.frames.length;
  if (!(count >= 1 && count <= n && order.length >= count && frames.length >= count)) throw new RangeError(`a retime keeps 1 to ${n} keys, got ${count}`);
  for (let k = 0; k < count; k++) {
    const j = order[k];
    if (!(Number.isInteger(j) && j >= 0 && j < n)) throw new RangeError(`a retime picks base keys 0 to ${n - 1}, got ${j}`);
    if (!Number.isInteger(frames[k]) || (k > 0 && !(frames[k] > frames[k - 1]))) throw new RangeError(`retimed frames are increasing integers, got ${frames[k]} at ${k}`);
  }
}

/** Copies each chosen base key's packing (runs of consecutive keys at once) and packed ease, quaternions un-negated. */
function copyKeys(base: RetimeBase, order: ArrayLike<number>, count: number): void {
  const { data } = base.work;
  for (let k = 0; k < count;) {
    let r = k + 1;
    while (r < count && order[r] === order[r - 1] + 1) r++;
    data.set(base.data.subarray(order[k] * STRIDE, (order[k] + r - k) * STRIDE), k * STRIDE);
    k = r;
  }
  for (let k = 0; k < count; k++) {
    if (!base.flips[order[k]]) continue;
    const o = k * STRIDE + Q;
    for (let i = 0; i < 4; i++) data[o + i] = -1 * data[o + i];
  }
  if (base.easeCurves.length === 0) return;
  const e = base.work.easeCurves;
  for (let k = 0; k < count; k++) e[k] = base.easeCurves[order[k]];
}

/** Whether key k (base key order[k]) has the base's neighbours, at the base's distances, with the base's aligned quaternions. */
function sameNeighbourhood(base: RetimeBase, order: ArrayLike<number>, frames: ArrayLike<number>, k: number, count: number): boolean {
  const j = order[k], n = base.frames.length;
  if ((k === 0) !== (j === 0) || (k === count - 1) !== (j === n - 1)) return false;
  for (let d = -1; d <= 1; d++) {
    const kk = k + d;
    if (kk < 0 || kk >= count) continue;
    if (order[kk] !== j + d || !sameQuat(base, kk, j + d, Q)) return false;
    if (frames[kk] - frames[k] !== base.frames[j + d] - base.frames[j]) return false;
  }
  return true;
}

/** Whether the segment k -> k + 1 is a base segment with the base's quaternions and squad points at both ends. */
function sameSegment(base: RetimeBase, order: ArrayLike<number>, k: number): boolean {
  const j = order[k];
  return order[k + 1] === j + 1 && sameQuat(base, k, j, Q) && sameQuat(base, k, j, QOUT) && sameQuat(base, k + 1, j + 1, Q) && sameQuat(base, k + 1, j + 1, QIN);
}

function sameQuat(base: RetimeBase, k: number, j: number, field: number): boolean {
  const a = base.work.data, b = base.data;
  const o = k * STRIDE + field, p = j * STRIDE + field;
  for (let i = 0; i < 4; i++) if (!Object.is(a[o + i], b[p + i])) return false;
  return true;
}
