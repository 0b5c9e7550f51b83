// The interpolation kernels, one per mode, in a table keyed by mode. Each
// fills `out` with the local matrix a fraction t in (0, 1) of the way through
// the segment from keys[k] to keys[k + 1]; the timeline has already found
// the segment and handled holds and exact key frames.
// Invariants: kernels read only prepared key data (keys.ts) and module
// scratch, write only `out`, and allocate nothing.
// Cost: step 16 copies; linear-matrix 16 lerps; polar-slerp 12 lerps, two
// sines and a compose; catmull-rom 12 Hermite evaluations, three slerps.
import { composeTransform, hermite, lerpArray, slerpDirect } from '../math';
import type { Mode } from './mode';
import type { Key } from './keys';

/** Writes the matrix at fraction t of segment k into out. */
export type Kernel = (out: Float64Array, keys: readonly Key[], k: number, t: number) => void;

const T = new Float64Array(3);
const Q = new Float64Array(4);
const S = new Float64Array(9);
const QA = new Float64Array(4);
const QB = new Float64Array(4);

/** The key matrix at the start of the segment (held until the next key). */
function step(out: Float64Array, keys: readonly Key[], k: number): void {
  const m = keys[k].matrix;
  for (let i = 0; i < 16; i++) out[i] = m[i];
}

/** The handout's naive approach: every matrix entry lerped on its own. */
function linearMatrix(out: Float64Array, keys: readonly Key[], k: number, t: number): void {
  const a = keys[k].matrix;
  const b = keys[k + 1].matrix;
  for (let i = 0; i < 16; i++) out[i] = a[i] + (b[i] - a[i]) * t;
}

/** Translation and stretch lerped, rotation slerped, recomposed as [R·S t; 0 1]. */
function polarSlerp(out: Float64Array, keys: readonly Key[], k: number, t: number): void {
  const a = keys[k];
  const b = keys[k + 1];
  lerpArray(T, a.t, b.t, t);
  lerpArray(S, a.s, b.s, t);
  slerpPrepared(Q, a.q, b.q, a.omega, a.invSin, t);
  composeTransform(out, T, Q, S);
}

/** Translation and stretch on time-aware Catmull-Rom (Hermite) splines, rotation on squad. */
function catmullRom(out: Float64Array, keys: readonly Key[], k: number, t: number): void {
  const a = keys[k];
  const b = keys[k + 1];
  const h = b.frame - a.frame;
  hermite(T, a.t, a.dt, b.t, b.dt, h, t);
  hermite(S, a.s, a.ds, b.s, b.ds, h, t);
  slerpPrepared(QA, a.q, b.q, a.omega, a.invSin, t);
  slerpPrepared(QB, a.qOut, b.qIn, a.omegaC, a.invSinC, t);
  slerpDirect(Q, QA, QB, 2 * t * (1 - t));
  composeTransform(out, T, Q, S);
}

/** Kernels by mode. */
export const KERNELS: Readonly<Record<Mode, Kernel>> = {
  'step': step,
  'linear-matrix': linearMatrix,
  'polar-slerp': polarSlerp,
  'catmull-rom': catmullRom,
};

/**
 * Slerp between fixed unit quaternions with the angle omega and 1/sin(omega)
 * precomputed (keys.ts); a normalised lerp when the angle is tiny. No
 * shortest-path flip: keys are already sign-aligned.
 */
function slerpPrepared(out: Float64Array, a: Float64Array, b: Float64Array, omega: number, invSin: number, t: number): void {
  let wa: number;
  let wb: number;
  if (invSin === 0) {
    wa = 1 - t;
    wb = t;
  } else {
    wa = Math.sin((1 - t) * omega) * invSin;
    wb = Math.sin(t * omega) * invSin;
  }
  const x = wa * a[0] + wb * b[0], y = wa * a[1] + wb * b[1], z = wa * a[2] + wb * b[2], w = wa * a[3] + wb * b[3];
  const n = 1 / Math.sqrt(x * x + y * y + z * z + w * w);
  out[0] = x * n; out[1] = y * n; out[2] = z * n; out[3] = w * n;
}
