// Manipulator math, pure: handle layout (shared with the drawing in
// manipulator.ts), screen-space hit testing of the axis handles, and the drag
// math that turns pointer rays into the object's new LOCAL matrix.
// Invariants: a drag works in a space — 'world' (axes e0, e1, e2 through the
// object's origin) or 'parent' (the parent's axes, i.e. the columns of the
// parent's world matrix, through the object's origin) — and applies the change
// Δ on the left in that space: parent space L1 = Δ·L0; world space
// L1 = P⁻¹·Δ·P·L0. Translation moves along the axis, rotation turns about the
// axis through the object's origin (angles unwrap, so several turns accumulate),
// scale multiplies the stretch along the axis about the origin. Double precision.
// Cost: O(1) per call (hit testing: 3 x 48 ring samples); nothing allocated.
import { mat4 } from 'gl-matrix';
import type { Manipulator, ManipulatorKind, Mat4Like } from './frame';
import { closestOnLine, copyMat4, projectPoint, rayPlane, viewProjection } from './ray';

/** Handle layout in units of the handle length (the manipulator's `size`). */
export const HANDLE = {
  /** Where arrow and scale shafts start. */
  shaftStart: 0.15,
  /** Where the translate shaft meets its cone. */
  coneStart: 0.78,
  /** Cone base radius. */
  coneRadius: 0.06,
  /** Where the scale shaft meets its box. */
  boxStart: 0.88,
  /** Shaft radius. */
  shaftRadius: 0.012,
  /** Rotate ring radius and tube radius. */
  ringRadius: 0.9,
  ringTube: 0.014,
} as const;

/** Which axes a drag measures against. */
export type ManipulateSpace = 'world' | 'parent';

/**
 * World length of one handle (`sizePx` CSS pixels) at `origin`, for a pane
 * `height` CSS pixels tall. Works for perspective and orthographic `proj`.
 */
export function manipulatorScale(origin: ArrayLike<number>, view: Mat4Like, proj: Mat4Like, height: number, sizePx: number): number {
  // Clip w of the origin: view row 3 then proj row 3 (w = -z_view for perspective, 1 for ortho).
  const x = origin[0], y = origin[1], z = origin[2];
  const vx = view[0] * x + view[4] * y + view[8] * z + view[12];
  const vy = view[1] * x + view[5] * y + view[9] * z + view[13];
  const vz = view[2] * x + view[6] * y + view[10] * z + view[14];
  const w = proj[3] * vx + proj[7] * vy + proj[11] * vz + proj[15];
  return (sizePx * 2 * Math.abs(w)) / (Math.abs(proj[5]) * height);
}

/**
 * The handle directions for a space: identity for 'world'; for 'parent' the
 * parent's axes (columns of its world matrix), each normalized (a zero column
 * falls back to the world axis). Writes a column-major 3x3.
 */
export function manipulatorBasis(out: Float64Array, space: ManipulateSpace, parentWorld: Mat4Like): Float64Array {
  for (let c = 0; c < 3; c++) {
    const x = space === 'parent' ? parentWorld[4 * c] : c === 0 ? 1 : 0;
    const y = space === 'parent' ? parentWorld[4 * c + 1] : c === 1 ? 1 : 0;
    const z = space === 'parent' ? parentWorld[4 * c + 2] : c === 2 ? 1 : 0;
    const len = Math.hypot(x, y, z);
    out[3 * c] = len > 0 ? x / len : c === 0 ? 1 : 0;
    out[3 * c + 1] = len > 0 ? y / len : c === 1 ? 1 : 0;
    out[3 * c + 2] = len > 0 ? z / len : c === 2 ? 1 : 0;
  }
  return out;
}

const vp = new Float64Array(16);
const pa = new Float64Array(3);
const pb = new Float64Array(3);

/** Distance from (px, py) to the segment a-b in 2D. */
function segmentDistance(px: number, py: number, ax: number, ay: number, bx: number, by: number): number {
  const dx = bx - ax, dy = by - ay;
  const len2 = dx * dx + dy * dy;
  const t = len2 > 0 ? Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / len2)) : 0;
  return Math.hypot(px - ax - t * dx, py - ay - t * dy);
}

/** Screen distance from the pointer to the segment between two world points; Infinity if either is behind the camera. */
function worldSegmentDistance(
  px: number, py: number, width: number, height: number,
  ax: number, ay: number, az: number, bx: number, by: number, bz: number,
): number {
  if (projectPoint(pa, vp, ax, ay, az, width, height) <= 0) return Infinity;
  if (projectPoint(pb, vp, bx, by, bz, width, height) <= 0) return Infinity;
  return segmentDistance(px, py, pa[0], pa[1], pb[0], pb[1]);
}

const RING_SAMPLES = 48;

