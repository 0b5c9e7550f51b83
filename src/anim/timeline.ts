// A keyframe timeline: the original framework's sorted set of (frame, 4x4
// matrix) keys, plus the evaluation of any real-valued frame in any mode.
// Invariants: keys are sorted by strictly increasing integer frame; there is
// always at least one key (removing the last one is refused); `version` grows
// on every edit. Each key's decomposition and spline data are recomputed once
// after an edit (on the next evaluation), never per frame.
// Cost: set/remove O(n) (array insert plus re-preparing the keys);
// evaluate O(1) for sequential playback through a cached cursor, O(log n)
// after a seek, then one small kernel per mode; no allocation.
import type { Mode } from './mode';
import { type Key, createKey, prepareKeys } from './keys';
import { KERNELS } from './kernels';

/** One keyframe as given to a Timeline. */
export interface KeyInput {
  frame: number;
  matrix: ArrayLike<number>;
}

/** Keyframes of one object, sorted by frame; evaluates any frame in any mode. */
export class Timeline {
  /** Grows by one on every successful edit; the engine watches it. */
  version = 0;
  private readonly keys: Key[] = [];
  private cursor = 0;
  private stale = true;

  /** Builds a timeline from at least one key; a repeated frame keeps the last matrix. */
  constructor(keys: Iterable<KeyInput>) {
    for (const k of keys) this.set(k.frame, k.matrix);
    if (this.keys.length === 0) throw new RangeError('a timeline needs at least one keyframe');
    this.version = 0;
  }

  /** Number of keys (at least 1). */
  get size(): number {
    return this.keys.length;
  }

  /** Frame of the first key. */
  get firstFrame(): number {
    return this.keys[0].frame;
  }

  /** Frame of the last key. */
  get lastFrame(): number {
    return this.keys[this.keys.length - 1].frame;
  }

  /** Adds a key at an integer frame, or replaces the matrix of the key already there. */
  set(frame: number, matrix: ArrayLike<number>): void {
    if (!Number.isInteger(frame)) throw new RangeError(`keyframe frames are integers, got ${frame}`);
    if (matrix.length !== 16) throw new RangeError(`a keyframe matrix has 16 numbers, got ${matrix.length}`);
    const i = this.search(frame);
    if (i < this.keys.length && this.keys[i].frame === frame) {
      this.keys[i].matrix.set(matrix);
    } else {
      this.keys.splice(i, 0, createKey(frame, matrix));
    }
    this.edited();
  }

  /** Removes the key at `frame`; refuses (returns false) when there is none or it is the last one. */
  remove(frame: number): boolean {
    if (this.keys.length <= 1) return false;
    const i = this.search(frame);
    if (i >= this.keys.length || this.keys[i].frame !== frame) return false;
    this.keys.splice(i, 1);
    this.edited();
    return true;
  }

  /** The key frames in increasing order (a new array). */
  frames(): number[] {
    return this.keys.map((k) => k.frame);
  }

  /** Whether a key sits exactly at `frame`. */
  has(frame: number): boolean {
    const i = this.search(frame);
    return i < this.keys.length && this.keys[i].frame === frame;
  }

  /** A copy of the key's matrix at `frame`, or null when there is no key there. */
  matrixAt(frame: number): Float64Array | null {
    const i = this.search(frame);
    return i < this.keys.length && this.keys[i].frame === frame ? new Float64Array(this.keys[i].matrix) : null;
  }

  /** Frame of the nearest key strictly before `frame`, or null. */
  prevKey(frame: number): number | null {
    const i = this.search(frame);
    return i > 0 ? this.keys[i - 1].frame : null;
  }

  /** Frame of the nearest key strictly after `frame`, or null. */
  nextKey(frame: number): number | null {
    let i = this.search(frame);
    if (i < this.keys.length && this.keys[i].frame <= frame) i++;
    return i < this.keys.length ? this.keys[i].frame : null;
  }

  /**
   * Writes the local matrix at a real-valued `frame` into `out` and returns it.
   * Before the first key it holds the first key's matrix, after the last the
   * last's; exactly on a key it returns that key's matrix in every mode.
   */
  evaluate(out: Float64Array, frame: number, mode: Mode): Float64Array {
    if (this.stale) this.prepare();
    const keys = this.keys;
    const last = keys.length - 1;
    if (!(frame > keys[0].frame)) return copy16(out, keys[0].matrix);
    if (frame >= keys[last].frame) return copy16(out, keys[last].matrix);
    const k = this.locate(frame);
    const a = keys[k];
    if (frame === a.frame) return copy16(out, a.matrix);
    const t = (frame - a.frame) / (keys[k + 1].frame - a.frame);
    KERNELS[mode](out, keys, k, t);
    return out;
  }

  /** Index of the segment [k, k+1) holding `frame`, for keys[0] < frame < keys[last]. */
  private locate(frame: number): number {
    const keys = this.keys;
    let k = this.cursor;
    if (k < keys.length - 1 && keys[k].frame <= frame) {
      if (frame < keys[k + 1].frame) return k;
      if (k + 2 < keys.length && frame < keys[k + 2].frame) return (this.cursor = k + 1);
    }
    k = this.search(frame);
    if (k === keys.length || keys[k].frame > frame) k--;
    return (this.cursor = k);
  }

  /** First index whose frame is >= `frame` (binary search). */
  private search(frame: number): number {
    const keys = this.keys;
    let lo = 0;
    let hi = keys.length;
    while (lo < hi) {
      const mid = (lo + hi) >>> 1;
      if (keys[mid].frame < frame) lo = mid + 1;
      else hi = mid;
    }
    return lo;
  }

  private edited(): void {
    this.version++;
    this.stale = true;
    if (this.cursor >= this.keys.length - 1) this.cursor = 0;
  }

  private prepare(): void {
    prepareKeys(this.keys);
    this.stale = false;
  }
}

function copy16(out: Float64Array, m: Float64Array): Float64Array {
  for (let i = 0; i < 16; i++) out[i] = m[i];
  return out;
}
