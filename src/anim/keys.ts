// Per-key data computed when a timeline's keys change, so that evaluating a
// frame is a short kernel: each key's polar decomposition (translation,
// rotation quaternion sign-aligned with the previous key, symmetric stretch),
// the slerp angles to the next key, time-aware Catmull-Rom tangents for
// translation and stretch, squad control points, and the key matrix itself.
// Layout: one Float64Array per timeline, STRIDE numbers per key, fields at
// the offsets below, the fields polar-slerp reads first. A segment's two keys
// are adjacent in memory, so playback touches a few cache lines per object
// rather than a dozen small arrays scattered over the heap.
// packKeys with `tangents` false leaves the Catmull-Rom and squad fields
// (DT, DS, QIN, QOUT, the squad arc) for fillTangents, which writes them
// exactly as a full packing would.
// Invariants after packKeys: q[k]·q[k-1] >= 0; tangents are per frame, the
// math core's time-aware ones (catmullRomTangent, squadControlPoints): for
// evenly spaced keys the handout's (P[i+1] - P[i-1]) / 2 per segment and
// Shoemake's squad points; end keys use the duplicated-end-key rule (f0 = f1).
// Cost: O(keys) per packing, one polar decomposition per key.
import { catmullRomTangent, decomposeTransform, squadControlPoints } from '../math';

/** Translation (3). */
export const T = 0;
/** Rotation quaternion (4), unit, in the previous key's hemisphere. */
export const Q = 3;
/** Symmetric stretch (9, 3x3 column-major); holds any reflection. */
export const S = 7;
/**
 * Slerp constants of the segment to the next key (4): the angle between q and
 * the next q, 1/sin of it (0 when tiny), and the same for the squad control
 * pair (qOut here, qIn of the next key).
 */
export const ARC = 16;
/** Catmull-Rom tangent of the translation, per frame (3). */
export const DT = 20;
/** Catmull-Rom tangent of the stretch, per frame (9). */
export const DS = 23;
/** Squad control point ending the segment that arrives at this key (4). */
export const QIN = 32;
/** Squad control point starting the segment that leaves this key (4). */
export const QOUT = 36;
/** The key's matrix exactly as set (16, column-major). */
export const M = 40;
/** Numbers per key. */
export const STRIDE = 56;

/** Below this angle slerp falls back to a normalised lerp (the weights' limit). */
export const SMALL_ANGLE = 1e-6;

/** What packKeys keeps of a timeline's last packing so the next one can reuse it. */
export interface PackMemo {
  /** Per key of the last packing: whether alignment negated its quaternion. */
  flips: Uint8Array;
  /** The frames of the last packing. */
  frames: Float64Array;
}

/** A memo of no packing. */
export function packMemo(): PackMemo {
  return { flips: new Uint8Array(0), frames: new Float64Array(0) };
}

/**
 * Packs the keys (sorted frames, one matrix each) into `out` (resized when
 * needed); returns it. With `memo` (what the last packing of `out` left;
 * rewritten here), `out` is read as that last packing first: a key whose
 * matrix equals one packed there takes its decomposition from it (the
 * quaternion un-negated) instead of a new polar decomposition, and when its
 * neighbours and their distances in frames are the same as there too, its
 * tangents, squad points and arcs are copied as well. So a repack after
 * frames-only edits (dope-sheet drags) costs about a copy of the keys and
 * gives exactly the numbers of a fresh packing.
 */
