// The interpolation kernels, one per mode, in a table keyed by mode (and
// runKernel, the per-frame dispatch by direct calls). Each
// fills `out` with the local matrix a fraction seg.t of the way through the
// segment between the keys packed at d[seg.a..] and d[seg.b..] (keys.ts
// layout); the timeline has already found the segment, applied the ease and
// handled holds and exact key frames. seg.t is in (0, 1) for linear keys;
// an eased seg.t may be anywhere, and outside [0, 1] the timeline calls
// OVERSHOOT_KERNELS, which continue each path past its keys.
// polar-slerp and catmull-rom recompose [R(q)·S t; 0 1] inline (the formula
// of math's composeTransform, checked against it in tests/anim/kernels.test.ts):
// this is the per-frame hot path, and the fused form makes one pass.
// Invariants: kernels read only packed key data, the segment and module
// scratch, write only their output matrices, and allocate nothing. The segment comes in an
// object, not as number arguments, so the polymorphic dispatch never boxes
// a double (nor do the helpers' calls).
// polarSlerpInto is also the engine's fused playback step (the polar-slerp
// kernel and the world product in one pass), there on a copy of the
// segment's two keys (the fields it reads, SLERP_FIELDS of the first and
// SLERP_FIELDS_B of the second, one after the other) in the engine's records.
// Cost: step 16 copies; linear-matrix 16 lerps; polar-slerp 12 lerps, two
// sines, a square root and 27 multiply-adds; catmull-rom 12 Hermite terms and
// three slerps (two with precomputed angles, one with an acos).
import type { Mode } from './mode';
import { ARC, DS, DT, M, Q, QIN, QOUT, S, T } from './keys';

/** The segment being evaluated: offsets of its two packed keys, its length in frames, the fraction. */
export interface Segment {
  a: number;
  b: number;
  h: number;
  t: number;
}

/** Writes the matrix at the segment's fraction into out. */
export type Kernel = (out: Float64Array, d: Float64Array, seg: Segment) => void;

const TS = new Float64Array(12);
const QA = new Float64Array(4);
const QB = new Float64Array(4);
const QC = new Float64Array(4);

/** The key matrix at the start of the segment (held until the next key). */
function step(out: Float64Array, d: Float64Array, seg: Segment): void {
  const a = seg.a + M;
  for (let i = 0; i < 16; i++) out[i] = d[a + i];
}

/** The handout's naive approach: every matrix entry lerped on its own. */
function linearMatrix(out: Float64Array, d: Float64Array, seg: Segment): void {
  const a = seg.a + M;
  const b = seg.b + M;
  const t = seg.t;
  for (let i = 0; i < 16; i++) out[i] = d[a + i] + (d[b + i] - d[a + i]) * t;
}

/** polarSlerpInto's `po` for "the local matrix only". */
export const LOCAL_ONLY = -2;

/** How many numbers of a packed key polarSlerpInto reads at seg.a (translation, quaternion, stretch, arc: keys.ts puts them first). */
export const SLERP_FIELDS = ARC + 2;
/** How many it reads at seg.b (translation, quaternion, stretch). */
export const SLERP_FIELDS_B = S + 9;

/** polar-slerp into out[0..16): the timelines' kernel, polarSlerpInto's local matrix. */
function polarSlerp(out: Float64Array, d: Float64Array, seg: Segment): void {
  polarSlerpInto(out, 0, LOCAL_ONLY, d, seg);
}

/**
 * Translation and stretch lerped, rotation slerped, recomposed, in one pass:
 * the mode the studio plays by default, so nothing here is a call or a trip
 * through scratch memory. For po = LOCAL_ONLY it writes that local matrix
 * into out[o..o+16). Otherwise it is the engine's whole playback step for a
 * node, into its world matrix out[o..o+16): from the local matrix still in
 * registers, out[po..]·local (the parent's world matrix in the same buffer;
 * graph.ts multiplyAffine's terms in its order: the same numbers), or the
 * local matrix itself for po = -1 (a root); there it writes the upper three
 * rows only, since the engine's matrices keep their last row 0 0 0 1, and
 * no local matrix (the engine makes it when asked for, the same way).
 */