/** Screen distance from the pointer to handle `i` of manipulator `m` whose world handle length is `s`. */
function handleDistance(m: Manipulator, i: number, s: number, px: number, py: number, width: number, height: number): number {
  const o = m.origin, b = m.basis;
  if (m.kind !== 'rotate') {
    const a = s * HANDLE.shaftStart;
    return worldSegmentDistance(px, py, width, height,
      o[0] + a * b[3 * i], o[1] + a * b[3 * i + 1], o[2] + a * b[3 * i + 2],
      o[0] + s * b[3 * i], o[1] + s * b[3 * i + 1], o[2] + s * b[3 * i + 2]);
  }
  const j = (i + 1) % 3, k = (i + 2) % 3, r = s * HANDLE.ringRadius;
  let best = Infinity;
  for (let n = 0; n < RING_SAMPLES; n++) {
    const t0 = (2 * Math.PI * n) / RING_SAMPLES, t1 = (2 * Math.PI * (n + 1)) / RING_SAMPLES;
    const c0 = r * Math.cos(t0), s0 = r * Math.sin(t0), c1 = r * Math.cos(t1), s1 = r * Math.sin(t1);
    best = Math.min(best, worldSegmentDistance(px, py, width, height,
      o[0] + c0 * b[3 * j] + s0 * b[3 * k], o[1] + c0 * b[3 * j + 1] + s0 * b[3 * k + 1], o[2] + c0 * b[3 * j + 2] + s0 * b[3 * k + 2],
      o[0] + c1 * b[3 * j] + s1 * b[3 * k], o[1] + c1 * b[3 * j + 1] + s1 * b[3 * k + 1], o[2] + c1 * b[3 * j + 2] + s1 * b[3 * k + 2]));
  }
  return best;
}

/**
 * The handle under the pointer: axis 0..2, or -1 when none is within
 * `tolerance` CSS pixels. (px, py) are CSS pixels inside a pane of width x height.
 */
export function hitManipulator(
  m: Manipulator, view: Mat4Like, proj: Mat4Like, width: number, height: number, px: number, py: number, tolerance = 8,
): number {
  viewProjection(vp, view, proj);
  const s = manipulatorScale(m.origin, view, proj, height, m.size);
  let best = -1;
  let bestDistance = tolerance;
  for (let i = 0; i < 3; i++) {
    const d = handleDistance(m, i, s, px, py, width, height);
    if (d <= bestDistance) {
      best = i;
      bestDistance = d;
    }
  }
  return best;
}

/** A drag in progress. Create once with `createDrag`, start with `beginDrag`, update with `dragTo`. */
export interface Drag {
  kind: ManipulatorKind;
  axis: number;
  space: ManipulateSpace;
  /** False when the start could not be measured (e.g. a ring seen edge-on); `dragTo` then does nothing. */
  valid: boolean;
  readonly local: Float64Array;
  readonly parent: Float64Array;
  readonly parentInverse: Float64Array;
  /** World origin of the object at the start. */
  readonly origin: Float64Array;
  /** The space's axes in world coordinates, column-major 3x3 (not normalized). */
  readonly axes: Float64Array;
  /** Line parameter (translate, scale) or unwrapped angle (rotate) at the start and last seen. */
  start: number;
  last: number;
}

/** A reusable drag record. */
export function createDrag(): Drag {
  return {
    kind: 'translate', axis: 0, space: 'world', valid: false,
    local: new Float64Array(16), parent: new Float64Array(16), parentInverse: new Float64Array(16),
    origin: new Float64Array(3), axes: new Float64Array(9), start: 0, last: 0,
  };
}

const hit = new Float64Array(3);
const axisDir = new Float64Array(3);

/** The drag's measurement for a ray: line parameter along the axis, or the angle in the axis's plane (NaN if unmeasurable). */
function measure(d: Drag, o: ArrayLike<number>, r: ArrayLike<number>): number {
  const a = d.axes, i = d.axis;
  if (d.kind !== 'rotate') {
    axisDir[0] = a[3 * i]; axisDir[1] = a[3 * i + 1]; axisDir[2] = a[3 * i + 2];
    return closestOnLine(o, r, d.origin, axisDir);
  }
  const j = (i + 1) % 3, k = (i + 2) % 3;
  const jx = a[3 * j], jy = a[3 * j + 1], jz = a[3 * j + 2];
  const kx = a[3 * k], ky = a[3 * k + 1], kz = a[3 * k + 2];
  axisDir[0] = jy * kz - jz * ky; axisDir[1] = jz * kx - jx * kz; axisDir[2] = jx * ky - jy * kx;
  if (Number.isNaN(rayPlane(hit, o, r, d.origin, axisDir))) return NaN;
  const wx = hit[0] - d.origin[0], wy = hit[1] - d.origin[1], wz = hit[2] - d.origin[2];
  // Solve w = u·aj + v·ak (Gram system) for plane coordinates in the space.
  const gjj = jx * jx + jy * jy + jz * jz, gkk = kx * kx + ky * ky + kz * kz, gjk = jx * kx + jy * ky + jz * kz;
  const bj = jx * wx + jy * wy + jz * wz, bk = kx * wx + ky * wy + kz * wz;
  const det = gjj * gkk - gjk * gjk;
  if (!(det > 0)) return NaN;
  const u = (bj * gkk - bk * gjk) / det, v = (bk * gjj - bj * gjk) / det;
  if (u === 0 && v === 0) return NaN;
  return Math.atan2(v, u);
}

