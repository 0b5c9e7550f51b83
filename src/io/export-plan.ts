// How one Inbetween object's keys become glTF node animation (design.md 3.7),
// as plain tracks in frame units, checked against Inbetween's own evaluation
// at every quarter frame before being taken:
//   one key                 -> a static TRS node (or two nested nodes for a shear);
//   `step`                  -> STEP tracks at the keys (nested nodes when a key is not T·R·S);
//   keys all T·R·S, diagonal stretch -> LINEAR tracks at the keys when that
//                              reproduces the mode (polar-slerp, or any mode whose keys
//                              happen to interpolate that way), else CUBICSPLINE
//                              translation/scale with the Catmull-Rom Hermite tangents;
//   anything else           -> every frame from the first key to the last, on one
//                              node when every frame is T·R·S, else on two nested
//                              nodes (M = U·Σ·Vᵀ), with the largest deviation
//                              between frames measured and noted.
// Invariants: a plan's nodes, composed outer·inner, equal the object's local
// matrix at every integer frame (to rounding); exact plans match at every
// quarter frame within EXPORT_EXACT. Cost: O(keys + frames) decompositions per object.
import type { Mode } from '../anim/mode';
import type { Timeline } from '../anim/timeline';
import { catmullRomTangent } from '../math';
import { type Interpolation, type Track, type TrsPath, composeTrs, matrixDeviation, sampleTrack } from './sampler';
import { type Trs, alignQuat, createTrs, splitNested, toTrs } from './trs';

/** One glTF node's rest transform and tracks (frame units, tangents per frame). */
export interface PlannedNode {
  rest: Trs;
  tracks: Track[];
}

/** The plan for one object: its node, possibly under a helper node, and what was lost. */
export interface ObjectPlan {
  /** The helper node (translation, U, Σ) when the object needs two nested nodes. */
  outer: PlannedNode | null;
  /** The node named after the object. */
  inner: PlannedNode;
  /** Null when exact; else the largest deviation between frames and why. */
  loss: { maxError: number; reason: string } | null;
}

/**
 * Largest deviation (relative, as matrixDeviation) at which an exported plan
 * counts as exact: the float32 round-trip tolerance of design.md 3.7 leaves
 * room for the 6-decimal rounding noise of scene files (see TRS_TOLERANCE).
 */
export const EXPORT_EXACT = 2e-6;

const A = new Float64Array(16);
const B = new Float64Array(16);
const C = new Float64Array(16);
const D = new Float64Array(16);
const V = new Float64Array(4);

/** Plans the export of a timeline played in `mode`. */
export function planObject(timeline: Timeline, mode: Mode): ObjectPlan {
  const frames = timeline.frames();
  const matrices = frames.map((f) => timeline.matrixAt(f) as Float64Array);
  const trs = matrices.map(() => createTrs());
  const allTrs = matrices.every((m, k) => toTrs(trs[k], m));
  if (frames.length === 1) return allTrs ? { outer: null, inner: { rest: trs[0], tracks: [] }, loss: null } : nestedStatic(matrices[0]);
  if (mode === 'step') return allTrs ? single(frames, trs, 'STEP') : nested(frames, matrices, 'STEP');
  let why = allTrs ? 'the keys do not interpolate as glTF TRS channels' : 'a shear or a stretch on turned axes is not T·R·S';
  if (allTrs) {
    alignAll(trs);
    if (!safeArcs(trs)) why = 'a 180° turn between two keys has no direction in glTF';
    else {
      const linear = single(frames, trs, 'LINEAR');
      if (deviation(timeline, mode, linear) <= EXPORT_EXACT) return linear;
      const cubic = cubicPlan(frames, trs);
      if (deviation(timeline, mode, cubic) <= EXPORT_EXACT) return cubic;
    }
  }
  if (mode === 'linear-matrix') why = 'linear-matrix interpolation is not a glTF interpolation';
  else if (mode === 'catmull-rom' && allTrs) why = 'squad rotations (catmull-rom) are not a glTF interpolation';
  return everyFrame(timeline, mode, frames[0], frames[frames.length - 1], why);
}

function alignAll(trs: Trs[]): void {
  for (let k = 1; k < trs.length; k++) alignQuat(trs[k].q, trs[k - 1].q);
}

/** False when two consecutive keys turn by (nearly) 180°: the direction would then hang on rounding. */
function safeArcs(trs: Trs[]): boolean {
  for (let k = 1; k < trs.length; k++) {
    const a = trs[k - 1].q, b = trs[k].q;
    const dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    if (Math.abs(dot) < 1e-6) return false;
  }
  return true;
}

function track(path: TrsPath, interpolation: Interpolation, times: number[], values: number[]): Track {
  return { path, interpolation, times: Float64Array.from(times), values: Float64Array.from(values), size: path === 'rotation' ? 4 : 3 };
}

/** Tracks for T, R and S, each only when it changes. */
function single(frames: number[], trs: Trs[], interpolation: Interpolation): ObjectPlan {
  return { outer: null, inner: nodeFromTrs(frames, trs, interpolation), loss: null };
}

function nodeFromTrs(frames: number[], trs: Trs[], interpolation: Interpolation): PlannedNode {
  const tracks: Track[] = [];
  for (const [path, field] of [['translation', 't'], ['rotation', 'q'], ['scale', 's']] as const) {
    const values = trs.flatMap((x) => [...x[field]]);
    if (varies(trs.map((x) => x[field]))) tracks.push(track(path, interpolation, frames, values));
  }
  return { rest: trs[0], tracks };
}