export function packKeys(out: Float64Array, frames: readonly number[], matrices: readonly Float64Array[], memo?: PackMemo, tangents = true): Float64Array {
  const n = frames.length;
  const old = memo ? rememberPacking(out, memo) : 0;
  const data = out.length === n * STRIDE ? out : new Float64Array(n * STRIDE);
  const flipped = memo ? new Uint8Array(n) : null;
  if (match.length < n) match = new Int32Array(2 * n);
  for (let k = 0; k < n; k++) {
    data.set(matrices[k], k * STRIDE + M);
    const j = old > 0 ? packedIndex(matrices[k], k > 0 ? match[k - 1] + 1 : 0, k, old) : -1;
    match[k] = j;
    if (j >= 0) recall(data, k * STRIDE, j);
    else {
      const o = k * STRIDE;
      decomposeTransform(p3, p4, p9, matrices[k]);
      put(data, o + T, p3, 3);
      put(data, o + Q, p4, 4);
      put(data, o + S, p9, 9);
    }
    const neg = k > 0 && align(data, k * STRIDE + Q);
    if (flipped) flipped[k] = neg ? 1 : 0;
  }
  if (!tangents) {
    // Decompositions and slerp arcs only: fillTangents adds the rest when a mode first needs it.
    for (let k = 0; k + 1 < n; k++) packSlerpArc(data, k);
    if (memo) {
      memo.flips = flipped!;
      memo.frames = new Float64Array(frames);
    }
    return data;
  }
  for (let k = 0; k < n; k++) {
    if (n === 1) {
      packSingle(data);
      break;
    }
    if (old > 0 && sameNeighbourhood(data, frames, k, n, old)) {
      copyFields(data, k * STRIDE, match[k], DT, QOUT + 4);
      continue;
    }
    packTangents(data, frames, k, n);
  }
  for (let k = 0; k + 1 < n; k++) {
    const b = k * STRIDE;
    if (old > 0 && match[k] >= 0 && match[k + 1] === match[k] + 1 && sameFields(data, b, match[k], Q, 4) && sameFields(data, b, match[k], QOUT, 4)
      && sameFields(data, b + STRIDE, match[k] + 1, Q, 4) && sameFields(data, b + STRIDE, match[k] + 1, QIN, 4)) {
      copyFields(data, b, match[k], ARC, ARC + 4);
      continue;
    }
    packArc(data, k);
  }
  if (memo) {
    memo.flips = flipped!;
    memo.frames = new Float64Array(frames);
  }
  return data;
}

/** The tangents of a timeline of one key: none (zero), squad points its own quaternion. */
export function packSingle(data: Float64Array): void {
  data.fill(0, DT, QIN);
  data.copyWithin(QIN, Q, Q + 4);
  data.copyWithin(QOUT, Q, Q + 4);
}

/**
 * Writes key k's Catmull-Rom tangents and squad points (DT..QOUT) of n >= 2
 * keys from its neighbours' translation, aligned quaternion and stretch in
 * `data` and the distances in `frames` (end keys: the duplicated-end rule).
 */
export function packTangents(data: Float64Array, frames: ArrayLike<number>, k: number, n: number): void {
  const prev = k > 0 ? k - 1 : k;
  const next = k + 1 < n ? k + 1 : k;
  const hPrev = k > 0 ? frames[k] - frames[prev] : frames[next] - frames[k];
  const hNext = k + 1 < n ? frames[next] - frames[k] : hPrev;
  const a = prev * STRIDE, b = k * STRIDE, c = next * STRIDE;
  put(data, b + DT, catmullRomTangent(t3, get(p3, data, a + T, 3), get(q3, data, b + T, 3), get(r3, data, c + T, 3), hPrev, hNext), 3);
  put(data, b + DS, catmullRomTangent(t9, get(p9, data, a + S, 9), get(q9, data, b + S, 9), get(r9, data, c + S, 9), hPrev, hNext), 9);
  squadControlPoints(qIn, qOut, get(p4, data, a + Q, 4), get(q4, data, b + Q, 4), get(r4, data, c + Q, 4), hPrev, hNext);
  put(data, b + QIN, qIn, 4);
  put(data, b + QOUT, qOut, 4);
}

/** Writes the slerp and squad arcs (ARC) of the segment leaving key k (k + 1 < keys). */
export function packArc(data: Float64Array, k: number): void {
  packSlerpArc(data, k);
  packSquadArc(data, k);
}

/** The slerp arc (ARC, ARC + 1) of the segment leaving key k: what polar-slerp reads. */
function packSlerpArc(data: Float64Array, k: number): void {
  const b = k * STRIDE;
  arc(data, b + ARC, get(p4, data, b + Q, 4), get(q4, data, b + STRIDE + Q, 4));
}

