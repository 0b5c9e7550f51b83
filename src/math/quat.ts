// Unit quaternions [x, y, z, w] as rotations: conversion from and to rotation
// matrices, Hamilton product, inverse, log/exp, sign alignment and slerp.
// Invariants: every function reads its inputs into locals before writing, so
// `out` may alias any input; quaternions are treated as unit (inputs are
// normalised where the formula needs it), results of quatFromMat3 and slerp are
// unit. Cost: O(1), no allocation.
import { quat as glQuat } from 'gl-matrix';
import type { mat3, quat, ReadonlyMat3, ReadonlyQuat } from 'gl-matrix';

/**
 * Unit quaternion of the rotation matrix `m` (column-major), by Shepperd's
 * method: the branch on the largest of trace, m00, m11, m22 keeps the square
 * root away from zero. The result has w ≥ 0.
 */
export function quatFromMat3<T extends quat>(out: T, m: ReadonlyMat3): T {
  const m00 = m[0], m10 = m[1], m20 = m[2], m01 = m[3], m11 = m[4], m21 = m[5], m02 = m[6], m12 = m[7], m22 = m[8];
  const trace = m00 + m11 + m22;
  let x: number, y: number, z: number, w: number;
  if (trace >= m00 && trace >= m11 && trace >= m22) {
    const s = 2 * Math.sqrt(1 + trace); // 4w
    w = 0.25 * s; x = (m21 - m12) / s; y = (m02 - m20) / s; z = (m10 - m01) / s;
  } else if (m00 >= m11 && m00 >= m22) {
    const s = 2 * Math.sqrt(1 + m00 - m11 - m22); // 4x
    w = (m21 - m12) / s; x = 0.25 * s; y = (m01 + m10) / s; z = (m02 + m20) / s;
  } else if (m11 >= m22) {
    const s = 2 * Math.sqrt(1 + m11 - m00 - m22); // 4y
    w = (m02 - m20) / s; x = (m01 + m10) / s; y = 0.25 * s; z = (m12 + m21) / s;
  } else {
    const s = 2 * Math.sqrt(1 + m22 - m00 - m11); // 4z
    w = (m10 - m01) / s; x = (m02 + m20) / s; y = (m12 + m21) / s; z = 0.25 * s;
  }
  const n = (w < 0 ? -1 : 1) / Math.hypot(x, y, z, w);
  out[0] = x * n; out[1] = y * n; out[2] = z * n; out[3] = w * n;
  return out;
}

/** Rotation matrix (column-major) of `q`; a non-unit q is normalised, zero gives I. */
export function mat3FromQuat<T extends mat3>(out: T, q: ReadonlyQuat): T {
  const x = q[0], y = q[1], z = q[2], w = q[3];
  const n2 = x * x + y * y + z * z + w * w;
  const s = n2 > 0 ? 2 / n2 : 0;
  const xx = s * x * x, yy = s * y * y, zz = s * z * z;
  const xy = s * x * y, xz = s * x * z, yz = s * y * z;
  const wx = s * w * x, wy = s * w * y, wz = s * w * z;
  out[0] = 1 - yy - zz; out[1] = xy + wz; out[2] = xz - wy;
  out[3] = xy - wz; out[4] = 1 - xx - zz; out[5] = yz + wx;
  out[6] = xz + wy; out[7] = yz - wx; out[8] = 1 - xx - yy;
  return out;
}

/** Hamilton product a·b (apply b, then a). gl-matrix's is right here. */
export function quatMultiply<T extends quat>(out: T, a: ReadonlyQuat, b: ReadonlyQuat): T {
  glQuat.multiply(out, a, b);
  return out;
}

/** Inverse conjugate(q)/|q|² (gl-matrix's; zero gives zero). */
export function quatInvert<T extends quat>(out: T, q: ReadonlyQuat): T {
  glQuat.invert(out, q);
  return out;
}

/**
 * Logarithm of the rotation `q` (read as q/|q|): the pure quaternion
 * (θ/2·axis, 0) with θ/2 = atan2(|v|, w) ∈ [0, π]. gl-matrix's `quat.ln` puts
 * ln|q| into w, which is not the rotation's log. The log of −1 (axis undefined)
 * is taken about x.
 */
