// View culling and level of detail, pure: frustum planes from proj·view,
// bounding spheres of transformed meshes, their projected size in pixels, and
// the level chosen from it. Triangle count is what a software rasterizer
// (SwiftShader) pays for, so these decide most of the frame time.
// Invariants: planes are normalized (a, b, c, d) with a·x + b·y + c·z + d >= 0
// inside; a world bounding sphere uses the Frobenius norm of the world 3x3 for
// culling (never smaller than the true largest stretch, so nothing visible is
// culled) and the largest column norm for level of detail (exact without shear).
// Cost: O(1) per item; no allocation.
import type { Mat4Like } from './frame';

/** Pixel radii at which a mesh drops to its next coarser level: level 0 at >= 64 px, 1 at >= 16 px, then 2. */
export const LOD_RADII = [64, 16] as const;

/** The camera facts packing needs for one pane. */
export interface ViewCull {
  /** Six planes, 4 numbers each (left, right, bottom, top, near, far). */
  readonly planes: Float64Array;
  readonly viewProj: Float64Array;
  /** |proj[0]| and |proj[5]| (cot of half the horizontal / vertical field of view for perspective). */
  projX: number;
  projY: number;
  /** Pane height in device pixels. */
  height: number;
}

/** An empty ViewCull to fill with `setViewCull`. */
export function createViewCull(): ViewCull {
  return { planes: new Float64Array(24), viewProj: new Float64Array(16), projX: 1, projY: 1, height: 1 };
}

/** Fills `out` for a pane from its proj·view, proj[0], proj[5] and height in device pixels. */
export function setViewCull(out: ViewCull, viewProj: ArrayLike<number>, projX: number, projY: number, height: number): ViewCull {
  const m = out.viewProj, p = out.planes;
  for (let i = 0; i < 16; i++) m[i] = viewProj[i];
  for (let k = 0; k < 6; k++) {
    const row = k >> 1, sign = k & 1 ? -1 : 1;
    // Plane = row 3 ± row (row of the column-major matrix: m[row], m[4 + row], ...).
    const a = m[3] + sign * m[row], b = m[7] + sign * m[4 + row];
    const c = m[11] + sign * m[8 + row], d = m[15] + sign * m[12 + row];
    const len = Math.hypot(a, b, c) || 1;
    p[4 * k] = a / len; p[4 * k + 1] = b / len; p[4 * k + 2] = c / len; p[4 * k + 3] = d / len;
  }
  out.projX = Math.abs(projX);
  out.projY = Math.abs(projY);
  out.height = height;
  return out;
}

/** Whether a world sphere (x, y, z, r) touches the frustum. */
export function sphereVisible(v: ViewCull, x: number, y: number, z: number, r: number): boolean {
  const p = v.planes;
  for (let k = 0; k < 24; k += 4) if (p[k] * x + p[k + 1] * y + p[k + 2] * z + p[k + 3] < -r) return false;
  return true;
}

/** Projected radius in device pixels of a world sphere; Infinity when it reaches the eye plane. */
export function projectedRadius(v: ViewCull, x: number, y: number, z: number, r: number): number {
  const m = v.viewProj;
  const w = m[3] * x + m[7] * y + m[11] * z + m[15];
  // An orthographic projection has w = 1 everywhere, and r·projY·height/2 is exact.
  const ortho = m[3] === 0 && m[7] === 0 && m[11] === 0;
  if (!ortho && w <= r) return Infinity;
  return (r * v.projY * v.height) / (2 * Math.abs(w));
}

/** How much larger than r·proj/w a sphere's projection may get away from the view centre (perspective stretch). */
const SCREEN_MARGIN = 1.5;

/**
 * Grows the NDC rectangle out = [minX, minY, maxX, maxY] to cover world sphere
 * (x, y, z, r); a sphere reaching the eye plane covers everything ([-1, -1, 1, 1]).
 */
export function growScreenBounds(out: Float64Array, v: ViewCull, x: number, y: number, z: number, r: number): void {
  const m = v.viewProj;
  const w = m[3] * x + m[7] * y + m[11] * z + m[15];
  const ortho = m[3] === 0 && m[7] === 0 && m[11] === 0;
  if (!ortho && w <= r) {
    out[0] = out[1] = -1;
    out[2] = out[3] = 1;
    return;
  }
  const cx = (m[0] * x + m[4] * y + m[8] * z + m[12]) / w;
  const cy = (m[1] * x + m[5] * y + m[9] * z + m[13]) / w;
  const rx = (SCREEN_MARGIN * r * v.projX) / Math.abs(w), ry = (SCREEN_MARGIN * r * v.projY) / Math.abs(w);
  out[0] = Math.min(out[0], cx - rx);
  out[1] = Math.min(out[1], cy - ry);
  out[2] = Math.max(out[2], cx + rx);
  out[3] = Math.max(out[3], cy + ry);
}

/** Level for a projected radius (0 finest), clamped to the levels a mesh has. */
export function lodLevel(radiusPx: number, levels: number): number {
  let level = 0;
  while (level < LOD_RADII.length && radiusPx < LOD_RADII[level]) level++;
  return Math.min(level, levels - 1);
}

/** The culling and LOD radii of world matrix `m` (at `o`) applied to a bounding radius: [Frobenius, largest column]. */
export function stretchBounds(m: Mat4Like, o: number): { frobenius: number; column: number } {
  scratch.frobenius = 0;
  scratch.column = 0;
  for (let c = 0; c < 3; c++) {
    const x = m[o + 4 * c], y = m[o + 4 * c + 1], z = m[o + 4 * c + 2];
    const n2 = x * x + y * y + z * z;
    scratch.frobenius += n2;
    if (n2 > scratch.column) scratch.column = n2;
  }
  scratch.frobenius = Math.sqrt(scratch.frobenius);
  scratch.column = Math.sqrt(scratch.column);
  return scratch;
}

const scratch = { frobenius: 0, column: 0 };
