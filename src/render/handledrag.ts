// Manipulator drag math, pure: turns pointer rays into the dragged object's
// new LOCAL matrix.
// Invariants: a drag works in a space — 'world' (axes e0, e1, e2 through the
// object's origin) or 'parent' (the parent's axes, i.e. the columns of the
// parent's world matrix, through the object's origin) — and applies the change
// Δ on the left in that space: parent space L1 = Δ·L0; world space
// L1 = P⁻¹·Δ·P·L0. Translation moves along the axis, rotation turns about the
// axis through the object's origin (angles unwrap, so several turns accumulate),
// scale multiplies the stretch along the axis about the origin. Double precision.
// Cost: O(1) per call; nothing allocated.
import { mat4 } from 'gl-matrix';
import type { ManipulatorKind, Mat4Like } from './frame';
import type { ManipulateSpace } from './manipulate';
import { closestOnLine, copyMat4, rayPlane } from './ray';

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
