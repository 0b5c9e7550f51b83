// Per-key data computed when a timeline's keys change, so that evaluating a
// frame is a short kernel: each key's polar decomposition (translation,
// rotation quaternion sign-aligned with the previous key, symmetric stretch),
// the slerp angle to the next key, time-aware Catmull-Rom tangents for
// translation and stretch, and time-aware squad control points.
// Invariants after prepareKeys: q[k]·q[k-1] >= 0; tangents are per frame,
// the math core's time-aware ones (catmullRomTangent, squadControlPoints):
// for evenly spaced keys the handout's (P[i+1] - P[i-1]) / 2 per segment and
// Shoemake's squad points; end keys use the duplicated-end-key rule (f0 = f1).
// Cost: O(keys) per preparation, a polar decomposition per key.
import { catmullRomTangent, decomposeTransform, quatAlign, squadControlPoints } from '../math';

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
  if (keys.length === 1) {
    const key = keys[0];
    key.dt.fill(0);
    key.ds.fill(0);
    key.qIn.set(key.q);
    key.qOut.set(key.q);
  }
  for (let k = 0; k < keys.length && keys.length > 1; k++) {
    const prev = keys[k > 0 ? k - 1 : k];
    const next = keys[k + 1 < keys.length ? k + 1 : k];
    const key = keys[k];
    const hPrev = k > 0 ? key.frame - prev.frame : next.frame - key.frame;
    const hNext = k + 1 < keys.length ? next.frame - key.frame : hPrev;
    catmullRomTangent(key.dt, prev.t, key.t, next.t, hPrev, hNext);
    catmullRomTangent(key.ds, prev.s, key.s, next.s, hPrev, hNext);
    squadControlPoints(key.qIn, key.qOut, prev.q, key.q, next.q, hPrev, hNext);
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