/** The squad arc (ARC + 2, ARC + 3) of the segment leaving key k, from its squad points. */
function packSquadArc(data: Float64Array, k: number): void {
  const b = k * STRIDE;
  arc(data, b + ARC + 2, get(p4, data, b + QOUT, 4), get(q4, data, b + STRIDE + QIN, 4));
}

/**
 * Completes a packing made with `tangents` false: every key's Catmull-Rom
 * tangents and squad points, and every segment's squad arc, exactly as
 * packKeys would have written them (the same functions on the same numbers).
 * Only catmull-rom reads these fields, so a big file's keys are packed
 * without them (scene/packscene.ts) and a timeline fills them in once, when
 * first evaluated in that mode (timeline.ts ensureTangents).
 */
export function fillTangents(data: Float64Array, frames: ArrayLike<number>): void {
  const n = frames.length;
  if (n === 1) packSingle(data);
  else for (let k = 0; k < n; k++) packTangents(data, frames, k, n);
  for (let k = 0; k + 1 < n; k++) packSquadArc(data, k);
}

// Scratch vectors: packKeys copies fields in and out of them instead of
// making a subarray view per field and key (those views were most of a
// repack's cost and garbage). The math sees the same numbers.
const p3 = new Float64Array(3), q3 = new Float64Array(3), r3 = new Float64Array(3), t3 = new Float64Array(3);
const p9 = new Float64Array(9), q9 = new Float64Array(9), r9 = new Float64Array(9), t9 = new Float64Array(9);
const p4 = new Float64Array(4), q4 = new Float64Array(4), r4 = new Float64Array(4), qIn = new Float64Array(4), qOut = new Float64Array(4);

function get(out: Float64Array, data: Float64Array, o: number, size: number): Float64Array {
  for (let i = 0; i < size; i++) out[i] = data[o + i];
  return out;
}

function put(data: Float64Array, o: number, v: Float64Array, size: number): void {
  for (let i = 0; i < size; i++) data[o + i] = v[i];
}

/** quatAlign in place: negates the quaternion at data[o] when it points away from the previous key's (o - STRIDE); returns whether it did. */
export function align(data: Float64Array, o: number): boolean {
  const p = o - STRIDE;
  const x = data[o], y = data[o + 1], z = data[o + 2], w = data[o + 3];
  if (!(x * data[p] + y * data[p + 1] + z * data[p + 2] + w * data[p + 3] < 0)) return false;
  data[o] = -1 * x; data[o + 1] = -1 * y; data[o + 2] = -1 * z; data[o + 3] = -1 * w;
  return true;
}

/** Writes the angle between a and b and 1/sin of it (0 below SMALL_ANGLE) at out[o], out[o + 1]. */
function arc(out: Float64Array, o: number, a: Float64Array, b: Float64Array): void {
  let d2 = 0;
  let s2 = 0;
  for (let i = 0; i < 4; i++) {
    d2 += (a[i] - b[i]) ** 2;
    s2 += (a[i] + b[i]) ** 2;
  }
  const omega = 2 * Math.atan2(Math.sqrt(d2), Math.sqrt(s2));
  out[o] = omega;
  out[o + 1] = omega > SMALL_ANGLE ? 1 / Math.sin(omega) : 0;
}

// ---- the last packing, kept across a repack (packKeys with a memo) ----
// The last packing (every field of every key, quaternions un-negated) and
// its frames, copied to module scope before `out` is overwritten, and a map
// from a cheap hash of each matrix to its key; a hit is checked number by
// number, so a hash collision only costs a decomposition.

let remembered = new Float64Array(0);
let rememberedFrames = new Float64Array(0);
let rememberedFlips = new Uint8Array(0);
/** Per key of the packing being built: the remembered key with the same matrix, or -1. */
let match = new Int32Array(0);
const byHash = new Map<number, number>();
/** Whether byHash holds the remembered packing. */
let hashed = false;