/**
 * Starts a drag of handle `axis` at the pointer ray (o, r). `local` is the
 * object's local matrix and `parentWorld` its parent's world matrix (identity
 * for a root). Returns whether the start could be measured.
 */
export function beginDrag(
  d: Drag, kind: ManipulatorKind, axis: number, space: ManipulateSpace,
  local: Mat4Like, parentWorld: Mat4Like, o: ArrayLike<number>, r: ArrayLike<number>,
): boolean {
  d.kind = kind; d.axis = axis; d.space = space;
  copyMat4(d.local, local);
  copyMat4(d.parent, parentWorld);
  const invertible = mat4.invert(d.parentInverse, d.parent) !== null;
  const p = d.parent, l = d.local;
  for (let k = 0; k < 3; k++) d.origin[k] = p[k] * l[12] + p[4 + k] * l[13] + p[8 + k] * l[14] + p[12 + k];
  for (let c = 0; c < 3; c++) {
    for (let k = 0; k < 3; k++) d.axes[3 * c + k] = space === 'parent' ? p[4 * c + k] : c === k ? 1 : 0;
  }
  const m = measure(d, o, r);
  d.start = d.last = m;
  d.valid = Number.isFinite(m) && (space === 'parent' || invertible) && !(kind === 'scale' && Math.abs(m) < 1e-9);
  return d.valid;
}

const delta = new Float64Array(16);
const tmp = new Float64Array(16);

/** Writes Δ = T(c)·A·T(-c) for the drag's current amount `amount` into `delta`. */
function buildDelta(d: Drag, amount: number, cx: number, cy: number, cz: number): void {
  mat4.identity(delta);
  const i = d.axis;
  if (d.kind === 'translate') {
    delta[12 + i] = amount;
    return;
  }
  if (d.kind === 'scale') delta[5 * i] = amount;
  else {
    const j = (i + 1) % 3, k = (i + 2) % 3, c = Math.cos(amount), s = Math.sin(amount);
    // Rotation about e_i taking e_j toward e_k.
    delta[5 * j] = c; delta[4 * j + k] = s; delta[4 * k + j] = -s; delta[5 * k] = c;
  }
  // Conjugate by the translation to the centre: last column = c - A·c.
  delta[12] = cx - (delta[0] * cx + delta[4] * cy + delta[8] * cz);
  delta[13] = cy - (delta[1] * cx + delta[5] * cy + delta[9] * cz);
  delta[14] = cz - (delta[2] * cx + delta[6] * cy + delta[10] * cz);
}

/** The drag's amount for a new measurement: distance along the axis, angle (unwrapped), or scale factor. */
function amountOf(d: Drag, m: number): number {
  if (d.kind === 'translate') return m - d.start;
  if (d.kind === 'scale') {
    const f = m / d.start;
    return Math.abs(f) < 1e-3 ? (f < 0 ? -1e-3 : 1e-3) : f;
  }
  // m is in (-π, π]; last is unwrapped: take the step modulo 2π into [-π, π].
  const step = m - d.last;
  d.last += step - 2 * Math.PI * Math.round(step / (2 * Math.PI));
  return d.last - d.start;
}

/**
 * Continues the drag to the pointer ray (o, r): writes the object's new local
 * matrix into `out` and returns true; returns false (out untouched) when the
 * drag is invalid or the ray cannot be measured (the caller keeps the last pose).
 */
export function dragTo(out: Float64Array, d: Drag, o: ArrayLike<number>, r: ArrayLike<number>): boolean {
  if (!d.valid) return false;
  const m = measure(d, o, r);
  if (!Number.isFinite(m)) return false;
  const amount = amountOf(d, m);
  if (d.space === 'parent') {
    buildDelta(d, amount, d.local[12], d.local[13], d.local[14]);
    mat4.multiply(out, delta, d.local);
    return true;
  }
  buildDelta(d, amount, d.origin[0], d.origin[1], d.origin[2]);
  mat4.multiply(tmp, d.parent, d.local);
  mat4.multiply(tmp, delta, tmp);
  mat4.multiply(out, d.parentInverse, tmp);
  return true;
}
