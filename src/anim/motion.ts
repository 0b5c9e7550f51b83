// Seeing interpolation, the numbers: a node's world-space motion path (its
// origin sampled across the frame range), its angular and translational speed
// per frame in a given mode, and which frames get ghosts (onion skin).
// Invariants: world matrices come from evaluateWorld (timelines only, no
// unkeyed poses), so an optional mode overrides the node's and its ancestors'
// modes alike. Speeds are per frame interval: entry k is the motion from frame
// start + k to start + k + 1 (degrees turned, world units travelled), so the
// range start..end has end - start entries.
// The turn between frames is the angle of the relative rotation of the polar
// factors of the world 3x3 blocks (a reflection stays in the stretch).
// Cost: a path is O(samples × depth); speeds O(frames × (depth + one polar
// decomposition)); ghost selection O(keys + count). Nothing allocates: results
// go into caller buffers sized by the *Count functions.
import { decomposeTransform } from '../math';
import type { Mode } from './mode';

/** What motion sampling needs from the engine: world matrices at any frame. */
export interface WorldSource {
  evaluateWorld(out: Float64Array, i: number, frame: number, mode?: Mode): Float64Array;
}

const world = new Float64Array(16);
const t = new Float64Array(3);
const q = new Float64Array(4);
const qPrev = new Float64Array(4);
const s = new Float64Array(9);

/** Samples `pathSamples` writes for frames start..end with `perFrame` samples per frame. */
export function pathSampleCount(start: number, end: number, perFrame: number): number {
  return Math.max(0, Math.round((end - start) * perFrame)) + 1;
}

/**
 * Writes node i's world origin at frames start, start + 1/perFrame, ..., end
 * into `out` as x, y, z triples (frame f is sample (f - start)·perFrame) and
 * returns the number of samples. `out` holds at least 3 × pathSampleCount.
 */
export function samplePath(out: Float64Array, source: WorldSource, i: number, start: number, end: number,
  perFrame: number, mode?: Mode): number {
  const n = pathSampleCount(start, end, perFrame);
  if (out.length < 3 * n) throw new RangeError(`path buffer holds ${out.length / 3} samples, needs ${n}`);
  for (let k = 0; k < n; k++) {
    source.evaluateWorld(world, i, k === n - 1 ? end : start + k / perFrame, mode);
    out[3 * k] = world[12];
    out[3 * k + 1] = world[13];
    out[3 * k + 2] = world[14];
  }
  return n;
}

/** Entries `sampleSpeeds` writes for frames start..end: one per frame interval. */
export function speedCount(start: number, end: number): number {
  return Math.max(0, end - start);
}

/** The rotation angle (radians, in [0, π]) between two unit quaternions. */
export function turnAngle(a: ArrayLike<number>, b: ArrayLike<number>): number {
  const sign = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] < 0 ? -1 : 1;
  const d = Math.hypot(a[0] - sign * b[0], a[1] - sign * b[1], a[2] - sign * b[2], a[3] - sign * b[3]);
  const p = Math.hypot(a[0] + sign * b[0], a[1] + sign * b[1], a[2] + sign * b[2], a[3] + sign * b[3]);
  return 4 * Math.atan2(d, p);
}

/**
 * Writes node i's angular speed (degrees per frame) into `outAngular` and its
 * translational speed (world units per frame) into `outLinear` for each frame
 * interval [f, f + 1] of start..end (integers); returns the entry count.
 */
export function sampleSpeeds(outAngular: Float64Array, outLinear: Float64Array, source: WorldSource, i: number,
  start: number, end: number, mode?: Mode): number {
  const n = speedCount(start, end);
  if (outAngular.length < n || outLinear.length < n) throw new RangeError(`speed buffers need ${n} entries`);
  let x = 0, y = 0, z = 0;
  for (let f = start; f <= end; f++) {
    decomposeTransform(t, q, s, source.evaluateWorld(world, i, f, mode));
    if (f > start) {
      outAngular[f - start - 1] = (turnAngle(qPrev, q) * 180) / Math.PI;
      outLinear[f - start - 1] = Math.hypot(t[0] - x, t[1] - y, t[2] - z);
    }
    qPrev.set(q);
    x = t[0]; y = t[1]; z = t[2];
  }
  return n;
}

/**
 * Chooses the ghost frames for a current frame: the key frames (all of them,
 * or only the nearest `keysEachSide` before and after it), and the frames
 * round(current) ± spacing·k for k = 1..count, all within start..end, without
 * duplicates and without the frame being shown (|f - current| < 0.5). `keys`
 * ascends. Writes the frames ascending into `out` (room for keys.length +
 * 2·count) and returns how many; a ghost is "before" when its frame is below
 * `current`.
 */
export function selectGhostFrames(out: Int32Array, current: number, keys: readonly number[], start: number,
  end: number, spacing: number, count: number, keysEachSide = Infinity): number {
  if (out.length < keys.length + 2 * count) throw new RangeError(`ghost buffer needs ${keys.length + 2 * count} entries`);
  const c = Math.round(current);
  const step = Math.max(1, Math.round(spacing));
  let n = 0;
  let first = 0;
  while (first < keys.length && keys[first] < current) first++;
  let after = first;
  while (after < keys.length && keys[after] <= current) after++;
  const lo = Math.max(0, first - keysEachSide), hi = Math.min(keys.length, after + keysEachSide);
  for (let k = lo; k < first; k++) n = take(out, n, keys[k], current, start, end);
  for (let k = after; k < hi; k++) n = take(out, n, keys[k], current, start, end);
  for (let k = 1; k <= count; k++) {
    n = take(out, n, c - k * step, current, start, end);
    n = take(out, n, c + k * step, current, start, end);
  }
  return n;
}

/** Inserts frame f into the ascending out[0..n) if it is in range, new and not shown; returns the length. */
function take(out: Int32Array, n: number, f: number, current: number, start: number, end: number): number {
  if (f < start || f > end || Math.abs(f - current) < 0.5) return n;
  let i = n;
  while (i > 0 && out[i - 1] > f) i--;
  if (i > 0 && out[i - 1] === f) return n;
  out.copyWithin(i + 1, i, n);
  out[i] = f;
  return n + 1;
}
