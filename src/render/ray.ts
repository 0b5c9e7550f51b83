// Pointer rays and screen projection: the pure geometry behind picking and
// manipulator dragging. Double precision; no WebGL, no DOM.
// Invariants: pixel coordinates are CSS pixels inside a pane, origin top-left,
// y down; matrices are column-major. Functions write into `out` arguments and
// allocate nothing (scratch lives at module scope). Cost: O(1) each.
import { mat4 } from 'gl-matrix';
import type { Mat4Like } from './frame';

const viewProj = new Float64Array(16);
const inverse = new Float64Array(16);
const scratchA = new Float64Array(16);
const scratchB = new Float64Array(16);

/** Copies 16 numbers of `m` from `offset` into `out`. */
export function copyMat4(out: Float64Array, m: Mat4Like, offset = 0): Float64Array {
  for (let i = 0; i < 16; i++) out[i] = m[offset + i];
  return out;
}

/** Transforms (x, y, z, 1) by column-major `m`, divides by w, writes xyz into out; returns w. */
function transformPoint(out: Float64Array, m: Float64Array, x: number, y: number, z: number): number {
  const w = m[3] * x + m[7] * y + m[11] * z + m[15];
  out[0] = (m[0] * x + m[4] * y + m[8] * z + m[12]) / w;
  out[1] = (m[1] * x + m[5] * y + m[9] * z + m[13]) / w;
  out[2] = (m[2] * x + m[6] * y + m[10] * z + m[14]) / w;
  return w;
}

const near = new Float64Array(3);
const far = new Float64Array(3);

/**
 * The world-space ray under a pointer: `outOrigin` on the near plane, `outDir`
 * unit length pointing into the scene. Works for perspective and orthographic
 * projections. Returns false (outputs untouched) when view x proj is singular.
 */
export function pointerRay(
  outOrigin: Float64Array, outDir: Float64Array,
  view: Mat4Like, proj: Mat4Like, x: number, y: number, width: number, height: number,
): boolean {
  mat4.multiply(viewProj, copyMat4(scratchA, proj), copyMat4(scratchB, view));
  if (!mat4.invert(inverse, viewProj)) return false;
  const nx = (2 * x) / width - 1;
  const ny = 1 - (2 * y) / height;
  transformPoint(near, inverse, nx, ny, -1);
  transformPoint(far, inverse, nx, ny, 1);
  const dx = far[0] - near[0];
  const dy = far[1] - near[1];
  const dz = far[2] - near[2];
  const len = Math.hypot(dx, dy, dz);
  if (!(len > 0)) return false;
  outOrigin[0] = near[0];
  outOrigin[1] = near[1];
  outOrigin[2] = near[2];
  outDir[0] = dx / len;
  outDir[1] = dy / len;
  outDir[2] = dz / len;
  return true;
}

/**
 * Projects world point (x, y, z) by `viewProj` (proj x view) into pane pixels:
 * out = [px, py, ndcDepth]. Returns the clip w; w <= 0 means behind the camera
 * (out is then meaningless).
 */
export function projectPoint(out: Float64Array, viewProjM: Float64Array, x: number, y: number, z: number, width: number, height: number): number {
  const w = transformPoint(out, viewProjM, x, y, z);
  out[0] = ((out[0] + 1) * width) / 2;
  out[1] = ((1 - out[1]) * height) / 2;
  return w;
}

/**
 * Parameter t of the point on line p + t·d closest to the ray o + s·r (s unconstrained).
 * `d` need not be unit length. Returns NaN when the line and ray are parallel.
 */
export function closestOnLine(o: ArrayLike<number>, r: ArrayLike<number>, p: ArrayLike<number>, d: ArrayLike<number>): number {
  const wx = p[0] - o[0];
  const wy = p[1] - o[1];
  const wz = p[2] - o[2];
  const a = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  const b = d[0] * r[0] + d[1] * r[1] + d[2] * r[2];
  const c = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
  const dw = d[0] * wx + d[1] * wy + d[2] * wz;
  const rw = r[0] * wx + r[1] * wy + r[2] * wz;
  const den = a * c - b * b;
  if (!(Math.abs(den) > 1e-12 * a * c)) return NaN;
  return (b * rw - c * dw) / den;
}

/**
 * Ray o + s·r against the plane through p with normal n: writes the hit into `out`
 * and returns s, or NaN when the ray is parallel to the plane (out untouched).
 */
export function rayPlane(out: Float64Array, o: ArrayLike<number>, r: ArrayLike<number>, p: ArrayLike<number>, n: ArrayLike<number>): number {
  const den = r[0] * n[0] + r[1] * n[1] + r[2] * n[2];
  const nn = Math.hypot(n[0], n[1], n[2]) * Math.hypot(r[0], r[1], r[2]);
  if (!(Math.abs(den) > 1e-9 * nn)) return NaN;
  const s = ((p[0] - o[0]) * n[0] + (p[1] - o[1]) * n[1] + (p[2] - o[2]) * n[2]) / den;
  out[0] = o[0] + s * r[0];
  out[1] = o[1] + s * r[1];
  out[2] = o[2] + s * r[2];
  return s;
}

/** Writes proj x view into `out` (both given as any 16-number array). */
export function viewProjection(out: Float64Array, view: Mat4Like, proj: Mat4Like): Float64Array {
  mat4.multiply(out, copyMat4(scratchA, proj), copyMat4(scratchB, view));
  return out;
}