export function quatLog<T extends quat>(out: T, q: ReadonlyQuat): T {
  const x = q[0], y = q[1], z = q[2], w = q[3];
  const r = Math.hypot(x, y, z);
  if (r === 0) {
    out[0] = w < 0 ? Math.PI : 0; out[1] = 0; out[2] = 0; out[3] = 0;
    return out;
  }
  // atan2 stays accurate for tiny r, so no series is needed. The angle scales
  // the unit axis (dividing it by r could overflow); a subnormal vector part is
  // first scaled up exactly by 2^600 so the axis keeps full precision.
  const angle = Math.atan2(r, w);
  const up = r < 1e-290 ? 2 ** 600 : 1;
  const n = Math.hypot(x * up, y * up, z * up);
  const k = angle / n;
  out[0] = x * up * k; out[1] = y * up * k; out[2] = z * up * k; out[3] = 0;
  return out;
}

/** Exponential e^w·(sin|v|/|v|·v, cos|v|); for a pure quaternion a unit one. */
export function quatExp<T extends quat>(out: T, q: ReadonlyQuat): T {
  const x = q[0], y = q[1], z = q[2], w = q[3];
  const r = Math.hypot(x, y, z);
  const e = Math.exp(w);
  const k = e * sinc(r);
  out[0] = x * k; out[1] = y * k; out[2] = z * k; out[3] = e * Math.cos(r);
  return out;
}

/** `q` or `−q`, whichever lies in `ref`'s hemisphere (dot ≥ 0). */
export function quatAlign<T extends quat>(out: T, q: ReadonlyQuat, ref: ReadonlyQuat): T {
  const x = q[0], y = q[1], z = q[2], w = q[3];
  const f = x * ref[0] + y * ref[1] + z * ref[2] + w * ref[3] < 0 ? -1 : 1;
  out[0] = f * x; out[1] = f * y; out[2] = f * z; out[3] = f * w;
  return out;
}

/**
 * Spherical linear interpolation on the shortest path: b is negated when
 * a·b < 0 (a·b = 0 exactly keeps b). Inputs are normalised; the result is unit.
 * Stable for tiny angles: the weights sin((1−t)Ω)/sin Ω and sin(tΩ)/sin Ω are
 * evaluated as ratios of sin(x)/x with a series near 0, and Ω comes from
 * 2·atan2(|a−b|, |a+b|), which is accurate for small and large angles alike.
 */
export function slerp<T extends quat>(out: T, a: ReadonlyQuat, b: ReadonlyQuat, t: number): T {
  return slerpUnit(out, a, b, t, true);
}

/**
 * Slerp without the shortest-path flip (squad's inner interpolation, whose
 * inputs the caller has sign-aligned). Antipodal inputs have no defined path.
 */
export function slerpDirect<T extends quat>(out: T, a: ReadonlyQuat, b: ReadonlyQuat, t: number): T {
  return slerpUnit(out, a, b, t, false);
}

function slerpUnit<T extends quat>(out: T, a: ReadonlyQuat, b: ReadonlyQuat, t: number, shortest: boolean): T {
  const na = 1 / Math.hypot(a[0], a[1], a[2], a[3]);
  let nb = 1 / Math.hypot(b[0], b[1], b[2], b[3]);
  const ax = a[0] * na, ay = a[1] * na, az = a[2] * na, aw = a[3] * na;
  if (shortest && ax * b[0] + ay * b[1] + az * b[2] + aw * b[3] < 0) nb = -nb;
  const bx = b[0] * nb, by = b[1] * nb, bz = b[2] * nb, bw = b[3] * nb;
  const omega = 2 * Math.atan2(
    Math.hypot(ax - bx, ay - by, az - bz, aw - bw),
    Math.hypot(ax + bx, ay + by, az + bz, aw + bw),
  );
  const sOmega = sinc(omega);
  const wa = ((1 - t) * sinc((1 - t) * omega)) / sOmega;
  const wb = (t * sinc(t * omega)) / sOmega;
  const x = wa * ax + wb * bx, y = wa * ay + wb * by, z = wa * az + wb * bz, w = wa * aw + wb * bw;
  const n = 1 / Math.hypot(x, y, z, w);
  out[0] = x * n; out[1] = y * n; out[2] = z * n; out[3] = w * n;
  return out;
}

/** sin(x)/x, with its Taylor series near 0 (exact to double precision). */
export function sinc(x: number): number {
  const ax = Math.abs(x);
  if (ax < 1e-3) {
    const x2 = x * x;
    return 1 - (x2 / 6) * (1 - x2 / 20);
  }
  return Math.sin(x) / x;
}
