// Framing math: axis-aligned boxes (of mesh vertices, and of a box under an
// affine matrix), their bounding spheres, and the camera distance and pose
// that fit a sphere into a view of a given vertical fov and aspect.
// Invariants: a box is a Float64Array(6) [minX, minY, minZ, maxX, maxY, maxZ];
// an empty box has min = +Infinity and max = -Infinity, so unions need no
// special case; camera matrices are camera-to-world, looking down -Z.
// Pure double-precision math, no DOM or WebGL. Cost: O(vertices) for a mesh's
// box, O(1) for everything else; no allocation.

/** A new empty box. */
export function emptyBox(): Float64Array {
  return resetBox(new Float64Array(6));
}

/** Makes `out` empty; returns it. */
export function resetBox(out: Float64Array): Float64Array {
  out[0] = out[1] = out[2] = Infinity;
  out[3] = out[4] = out[5] = -Infinity;
  return out;
}

/** Whether a box holds no point. */
export function isEmptyBox(box: ArrayLike<number>): boolean {
  return !(box[0] <= box[3] && box[1] <= box[4] && box[2] <= box[5]);
}

/** The box of xyz triples `positions` (empty for none); returns out. */
export function boxOfPositions(out: Float64Array, positions: ArrayLike<number>): Float64Array {
  resetBox(out);
  for (let i = 0; i + 2 < positions.length; i += 3) {
    for (let k = 0; k < 3; k++) {
      const v = positions[i + k];
      if (v < out[k]) out[k] = v;
      if (v > out[3 + k]) out[3 + k] = v;
    }
  }
  return out;
}

/**
 * Grows `out` to hold `box` transformed by the affine matrix `m` (column-major,
 * read from `m[offset..offset+15]`): the exact box of the transformed box's
 * eight corners (Arvo's method). An empty `box` leaves `out` as it was.
 */
export function unionTransformedBox(out: Float64Array, box: ArrayLike<number>, m: ArrayLike<number>, offset = 0): Float64Array {
  if (isEmptyBox(box)) return out;
  for (let r = 0; r < 3; r++) {
    let lo = m[offset + 12 + r], hi = lo;
    for (let c = 0; c < 3; c++) {
      const e = m[offset + 4 * c + r];
      const a = e * box[c], b = e * box[3 + c];
      lo += Math.min(a, b);
      hi += Math.max(a, b);
    }
    if (lo < out[r]) out[r] = lo;
    if (hi > out[3 + r]) out[3 + r] = hi;
  }
  return out;
}

/** Writes the box's centre into `outCenter` and returns the half diagonal (the bounding sphere's radius; -1 for an empty box). */
export function boxSphere(outCenter: Float64Array, box: ArrayLike<number>): number {
  if (isEmptyBox(box)) {
    outCenter[0] = outCenter[1] = outCenter[2] = 0;
    return -1;
  }
  for (let k = 0; k < 3; k++) outCenter[k] = (box[k] + box[3 + k]) / 2;
  return Math.hypot(box[3] - box[0], box[4] - box[1], box[5] - box[2]) / 2;
}

/** Half of the narrower of the vertical and horizontal fields of view, in radians. */
export function narrowHalfFov(fovYDeg: number, aspect: number): number {
  const halfY = (fovYDeg * Math.PI) / 360;
  const halfX = Math.atan(Math.max(aspect, 1e-6) * Math.tan(halfY));
  return Math.min(halfY, halfX);
}

/**
 * Distance from a perspective camera to the centre of a sphere of `radius`
 * at which the sphere just fits the view: r / sin(half of the tighter fov).
 */
export function fitDistance(radius: number, fovYDeg: number, aspect: number): number {
  return radius / Math.sin(narrowHalfFov(fovYDeg, aspect));
}

/**
 * The camera `camera` (camera-to-world) moved along its own view axis so it
 * looks straight at `center` from `fitDistance(radius, ...)`: rotation kept,
 * position = center + distance · (camera +Z). Writes out (may alias camera)
 * and returns the distance.
 */
export function frameSphere(
  out: Float64Array, camera: ArrayLike<number>, center: ArrayLike<number>, radius: number, fovYDeg: number, aspect: number,
): number {
  const d = fitDistance(radius, fovYDeg, aspect);
  const len = Math.hypot(camera[8], camera[9], camera[10]) || 1;
  for (let i = 0; i < 12; i++) out[i] = camera[i];
  for (let k = 0; k < 3; k++) out[12 + k] = center[k] + (d * camera[8 + k]) / len;
  out[15] = 1;
  return d;
}