export function polarSlerpInto(out: Float64Array, o: number, po: number, d: Float64Array, seg: Segment): void {
  const a = seg.a;
  const b = seg.b;
  const t = seg.t;
  const invSin = d[a + ARC + 1];
  let wa = 1 - t;
  let wb = t;
  if (invSin !== 0) {
    const angle = d[a + ARC];
    wa = Math.sin(wa * angle) * invSin;
    wb = Math.sin(t * angle) * invSin;
  }
  let x = wa * d[a + Q] + wb * d[b + Q];
  let y = wa * d[a + Q + 1] + wb * d[b + Q + 1];
  let z = wa * d[a + Q + 2] + wb * d[b + Q + 2];
  let w = wa * d[a + Q + 3] + wb * d[b + Q + 3];
  const n = 1 / Math.sqrt(x * x + y * y + z * z + w * w);
  x *= n; y *= n; z *= n; w *= n;
  const x2 = x + x, y2 = y + y, z2 = z + z;
  const xx = x * x2, yy = y * y2, zz = z * z2, xy = x * y2, xz = x * z2, yz = y * z2, wx = w * x2, wy = w * y2, wz = w * z2;
  const r00 = 1 - yy - zz, r10 = xy + wz, r20 = xz - wy;
  const r01 = xy - wz, r11 = 1 - xx - zz, r21 = yz + wx;
  const r02 = xz + wy, r12 = yz - wx, r22 = 1 - xx - yy;
  const i = a + S;
  const j = b + S;
  // The stretch's three columns, unrolled (same operations as a loop over them).
  let s0 = d[i] + (d[j] - d[i]) * t;
  let s1 = d[i + 1] + (d[j + 1] - d[i + 1]) * t;
  let s2 = d[i + 2] + (d[j + 2] - d[i + 2]) * t;
  const m0 = r00 * s0 + r01 * s1 + r02 * s2;
  const m1 = r10 * s0 + r11 * s1 + r12 * s2;
  const m2 = r20 * s0 + r21 * s1 + r22 * s2;
  s0 = d[i + 3] + (d[j + 3] - d[i + 3]) * t;
  s1 = d[i + 4] + (d[j + 4] - d[i + 4]) * t;
  s2 = d[i + 5] + (d[j + 5] - d[i + 5]) * t;
  const m4 = r00 * s0 + r01 * s1 + r02 * s2;
  const m5 = r10 * s0 + r11 * s1 + r12 * s2;
  const m6 = r20 * s0 + r21 * s1 + r22 * s2;
  s0 = d[i + 6] + (d[j + 6] - d[i + 6]) * t;
  s1 = d[i + 7] + (d[j + 7] - d[i + 7]) * t;
  s2 = d[i + 8] + (d[j + 8] - d[i + 8]) * t;
  const m8 = r00 * s0 + r01 * s1 + r02 * s2;
  const m9 = r10 * s0 + r11 * s1 + r12 * s2;
  const m10 = r20 * s0 + r21 * s1 + r22 * s2;
  const m12 = d[a + T] + (d[b + T] - d[a + T]) * t;
  const m13 = d[a + T + 1] + (d[b + T + 1] - d[a + T + 1]) * t;
  const m14 = d[a + T + 2] + (d[b + T + 2] - d[a + T + 2]) * t;
  if (po < 0) {
    out[o] = m0; out[o + 1] = m1; out[o + 2] = m2;
    out[o + 4] = m4; out[o + 5] = m5; out[o + 6] = m6;
    out[o + 8] = m8; out[o + 9] = m9; out[o + 10] = m10;
    out[o + 12] = m12; out[o + 13] = m13; out[o + 14] = m14;
    if (po === LOCAL_ONLY) {
      out[o + 3] = 0; out[o + 7] = 0; out[o + 11] = 0; out[o + 15] = 1;
    }
    return;
  }
  const p0 = out[po], p1 = out[po + 1], p2 = out[po + 2];
  const p4 = out[po + 4], p5 = out[po + 5], p6 = out[po + 6];
  const p8 = out[po + 8], p9 = out[po + 9], p10 = out[po + 10];
  const p12 = out[po + 12], p13 = out[po + 13], p14 = out[po + 14];
  out[o] = p0 * m0 + p4 * m1 + p8 * m2;
  out[o + 1] = p1 * m0 + p5 * m1 + p9 * m2;
  out[o + 2] = p2 * m0 + p6 * m1 + p10 * m2;
  out[o + 4] = p0 * m4 + p4 * m5 + p8 * m6;
  out[o + 5] = p1 * m4 + p5 * m5 + p9 * m6;
  out[o + 6] = p2 * m4 + p6 * m5 + p10 * m6;
  out[o + 8] = p0 * m8 + p4 * m9 + p8 * m10;
  out[o + 9] = p1 * m8 + p5 * m9 + p9 * m10;
  out[o + 10] = p2 * m8 + p6 * m9 + p10 * m10;
  out[o + 12] = p0 * m12 + p4 * m13 + p8 * m14 + p12;
  out[o + 13] = p1 * m12 + p5 * m13 + p9 * m14 + p13;
  out[o + 14] = p2 * m12 + p6 * m13 + p10 * m14 + p14;
}

