// Squad: a C1 quaternion spline through rotation keys (Shoemake), with inner
// control points that also work for unevenly spaced keys.
// Between keys q0 and q1 with inner control points c0 (q0's outgoing) and c1
// (q1's incoming): squad(t) = slerp(slerp(q0, q1, t), slerp(c0, c1, t), 2t(1−t)).
// Its body-frame derivative at the ends is q0⁻¹q'(0) = L + 2·log(q0⁻¹c0) and
// q1⁻¹q'(1) = L − 2·log(q1⁻¹c1), L = log(q0⁻¹q1) (per unit t). Control points
// are chosen so that, per frame, both sides of a key have the same angular
// velocity ω = (hNext·d0 + hPrev·d1)/(hPrev + hNext), where d0 = −log(q⁻¹qPrev)/hPrev
// and d1 = log(q⁻¹qNext)/hNext are the secant angular velocities of the two
// neighbouring segments (the Catmull-Rom tangent's weights):
//   outgoing: log(q⁻¹c_out) = (hNext·ω − log(q⁻¹qNext))/2
//   incoming: log(q⁻¹c_in)  = −(hPrev·ω + log(q⁻¹qPrev))/2
// For even spacing both reduce to the classic −(log(q⁻¹qNext) + log(q⁻¹qPrev))/4,
// so evenly spaced equal-angle keys about one axis give exactly constant speed.
// Very uneven spacing next to a large turn can ask for a control point more
// than a half turn from its key; it is then clamped (SQUAD_MAX_CONTROL_LOG),
// giving up C1 at that key rather than wrapping around.
// End rule (the duplicated end key): at the first key pass qPrev = q and
// hPrev = hNext, at the last qNext = q and hNext = hPrev.
// Invariants: the caller sign-aligns the key sequence (quatAlign each key into
// the previous one's hemisphere); inner slerps then take no shortest-path
// flips. `out` may alias any input. Cost: 2 logs, 2 exps, 2 products per key;
// 3 slerps per evaluation; no allocation.
import type { quat, ReadonlyQuat } from 'gl-matrix';
import { quatExp, quatInvert, quatLog, quatMultiply, slerpDirect } from './quat';

/**
 * Largest |log(q⁻¹c)| of an inner control point c (π/2: c at most a half turn
 * from its key). Past it log(exp(·)) would wrap and flip the tangent, so the
 * control point is pulled back; only such extreme keys lose C1 (they stay C0).
 */
export const SQUAD_MAX_CONTROL_LOG = Math.PI / 2;

const INV = new Float64Array(4);
const A = new Float64Array(4);
const B = new Float64Array(4);
const E = new Float64Array(4);
const Q = new Float64Array(4);
const P = new Float64Array(4);

/**
 * Writes the incoming (`outIn`) and outgoing (`outOut`) inner control points of
 * key `q`, whose neighbours `qPrev` and `qNext` lie `hPrev` and `hNext` frames
 * away (both > 0). Keys must be sign-aligned by the caller (quatAlign). Returns
 * `outOut`. `outIn` and `outOut` must be distinct; either may alias an input.
 */
export function squadControlPoints<T extends quat>(
  outIn: quat, outOut: T, qPrev: ReadonlyQuat, q: ReadonlyQuat, qNext: ReadonlyQuat, hPrev: number, hNext: number,
): T {
  for (let i = 0; i < 4; i++) Q[i] = q[i];
  quatInvert(INV, Q);
  quatLog(A, quatMultiply(A, INV, qNext)); // a = log(q⁻¹ qNext)
  quatLog(B, quatMultiply(B, INV, qPrev)); // b = log(q⁻¹ qPrev)
  const inv = 1 / (hPrev + hNext);
  for (let i = 0; i < 3; i++) {
    // ω = (hNext·(−b/hPrev) + hPrev·(a/hNext))/(hPrev + hNext)
    const omega = ((hPrev / hNext) * A[i] - (hNext / hPrev) * B[i]) * inv;
    E[i] = 0.5 * (hNext * omega - A[i]);
    P[i] = -0.5 * (hPrev * omega + B[i]);
  }
  E[3] = 0;
  P[3] = 0;
  clampLog(E);
  clampLog(P);
  quatMultiply(outIn, Q, quatExp(P, P));
  quatMultiply(outOut, Q, quatExp(E, E));
  return outOut;
}

/** Shortens a pure log vector to at most SQUAD_MAX_CONTROL_LOG. */
function clampLog(v: Float64Array): void {
  const n = Math.hypot(v[0], v[1], v[2]);
  if (n > SQUAD_MAX_CONTROL_LOG) {
    const k = SQUAD_MAX_CONTROL_LOG / n;
    v[0] *= k; v[1] *= k; v[2] *= k;
  }
}

/**
 * Squad between keys q0 and q1 with inner control points c0 (q0's outgoing)
 * and c1 (q1's incoming), t ∈ [0, 1]:
 * slerp(slerp(q0, q1, t), slerp(c0, c1, t), 2t(1 − t)). Inputs must be
 * sign-aligned (quatAlign); the slerps here do not flip signs.
 */
export function squad<T extends quat>(out: T, q0: ReadonlyQuat, c0: ReadonlyQuat, c1: ReadonlyQuat, q1: ReadonlyQuat, t: number): T {
  slerpDirect(A, q0, q1, t);
  slerpDirect(B, c0, c1, t);
  return slerpDirect(out, A, B, 2 * t * (1 - t));
}
