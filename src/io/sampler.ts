// glTF 2.0 animation samplers evaluated the way the specification's
// Appendix C defines them (and three.js plays them): STEP holds a key's value
// until the next key; LINEAR lerps vectors and slerps quaternions along the
// shorter arc (the second key is negated when the dot product is negative, so
// a dot of exactly 0 keeps the direction the file gives); CUBICSPLINE is a
// cubic Hermite with the in/out tangents scaled by the segment's duration
// (rotations normalised after). Before the first key the first value holds,
// after the last the last. Used by the importer to key objects and by both
// directions to check that Inbetween's interpolation reproduces glTF's.
// Times here are in the caller's unit (the importer uses frames); tangents
// are per that unit. Invariants: times strictly increase. Cost: one binary
// search plus O(size) per evaluation; no allocation.

/** A glTF interpolation name. */
export type Interpolation = 'STEP' | 'LINEAR' | 'CUBICSPLINE';
/** The TRS paths a channel can animate. */
export type TrsPath = 'translation' | 'rotation' | 'scale';

/** One channel's sampler in plain arrays: `values` holds n·size numbers, or 3·n·size ([in, value, out] per key) for CUBICSPLINE. */
export interface Track {
  path: TrsPath;
  interpolation: Interpolation;
  times: Float64Array;
  values: Float64Array;
  /** 3 for translation and scale, 4 for rotation (x y z w). */
  size: number;
}

/** Index of the last key whose time is <= t (0 when t is before every key). */
export function segmentIndex(times: ArrayLike<number>, t: number): number {
  let lo = 0;
  let hi = times.length - 1;
  if (t >= times[hi]) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >>> 1;
    if (times[mid] <= t) lo = mid;
    else hi = mid;
  }
  return lo;
}

/** The value of key k (CUBICSPLINE: the value between its tangents) into out at offset 0. */
function keyValue(out: Float64Array, tr: Track, k: number): Float64Array {
  const s = tr.size;
  const o = tr.interpolation === 'CUBICSPLINE' ? (3 * k + 1) * s : k * s;
  for (let i = 0; i < s; i++) out[i] = tr.values[o + i];
  return out;
}

/** Writes the track's value at time t into out (length >= size) and returns it. */
export function sampleTrack(out: Float64Array, tr: Track, t: number): Float64Array {
  const n = tr.times.length;
  if (n === 1 || !(t > tr.times[0])) return normalise(keyValue(out, tr, 0), tr);
  const k = segmentIndex(tr.times, t);
  if (k >= n - 1 || tr.interpolation === 'STEP' || t === tr.times[k]) return normalise(keyValue(out, tr, k), tr);
  const t0 = tr.times[k];
  const h = tr.times[k + 1] - t0;
  const u = (t - t0) / h;
  if (tr.interpolation === 'CUBICSPLINE') return normalise(cubic(out, tr, k, h, u), tr);
  if (tr.size === 4) return slerpKeys(out, tr.values, 4 * k, 4 * k + 4, u);
  const s = tr.size;
  for (let i = 0; i < s; i++) out[i] = tr.values[k * s + i] * (1 - u) + tr.values[(k + 1) * s + i] * u;
  return out;
}

function cubic(out: Float64Array, tr: Track, k: number, h: number, u: number): Float64Array {
  const s = tr.size;
  const v = tr.values;
  const u2 = u * u;
  const u3 = u2 * u;
  const h00 = 2 * u3 - 3 * u2 + 1;
  const h10 = (u3 - 2 * u2 + u) * h;
  const h01 = 3 * u2 - 2 * u3;
  const h11 = (u3 - u2) * h;
  const p0 = (3 * k + 1) * s, b0 = (3 * k + 2) * s, a1 = (3 * k + 3) * s, p1 = (3 * k + 4) * s;
  for (let i = 0; i < s; i++) out[i] = h00 * v[p0 + i] + h10 * v[b0 + i] + h01 * v[p1 + i] + h11 * v[a1 + i];
  return out;
}

/** Slerp between the quaternions at v[a..] and v[b..], shorter arc (flip only for a negative dot). */
function slerpKeys(out: Float64Array, v: ArrayLike<number>, a: number, b: number, u: number): Float64Array {
  let dot = v[a] * v[b] + v[a + 1] * v[b + 1] + v[a + 2] * v[b + 2] + v[a + 3] * v[b + 3];
  const sign = dot < 0 ? -1 : 1;
  dot *= sign;
  let wa = 1 - u;
  let wb = u;
  if (dot < 1 - 1e-12) {
    const omega = Math.acos(Math.min(1, dot));
    const inv = 1 / Math.sin(omega);
    wa = Math.sin((1 - u) * omega) * inv;
    wb = Math.sin(u * omega) * inv;
  }
  wb *= sign;
  for (let i = 0; i < 4; i++) out[i] = wa * v[a + i] + wb * v[b + i];
  return normaliseQuat(out);
}

function normalise(out: Float64Array, tr: Track): Float64Array {
  return tr.size === 4 ? normaliseQuat(out) : out;
}

/** Scales out[0..4) to unit length (identity for a zero quaternion). */
export function normaliseQuat(out: Float64Array): Float64Array {
  const n = Math.hypot(out[0], out[1], out[2], out[3]);
  if (n === 0) {
    out[0] = out[1] = out[2] = 0;
    out[3] = 1;
  } else for (let i = 0; i < 4; i++) out[i] /= n;
  return out;
}

/** out = T·R·S as a column-major 4x4 from a translation, a unit quaternion (x y z w) and a scale. */
export function composeTrs(out: Float64Array, t: ArrayLike<number>, q: ArrayLike<number>, s: ArrayLike<number>): Float64Array {
  const x = q[0], y = q[1], z = q[2], w = q[3];
  const x2 = x + x, y2 = y + y, z2 = z + z;
  const xx = x * x2, yy = y * y2, zz = z * z2, xy = x * y2, xz = x * z2, yz = y * z2, wx = w * x2, wy = w * y2, wz = w * z2;
  out[0] = (1 - yy - zz) * s[0]; out[1] = (xy + wz) * s[0]; out[2] = (xz - wy) * s[0]; out[3] = 0;
  out[4] = (xy - wz) * s[1]; out[5] = (1 - xx - zz) * s[1]; out[6] = (yz + wx) * s[1]; out[7] = 0;
  out[8] = (xz + wy) * s[2]; out[9] = (yz - wx) * s[2]; out[10] = (1 - xx - yy) * s[2]; out[11] = 0;
  out[12] = t[0]; out[13] = t[1]; out[14] = t[2]; out[15] = 1;
  return out;
}

/** The largest absolute entry difference of two 4x4 matrices divided by max(1, largest entry of a). */
export function matrixDeviation(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let d = 0;
  let m = 1;
  for (let i = 0; i < 16; i++) {
    d = Math.max(d, Math.abs(a[i] - b[i]));
    m = Math.max(m, Math.abs(a[i]));
  }
  return d / m;
}