/** Translation and stretch on time-aware Catmull-Rom (Hermite) splines, rotation on squad. */
function catmullRom(out: Float64Array, d: Float64Array, seg: Segment): void {
  const a = seg.a;
  const b = seg.b;
  const t = seg.t;
  splines(d, seg);
  slerpArc(QA, d, a + Q, b + Q, a + ARC, seg);
  slerpArc(QB, d, a + QOUT, b + QIN, a + ARC + 2, seg);
  outer.t = 2 * t * (1 - t);
  slerpUnit(QC, QA, QB, outer);
  compose(out, TS, QC);
}

/**
 * catmull-rom at a parameter outside [0, 1] (an overshooting ease): the
 * Hermite splines extrapolated, the rotation going on along the keys'
 * shortest arc, q0·exp(t·log(q0⁻¹q1)) (design.md 3.6), which squad meets at
 * t = 0 and t = 1.
 */
function catmullRomOvershoot(out: Float64Array, d: Float64Array, seg: Segment): void {
  splines(d, seg);
  slerpArc(QC, d, seg.a + Q, seg.b + Q, seg.a + ARC, seg);
  compose(out, TS, QC);
}

/** TS = the stretch (0..9) and translation (9..12) Hermite segments at seg.t. */
function splines(d: Float64Array, seg: Segment): void {
  const a = seg.a;
  const b = seg.b;
  const t = seg.t;
  const t2 = t * t;
  const t3 = t2 * t;
  const h00 = 2 * t3 - 3 * t2 + 1;
  const h10 = (t3 - 2 * t2 + t) * seg.h;
  const h01 = 3 * t2 - 2 * t3;
  const h11 = (t3 - t2) * seg.h;
  for (let i = 0; i < 3; i++) TS[9 + i] = h00 * d[a + T + i] + h10 * d[a + DT + i] + h01 * d[b + T + i] + h11 * d[b + DT + i];
  for (let i = 0; i < 9; i++) TS[i] = h00 * d[a + S + i] + h10 * d[a + DS + i] + h01 * d[b + S + i] + h11 * d[b + DS + i];
}

/** The parameter of squad's outer slerp, 2t(1 - t). */
const outer: Segment = { a: 0, b: 0, h: 0, t: 0 };

/** Kernels by mode. */
export const KERNELS: Readonly<Record<Mode, Kernel>> = {
  'step': step,
  'linear-matrix': linearMatrix,
  'polar-slerp': polarSlerp,
  'catmull-rom': catmullRom,
};

/**
 * Kernels by mode for a parameter outside [0, 1] (overshoot): lerps and the
 * slerp's sine weights extrapolate as they are (the slerp stays on its great
 * circle: q0·exp(t·log(q0⁻¹q1))); catmull-rom swaps squad for that arc.
 */
export const OVERSHOOT_KERNELS: Readonly<Record<Mode, Kernel>> = {
  'step': step,
  'linear-matrix': linearMatrix,
  'polar-slerp': polarSlerp,
  'catmull-rom': catmullRomOvershoot,
};

