// glTF animation channels of one node -> Inbetween keys (design.md 3.7).
// Keys sit at the union of the node's channel key frames, with the values the
// glTF samplers give there. A rotation segment whose quaternions are 180°
// apart (dot ≈ 0) is split at an integer frame inside it, from the
// quaternions themselves, so the turn keeps the direction the file gives.
// The keys are then tried under `step` (all channels STEP), `polar-slerp` and
// `catmull-rom` (when a channel is CUBICSPLINE): a mode is taken only if
// Inbetween's interpolation matches the glTF samplers at every quarter frame
// (so STEP and LINEAR come in exact, and CUBICSPLINE whenever its tangents are
// the ones Catmull-Rom would compute and the rotation holds still).
// Otherwise the node is keyed at every frame and the largest deviation
// between frames is reported.
// Invariants: keys are at integer frames; track times are in frames.
// Cost: O(frames × candidates) sampler evaluations per animated node.
import { Timeline } from '../anim/timeline';
import type { Mode } from '../anim/mode';
import { type Track, composeTrs, matrixDeviation, sampleTrack } from './sampler';
import type { Trs } from './trs';

/** The keys and mode chosen for a node, and the deviation when resampled (else 0). */
export interface NodeKeys {
  keys: { frame: number; matrix: Float64Array }[];
  mode: Mode;
  resampled: boolean;
  maxError: number;
}

/** Below this deviation (relative to the matrix's size) a mode counts as reproducing the file. */
export const EXACT = 1e-7;

const V = new Float64Array(4);
const T = new Float64Array(3);
const Q = new Float64Array(4);
const S = new Float64Array(3);
const A = new Float64Array(16);
const B = new Float64Array(16);

/** The node's local matrix at frame f from its tracks (rest values where a path has none). */
export function localAt(out: Float64Array, tracks: readonly Track[], rest: Trs, f: number): Float64Array {
  T.set(rest.t);
  Q.set(rest.q);
  S.set(rest.s);
  for (const tr of tracks) {
    sampleTrack(V, tr, f);
    if (tr.path === 'translation') T.set(V.subarray(0, 3));
    else if (tr.path === 'rotation') Q.set(V);
    else S.set(V.subarray(0, 3));
  }
  return composeTrs(out, T, Q, S);
}

/** Keys for one animated node; `integral` says whether every track time is an integer frame. */
export function nodeKeys(tracks: readonly Track[], rest: Trs, integral: boolean): NodeKeys {
  let lo = Infinity;
  let hi = -Infinity;
  for (const tr of tracks) {
    lo = Math.min(lo, tr.times[0]);
    hi = Math.max(hi, tr.times[tr.times.length - 1]);
  }
  if (integral) {
    const frames = keyFrames(tracks);
    for (const mode of candidates(tracks)) {
      const keys = frames.map((frame) => ({ frame, matrix: localAt(new Float64Array(16), tracks, rest, frame) }));
      if (deviation(keys, mode, tracks, rest, lo, hi) <= EXACT) return { keys, mode, resampled: false, maxError: 0 };
    }
  }
  const first = Math.floor(lo);
  const last = Math.max(Math.ceil(hi), first + (integral ? 0 : 1));
  const keys: NodeKeys['keys'] = [];
  for (let f = first; f <= last; f++) keys.push({ frame: f, matrix: localAt(new Float64Array(16), tracks, rest, f) });
  return { keys, mode: 'polar-slerp', resampled: true, maxError: deviation(keys, 'polar-slerp', tracks, rest, first, last) };
}

function candidates(tracks: readonly Track[]): Mode[] {
  if (tracks.every((t) => t.interpolation === 'STEP')) return ['step'];
  const out: Mode[] = ['polar-slerp'];
  if (tracks.some((t) => t.interpolation === 'CUBICSPLINE')) out.push('catmull-rom');
  return out;
}

/** The union of the tracks' key frames plus the splits of 180° rotation segments, sorted. */
function keyFrames(tracks: readonly Track[]): number[] {
  const set = new Set<number>();
  for (const tr of tracks) {
    for (const t of tr.times) set.add(t);
    if (tr.path !== 'rotation' || tr.interpolation !== 'LINEAR') continue;
    const v = tr.values;
    for (let k = 0; k + 1 < tr.times.length; k++) {
      const dot = v[4 * k] * v[4 * k + 4] + v[4 * k + 1] * v[4 * k + 5] + v[4 * k + 2] * v[4 * k + 6] + v[4 * k + 3] * v[4 * k + 7];
      const f0 = tr.times[k];
      const f1 = tr.times[k + 1];
      if (Math.abs(dot) < 1e-4 && f1 - f0 >= 2) set.add(Math.round((f0 + f1) / 2));
    }
  }
  return [...set].sort((a, b) => a - b);
}

/** Largest deviation of the timeline (keys, mode) from the tracks at every quarter frame in [lo, hi]. */
function deviation(keys: NodeKeys['keys'], mode: Mode, tracks: readonly Track[], rest: Trs, lo: number, hi: number): number {
  const timeline = new Timeline(keys);
  let worst = 0;
  const start = Math.floor(lo * 4);
  const end = Math.ceil(hi * 4);
  for (let i = start; i <= end; i++) {
    const f = i / 4;
    timeline.evaluate(A, f, mode);
    localAt(B, tracks, rest, f);
    worst = Math.max(worst, matrixDeviation(B, A));
  }
  return worst;
}
