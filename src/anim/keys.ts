// Per-key data computed when a timeline's keys change, so that evaluating a
// frame is a short kernel: each key's polar decomposition (translation,
// rotation quaternion sign-aligned with the previous key, symmetric stretch),
// the slerp angle to the next key, time-aware Catmull-Rom tangents for
// translation and stretch, and time-aware squad control points.
// Invariants after prepareKeys: q[k]·q[k-1] >= 0; tangents are per frame;
// for evenly spaced keys the tangents are the handout's (P[i+1] - P[i-1]) / 2
// per segment and the squad points are Shoemake's; end keys behave as if the
// end key were duplicated one interval further out (the handout's f0 = f1).
// Cost: O(keys) per preparation, a polar decomposition per key.
import { decomposeTransform, quatAlign, quatExp, quatInvert, quatLog, quatMultiply } from '../math';

/** One keyframe with its precomputed interpolation data. */
export interface Key {
  readonly frame: number;
  /** The key's local matrix exactly as set (column-major). */
  readonly matrix: Float64Array;
  /** Translation. */
  readonly t: Float64Array;
  /** Rotation, unit, in the previous key's hemisphere. */
  readonly q: Float64Array;
  /** Symmetric stretch (3x3 column-major); holds any reflection. */
  readonly s: Float64Array;
  /** Catmull-Rom tangent of t, per frame. */
  readonly dt: Float64Array;
  /** Catmull-Rom tangent of s, per frame. */
  readonly ds: Float64Array;
  /** Squad control point at the end of the segment arriving here. */
  readonly qIn: Float64Array;
  /** Squad control point at the start of the segment leaving here. */
  readonly qOut: Float64Array;
  /** Segment to the next key: angle between q and the next q, and 1/sin of it (0 when tiny). */
  omega: number;
  invSin: number;
  /** The same for the squad control pair (qOut here, qIn of the next key). */
  omegaC: number;
  invSinC: number;
}

/** A key at `frame` holding a copy of `matrix`; call prepareKeys before evaluating. */
export function createKey(frame: number, matrix: ArrayLike<number>): Key {
  return {
    frame,
    matrix: Float64Array.from(matrix),
    t: new Float64Array(3),
    q: new Float64Array(4),
    s: new Float64Array(9),
    dt: new Float64Array(3),
    ds: new Float64Array(9),
    qIn: new Float64Array(4),
    qOut: new Float64Array(4),
    omega: 0,
    invSin: 0,
    omegaC: 0,
    invSinC: 0,
  };
}

/** Below this angle slerp falls back to a normalised lerp (the weights' limit). */
export const SMALL_ANGLE = 1e-6;

/** Recomputes every key's derived data (keys sorted by frame). */
export function prepareKeys(keys: Key[]): void {
  for (let k = 0; k < keys.length; k++) {
    const key = keys[k];
    decomposeTransform(key.t, key.q, key.s, key.matrix);
    if (k > 0) quatAlign(key.q, key.q, keys[k - 1].q);
  }
  for (let k = 0; k < keys.length; k++) {
    const prev = keys[k > 0 ? k - 1 : k];
    const next = keys[k + 1 < keys.length ? k + 1 : k];
    const key = keys[k];
    const hPrev = k > 0 ? key.frame - prev.frame : next.frame - key.frame;
    const hNext = k + 1 < keys.length ? next.frame - key.frame : hPrev;
    tangent(key.dt, prev.t, next.t, hPrev + hNext);
    tangent(key.ds, prev.s, next.s, hPrev + hNext);
    squadPoints(key, prev.q, next.q, hPrev, hNext);
  }
  for (let k = 0; k + 1 < keys.length; k++) {
    const a = keys[k];
    const b = keys[k + 1];
    a.omega = angle(a.q, b.q);
    a.invSin = a.omega > SMALL_ANGLE ? 1 / Math.sin(a.omega) : 0;
    a.omegaC = angle(a.qOut, b.qIn);
    a.invSinC = a.omegaC > SMALL_ANGLE ? 1 / Math.sin(a.omegaC) : 0;
  }
}

/** out = (next - prev) / span: a central difference (a one-sided one at the ends, halved). */
function tangent(out: Float64Array, prev: Float64Array, next: Float64Array, span: number): void {
  for (let i = 0; i < out.length; i++) out[i] = span > 0 ? (next[i] - prev[i]) / span : 0;
}

const inv = new Float64Array(4);
const rel = new Float64Array(4);
const logPrev = new Float64Array(4);
const logNext = new Float64Array(4);
const step = new Float64Array(4);

/**
 * Squad control points with a time-aware tangent: the log-space angular
 * velocity w = (log(q⁻¹·qNext) - log(q⁻¹·qPrev)) / (hPrev + hNext) is matched
 * by the segments on both sides: qOut = q·exp((hNext·w - Lnext) / 2) and
 * qIn = q·exp((-hPrev·w - Lprev) / 2). For hPrev = hNext both equal
 * Shoemake's q·exp(-(Lnext + Lprev) / 4).
 */
function squadPoints(key: Key, qPrev: Float64Array, qNext: Float64Array, hPrev: number, hNext: number): void {
  const span = hPrev + hNext;
  if (!(span > 0)) {
    key.qIn.set(key.q);
    key.qOut.set(key.q);
    return;
  }
  quatInvert(inv, key.q);
  quatLog(logPrev, quatMultiply(rel, inv, qPrev));
  quatLog(logNext, quatMultiply(rel, inv, qNext));
  for (let i = 0; i < 3; i++) {
    const w = (logNext[i] - logPrev[i]) / span;
    step[i] = (hNext * w - logNext[i]) / 2;
    rel[i] = (-hPrev * w - logPrev[i]) / 2;
  }
  step[3] = 0;
  rel[3] = 0;
  quatMultiply(key.qOut, key.q, quatExp(step, step));
  quatMultiply(key.qIn, key.q, quatExp(rel, rel));
}

/** The angle between two unit quaternions as 4-vectors, accurate at 0 and π/2. */
function angle(a: Float64Array, b: Float64Array): number {
  let d2 = 0;
  let s2 = 0;
  for (let i = 0; i < 4; i++) {
    d2 += (a[i] - b[i]) ** 2;
    s2 += (a[i] + b[i]) ** 2;
  }
  return 2 * Math.atan2(Math.sqrt(d2), Math.sqrt(s2));
}
