// Frames-only retiming of a timeline's keys (a dope-sheet drag's live
// preview): the keys and their packing are frozen once at the press (a
// RetimeBase); each pointer move then says which base keys stay, in which
// order, at which frames, and packRetimed writes the packing of that key list
// by copying each key's packed data (decomposition, matrix, tangents, arcs,
// packed ease) from the base and re-deriving only what depends on the new
// order: the quaternion's sign alignment, and the tangents, squad points and
// arcs of keys whose neighbours, their distances in frames or their aligned
// quaternions differ from the base's.
// Invariants: the output is exactly (bit for bit) what packKeys and
// packEases give for the same keys from scratch (tests/anim/retime.test.ts);
// the base is never written; the retimed packing, its flips and frames live
// in the base's work buffers (views of `count` keys), so a move allocates no
// key lists and no buffers.
// Cost: O(count) copies of STRIDE numbers plus one tangent and arc solve per
// key whose neighbourhood changed (a block of moved keys: its keys and the
// two around each end); no polar decomposition.
import type { Ease } from './ease';
import { EASE_STRIDE } from './ease';
import { ARC, Q, QIN, QOUT, STRIDE, align, packArc, packSingle, packTangents } from './keys';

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
  readonly easeData: Float64Array;
  /** Scratch the retimed packing is written to (capacity: every key). */
  readonly work: RetimeWork;
}

/** The buffers a retimed packing is written to, sized for every base key. */
export interface RetimeWork {
  readonly data: Float64Array;
  readonly flips: Uint8Array;
  readonly frames: Float64Array;
  readonly easeData: Float64Array;
}

/** A base over the given (already packed) keys; copies the packing, keeps the arrays. */
export function retimeBase(frames: readonly number[], matrices: readonly Float64Array[], eases: readonly Ease[], data: Float64Array, flips: Uint8Array, easeData: Float64Array): RetimeBase {
  const n = frames.length;
  const work = { data: new Float64Array(n * STRIDE), flips: new Uint8Array(n), frames: new Float64Array(n), easeData: new Float64Array(easeData.length) };
  return { frames, matrices, eases, data: data.slice(0, n * STRIDE), flips: flips.slice(0, n), easeData: easeData.slice(), work };
}

/**
 * Packs base keys order[0..count) at frames[0..count) (strictly increasing
 * integers) into base.work; returns the number of keys (count). Reads
 * work.data / flips / frames / easeData afterwards as views of `count` keys.
 */
export function packRetimed(base: RetimeBase, order: ArrayLike<number>, frames: ArrayLike<number>, count: number): number {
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
  return count;
}

/** Throws RangeError unless 1 <= count <= base keys, each order[k] is a base key's index and the frames increase strictly in integers. */
export function checkRetime(base: RetimeBase, order: ArrayLike<number>, frames: ArrayLike<number>, count: number): void {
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
  if (base.easeData.length === 0) return;
  const e = base.work.easeData;
  for (let k = 0; k < count; k++) {
    const src = order[k] * EASE_STRIDE, dst = k * EASE_STRIDE;
    for (let i = 0; i < EASE_STRIDE; i++) e[dst + i] = base.easeData[src + i];
  }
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