function hash(m: ArrayLike<number>, o: number): number {
  return m[o + 12] + 1.618 * m[o + 13] + 2.718 * m[o + 14] + 3.141 * m[o] + 1.414 * m[o + 5] + 1.732 * m[o + 10] + 0.577 * m[o + 1] + 0.333 * m[o + 4];
}

/** Copies the packing in `data` (memo: its signs and frames) to module scope; returns the number of keys remembered. */
/** Whether `memo` describes the packing in `data` (one flip and one frame per packed key): then packKeys reuses it. */
export function memoDescribes(data: Float64Array, memo: PackMemo): boolean {
  const count = data.length / STRIDE;
  return count > 0 && memo.flips.length === count && memo.frames.length === count;
}

function rememberPacking(data: Float64Array, memo: PackMemo): number {
  if (!memoDescribes(data, memo)) return 0;
  const count = data.length / STRIDE;
  if (remembered.length < data.length) remembered = new Float64Array(2 * data.length);
  remembered.set(data);
  if (rememberedFrames.length < count) rememberedFrames = new Float64Array(2 * count);
  rememberedFrames.set(memo.frames);
  if (rememberedFlips.length < count) rememberedFlips = new Uint8Array(2 * count);
  rememberedFlips.set(memo.flips);
  hashed = false;
  return count;
}

/** Whether remembered key j (of `old`) has exactly matrix m. */
function sameMatrix(m: Float64Array, j: number, old: number): boolean {
  if (j < 0 || j >= old) return false;
  const o = j * STRIDE + M;
  for (let i = 0; i < 16; i++) if (remembered[o + i] !== m[i]) return false;
  return true;
}

/**
 * The remembered key whose matrix equals m exactly, or -1: first the guesses
 * (the key after the previous match, the same index), then the hash map,
 * built on the first miss.
 */
function packedIndex(m: Float64Array, after: number, same: number, old: number): number {
  if (sameMatrix(m, after, old)) return after;
  if (sameMatrix(m, same, old)) return same;
  if (!hashed) {
    byHash.clear();
    for (let j = old - 1; j >= 0; j--) byHash.set(hash(remembered, j * STRIDE + M), j);
    hashed = true;
  }
  const j = byHash.get(hash(m, 0));
  return j !== undefined && sameMatrix(m, j, old) ? j : -1;
}

/** Writes remembered key j's T, Q (as decomposed, before alignment), S at data[at..]. */
function recall(data: Float64Array, at: number, j: number): void {
  const o = j * STRIDE;
  for (let i = T; i < Q; i++) data[at + i] = remembered[o + i];
  if (rememberedFlips[j]) for (let i = Q; i < S; i++) data[at + i] = -1 * remembered[o + i];
  else for (let i = Q; i < S; i++) data[at + i] = remembered[o + i];
  for (let i = S; i < S + 9; i++) data[at + i] = remembered[o + i];
}

/** Whether key k's tangents and squad points would come out as remembered key match[k]'s: same keys around it, same distances, same aligned quaternions. */
function sameNeighbourhood(data: Float64Array, frames: readonly number[], k: number, n: number, old: number): boolean {
  const j = match[k];
  if (j < 0 || (k === 0) !== (j === 0) || (k === n - 1) !== (j === old - 1)) return false;
  for (let d = -1; d <= 1; d++) {
    const kk = k + d, jj = j + d;
    if (kk < 0 || kk >= n) continue;
    if (match[kk] !== jj || !sameFields(data, kk * STRIDE, jj, Q, 4)) return false;
    if (frames[kk] - frames[k] !== rememberedFrames[jj] - rememberedFrames[j]) return false;
  }
  return true;
}

function sameFields(data: Float64Array, at: number, j: number, field: number, size: number): boolean {
  const o = j * STRIDE;
  for (let i = field; i < field + size; i++) if (!Object.is(data[at + i], remembered[o + i])) return false;
  return true;
}

function copyFields(data: Float64Array, at: number, j: number, from: number, to: number): void {
  const o = j * STRIDE;
  for (let i = from; i < to; i++) data[at + i] = remembered[o + i];
}
