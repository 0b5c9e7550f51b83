// The graph editor's numbers (design.md 3.10): an object's local motion as
// seven derived channels, sampled under a mode: translation x, y, z; the
// rotation's angle from the previous key (degrees); the stretch's three
// principal values (largest first). Plus each segment's timing curve.
// Invariants: samples come from the timeline's own evaluation (eases and
// modes included), never from the live engine, so sampling disturbs nothing
// but the timeline's seek cursor (a cache). The samples run piece by piece:
// a hold before the first key (when the range starts earlier), one piece per
// segment [f_k, f_k+1] sampled at `perFrame` samples per frame with both ends,
// a hold after the last key; so every key frame appears at the end of one
// piece and the start of the next. The angle is measured from the piece's
// first key (the key at or before the sample; the first key before it), so it
// starts each segment at 0 and drops back at the next key (a sawtooth); the
// other channels are continuous across pieces.
// Cost: O(samples × (evaluation + one polar decomposition + one 3x3 eigen
// solve)); buffers grow to fit and are reused (allocation only on growth).
import { decomposeTransform, symmetricEigen3 } from '../math';
import type { Ease } from './ease';
import { applyEase } from './easeshape';
import type { Mode } from './mode';
import { turnAngle } from './motion';

/** Channels per sample: tx, ty, tz, angle (degrees), s1 >= s2 >= s3. */
export const CHANNELS = 7;
/** The channels' names, in sample order. */
export const CHANNEL_NAMES: readonly string[] = ['x', 'y', 'z', 'angle', 's1', 's2', 's3'];

/** What sampling reads: a Timeline satisfies it. */
export interface ChannelSource {
  evaluate(out: Float64Array, frame: number, mode: Mode): Float64Array;
  frames(): number[];
}

/** Sampled channels: `count` samples, frame i at frames[i], channel c at values[i·CHANNELS + c]. */
export interface ChannelSamples {
  count: number;
  frames: Float64Array;
  values: Float64Array;
}

/** Empty, growable sample buffers. */
export function channelSamples(): ChannelSamples {
  return { count: 0, frames: new Float64Array(0), values: new Float64Array(0) };
}

const m = new Float64Array(16);
const t = new Float64Array(3);
const q = new Float64Array(4);
const qKey = new Float64Array(4);
const s = new Float64Array(9);
const lambda = new Float64Array(3);
const vectors = new Float64Array(9);

/** The pieces sampled for keys over start..end: [from, to] frame pairs, in order. */
export function channelPieces(keys: readonly number[], start: number, end: number): number[] {
  const out: number[] = [];
  const first = keys[0], last = keys[keys.length - 1];
  if (start < first) out.push(start, first);
  for (let k = 0; k + 1 < keys.length; k++) out.push(keys[k], keys[k + 1]);
  if (end > last || keys.length === 1) out.push(last, Math.max(end, last));
  return out;
}

/** Samples in one piece [a, b]: both ends and `perFrame` per frame (2 for a hold). */
function pieceSamples(a: number, b: number, perFrame: number, hold: boolean): number {
  return hold ? 2 : Math.max(1, Math.round((b - a) * perFrame)) + 1;
}

/**
 * Samples the source's channels over start..end (widened to take in every
 * key) under `mode` into `out` (grown when needed) and returns it.
 */
export function sampleChannels(out: ChannelSamples, source: ChannelSource, mode: Mode, start: number, end: number,
  perFrame: number): ChannelSamples {
  const keys = source.frames();
  const pieces = channelPieces(keys, start, end);
  const first = keys[0], last = keys[keys.length - 1];
  let n = 0;
  for (let p = 0; p < pieces.length; p += 2) n += pieceSamples(pieces[p], pieces[p + 1], perFrame, pieces[p] >= last || pieces[p + 1] <= first);
  if (out.frames.length < n) {
    out.frames = new Float64Array(n);
    out.values = new Float64Array(n * CHANNELS);
  }
  let i = 0;
  for (let p = 0; p < pieces.length; p += 2) {
    const a = pieces[p], b = pieces[p + 1];
    const hold = a >= last || b <= first;
    decomposeTransform(t, qKey, s, source.evaluate(m, Math.max(a, first), mode));
    const count = pieceSamples(a, b, perFrame, hold);
    for (let j = 0; j < count; j++) {
      const f = j === count - 1 ? b : a + ((b - a) * j) / (count - 1);
      writeSample(out, i++, f, source.evaluate(m, f, mode));
    }
  }
  out.count = n;
  return out;
}

/** Writes sample i: the frame and the channels of local matrix `local` (qKey holds the piece's key rotation). */
function writeSample(out: ChannelSamples, i: number, frame: number, local: Float64Array): void {
  decomposeTransform(t, q, s, local);
  symmetricEigen3(lambda, vectors, s);
  const o = i * CHANNELS;
  const v = out.values;
  out.frames[i] = frame;
  v[o] = t[0];
  v[o + 1] = t[1];
  v[o + 2] = t[2];
  v[o + 3] = (turnAngle(qKey, q) * 180) / Math.PI;
  v[o + 4] = lambda[2];
  v[o + 5] = lambda[1];
  v[o + 6] = lambda[0];
}

/** The smallest and largest value of channels [from, to) over the samples, as [min, max]. */
export function channelRange(samples: ChannelSamples, from: number, to: number): [number, number] {
  let lo = Infinity, hi = -Infinity;
  for (let i = 0; i < samples.count; i++) {
    for (let c = from; c < to; c++) {
      const x = samples.values[i * CHANNELS + c];
      if (x < lo) lo = x;
      if (x > hi) hi = x;
    }
  }
  return [lo, hi];
}

/**
 * The timing curve of the segment [f0, f1] under `ease`: eased u at
 * `count` (>= 2) evenly spaced frames, into out (frame, eased u pairs).
 */
export function sampleTiming(out: Float64Array, ease: Ease, f0: number, f1: number, count: number): Float64Array {
  for (let j = 0; j < count; j++) {
    const u = j / (count - 1);
    out[2 * j] = f0 + u * (f1 - f0);
    out[2 * j + 1] = applyEase(ease, u);
  }
  return out;
}