/**
 * KERNELS[mode] (OVERSHOOT_KERNELS[mode] when `over`) on the segment, as
 * direct calls: the per-frame path. A table lookup keyed by the mode string
 * is a megamorphic keyed load plus an indirect call per object; comparing
 * the mode with constants (pointer compares for the literals MODES holds)
 * costs less and lets the JIT inline the kernel. Same numbers either way.
 */
export function runKernel(out: Float64Array, d: Float64Array, seg: Segment, mode: Mode, over: boolean): void {
  if (mode === 'polar-slerp') polarSlerp(out, d, seg);
  else if (mode === 'linear-matrix') linearMatrix(out, d, seg);
  else if (mode !== 'catmull-rom') step(out, d, seg);
  else if (over) catmullRomOvershoot(out, d, seg);
  else catmullRom(out, d, seg);
}

/**
 * Slerp at seg.t between the fixed unit quaternions at d[qa..] and d[qb..],
 * with the angle and 1/sin of it precomputed at d[arc], d[arc + 1]; a
 * normalised lerp when the angle is tiny. No flip: keys are sign-aligned.
 */
function slerpArc(out: Float64Array, d: Float64Array, qa: number, qb: number, arc: number, seg: Segment): void {
  const t = seg.t;
  const invSin = d[arc + 1];
  const wa = invSin === 0 ? 1 - t : Math.sin((1 - t) * d[arc]) * invSin;
  const wb = invSin === 0 ? t : Math.sin(t * d[arc]) * invSin;
  const x = wa * d[qa] + wb * d[qb], y = wa * d[qa + 1] + wb * d[qb + 1];
  const z = wa * d[qa + 2] + wb * d[qb + 2], w = wa * d[qa + 3] + wb * d[qb + 3];
  const n = 1 / Math.sqrt(x * x + y * y + z * z + w * w);
  out[0] = x * n; out[1] = y * n; out[2] = z * n; out[3] = w * n;
}

/**
 * Slerp at u.t between any two unit quaternions, without the shortest-path
 * flip (squad's outer interpolation, whose ends are close). Like math's
 * slerpDirect, but without Math.hypot, which allocates in V8.
 */
function slerpUnit(out: Float64Array, a: Float64Array, b: Float64Array, u: Segment): void {
  const t = u.t;
  const omega = Math.acos(Math.min(1, Math.max(-1, a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3])));
  const inv = omega > 1e-6 ? 1 / Math.sin(omega) : 0;
  const wa = inv === 0 ? 1 - t : Math.sin((1 - t) * omega) * inv;
  const wb = inv === 0 ? t : Math.sin(t * omega) * inv;
  const x = wa * a[0] + wb * b[0], y = wa * a[1] + wb * b[1], z = wa * a[2] + wb * b[2], w = wa * a[3] + wb * b[3];
  const n = 1 / Math.sqrt(x * x + y * y + z * z + w * w);
  out[0] = x * n; out[1] = y * n; out[2] = z * n; out[3] = w * n;
}

/** out = [R(q)·s t; 0 1] with s = ts[0..9) and t = ts[9..12) (math's composeTransform, fused). */
function compose(out: Float64Array, ts: Float64Array, q: Float64Array): void {
  const x = q[0], y = q[1], z = q[2], w = q[3];
  const x2 = x + x, y2 = y + y, z2 = z + z;
  const xx = x * x2, yy = y * y2, zz = z * z2, xy = x * y2, xz = x * z2, yz = y * z2, wx = w * x2, wy = w * y2, wz = w * z2;
  const r00 = 1 - yy - zz, r10 = xy + wz, r20 = xz - wy;
  const r01 = xy - wz, r11 = 1 - xx - zz, r21 = yz + wx;
  const r02 = xz + wy, r12 = yz - wx, r22 = 1 - xx - yy;
  for (let c = 0; c < 3; c++) {
    const s0 = ts[3 * c], s1 = ts[3 * c + 1], s2 = ts[3 * c + 2];
    out[4 * c] = r00 * s0 + r01 * s1 + r02 * s2;
    out[4 * c + 1] = r10 * s0 + r11 * s1 + r12 * s2;
    out[4 * c + 2] = r20 * s0 + r21 * s1 + r22 * s2;
    out[4 * c + 3] = 0;
  }
  out[12] = ts[9]; out[13] = ts[10]; out[14] = ts[11]; out[15] = 1;
}