function varies(values: Float64Array[]): boolean {
  return values.some((v) => v.some((x, i) => x !== values[0][i]));
}

/** CUBICSPLINE translation and scale with Inbetween's Catmull-Rom tangents (per frame); rotation LINEAR. */
function cubicPlan(frames: number[], trs: Trs[]): ObjectPlan {
  const n = frames.length;
  const tracks: Track[] = [];
  for (const [path, field] of [['translation', 't'], ['scale', 's']] as const) {
    if (!varies(trs.map((x) => x[field]))) continue;
    const values: number[] = [];
    const tangent = new Float64Array(3);
    for (let k = 0; k < n; k++) {
      const prev = k > 0 ? k - 1 : k;
      const next = k + 1 < n ? k + 1 : k;
      const hPrev = k > 0 ? frames[k] - frames[prev] : frames[next] - frames[k];
      const hNext = k + 1 < n ? frames[next] - frames[k] : hPrev;
      catmullRomTangent(tangent, trs[prev][field], trs[k][field], trs[next][field], hPrev, hNext);
      values.push(...tangent, ...trs[k][field], ...tangent);
    }
    tracks.push(track(path, 'CUBICSPLINE', frames, values));
  }
  if (varies(trs.map((x) => x.q))) tracks.push(track('rotation', 'LINEAR', frames, trs.flatMap((x) => [...x.q])));
  return { outer: null, inner: { rest: trs[0], tracks }, loss: null };
}

/** Two nested static nodes for a single non-TRS matrix. */
function nestedStatic(m: Float64Array): ObjectPlan {
  const outer = createTrs();
  const inner = createTrs();
  splitNested(outer, inner, m, { u: null, v: null });
  return { outer: { rest: outer, tracks: [] }, inner: { rest: inner, tracks: [] }, loss: null };
}

/** Two nested nodes keyed at `frames` with the given interpolation. */
function nested(frames: number[], matrices: Float64Array[], interpolation: Interpolation): ObjectPlan {
  const outers = matrices.map(() => createTrs());
  const inners = matrices.map(() => createTrs());
  const memory = { u: null, v: null };
  matrices.forEach((m, k) => splitNested(outers[k], inners[k], m, memory));
  alignAll(outers);
  alignAll(inners);
  return { outer: nodeFromTrs(frames, outers, interpolation), inner: nodeFromTrs(frames, inners, interpolation), loss: null };
}

/** Keys at every frame from `first` to `last`: one node if every frame is T·R·S, else nested. */
function everyFrame(timeline: Timeline, mode: Mode, first: number, last: number, why: string): ObjectPlan {
  const frames: number[] = [];
  const matrices: Float64Array[] = [];
  for (let f = first; f <= last; f++) {
    frames.push(f);
    matrices.push(timeline.evaluate(new Float64Array(16), f, mode));
  }
  const trs = matrices.map(() => createTrs());
  const allTrs = matrices.every((m, k) => toTrs(trs[k], m));
  if (allTrs) alignAll(trs);
  const plan = allTrs ? single(frames, trs, 'LINEAR') : nested(frames, matrices, 'LINEAR');
  const maxError = deviation(timeline, mode, plan);
  return { ...plan, loss: { maxError, reason: `${why}: keyed at every frame ${first} to ${last}${allTrs ? '' : ' on two nested nodes'}` } };
}

/** The plan's local matrix (outer·inner) at frame f into out. */
export function planLocal(out: Float64Array, plan: ObjectPlan, f: number): Float64Array {
  nodeLocal(A, plan.inner, f);
  if (!plan.outer) {
    out.set(A);
    return out;
  }
  nodeLocal(B, plan.outer, f);
  for (let c = 0; c < 4; c++) for (let r = 0; r < 4; r++) {
    out[c * 4 + r] = B[r] * A[c * 4] + B[4 + r] * A[c * 4 + 1] + B[8 + r] * A[c * 4 + 2] + B[12 + r] * A[c * 4 + 3];
  }
  return out;
}

const T3 = new Float64Array(3);
const Q4 = new Float64Array(4);
const S3 = new Float64Array(3);

function nodeLocal(out: Float64Array, node: PlannedNode, f: number): Float64Array {
  T3.set(node.rest.t);
  Q4.set(node.rest.q);
  S3.set(node.rest.s);
  for (const tr of node.tracks) {
    sampleTrack(V, tr, f);
    if (tr.path === 'translation') T3.set(V.subarray(0, 3));
    else if (tr.path === 'rotation') Q4.set(V);
    else S3.set(V.subarray(0, 3));
  }
  return composeTrs(out, T3, Q4, S3);
}

/** Largest deviation of the plan from the timeline at every quarter frame between its first and last key. */
function deviation(timeline: Timeline, mode: Mode, plan: ObjectPlan): number {
  let worst = 0;
  for (let i = timeline.firstFrame * 4; i <= timeline.lastFrame * 4; i++) {
    timeline.evaluate(C, i / 4, mode);
    worst = Math.max(worst, matrixDeviation(C, planLocal(D, plan, i / 4)));
  }
  return worst;
}
