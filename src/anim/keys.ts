// Per-key data computed when a timeline's keys change, so that evaluating a
// frame is a short kernel: each key's polar decomposition (translation,
// rotation quaternion sign-aligned with the previous key, symmetric stretch),
// the slerp angles to the next key, time-aware Catmull-Rom tangents for
// translation and stretch, squad control points, and the key matrix itself.
// Layout: one Float64Array per timeline, STRIDE numbers per key, fields at
// the offsets below, the fields polar-slerp reads first. A segment's two keys
// are adjacent in memory, so playback touches a few cache lines per object
// rather than a dozen small arrays scattered over the heap.
// Invariants after packKeys: q[k]·q[k-1] >= 0; tangents are per frame, the
// math core's time-aware ones (catmullRomTangent, squadControlPoints): for
// evenly spaced keys the handout's (P[i+1] - P[i-1]) / 2 per segment and
// Shoemake's squad points; end keys use the duplicated-end-key rule (f0 = f1).
// Cost: O(keys) per packing, one polar decomposition per key.
import { catmullRomTangent, decomposeTransform, quatAlign, squadControlPoints } from '../math';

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

/** Packs the keys (sorted frames, one matrix each) into `out` (resized when needed); returns it. */
export function packKeys(out: Float64Array, frames: readonly number[], matrices: readonly Float64Array[]): Float64Array {
  const n = frames.length;
  const data = out.length === n * STRIDE ? out : new Float64Array(n * STRIDE);
  const view = (k: number, field: number, size: number) => data.subarray(k * STRIDE + field, k * STRIDE + field + size);
  for (let k = 0; k < n; k++) {
    data.set(matrices[k], k * STRIDE + M);
    decomposeTransform(view(k, T, 3), view(k, Q, 4), view(k, S, 9), matrices[k]);
    if (k > 0) quatAlign(view(k, Q, 4), view(k, Q, 4), view(k - 1, Q, 4));
  }
  for (let k = 0; k < n; k++) {
    if (n === 1) {
      data.fill(0, DT, QIN);
      data.copyWithin(QIN, Q, Q + 4);
      data.copyWithin(QOUT, Q, Q + 4);
      break;
    }
    const prev = k > 0 ? k - 1 : k;
    const next = k + 1 < n ? k + 1 : k;
    const hPrev = k > 0 ? frames[k] - frames[prev] : frames[next] - frames[k];
    const hNext = k + 1 < n ? frames[next] - frames[k] : hPrev;
    catmullRomTangent(view(k, DT, 3), view(prev, T, 3), view(k, T, 3), view(next, T, 3), hPrev, hNext);
    catmullRomTangent(view(k, DS, 9), view(prev, S, 9), view(k, S, 9), view(next, S, 9), hPrev, hNext);
    squadControlPoints(view(k, QIN, 4), view(k, QOUT, 4), view(prev, Q, 4), view(k, Q, 4), view(next, Q, 4), hPrev, hNext);
  }
  for (let k = 0; k + 1 < n; k++) {
    arc(data, k * STRIDE + ARC, view(k, Q, 4), view(k + 1, Q, 4));
    arc(data, k * STRIDE + ARC + 2, view(k, QOUT, 4), view(k + 1, QIN, 4));
  }
  return data;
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
