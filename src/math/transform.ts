// Affine 4x4 transforms <-> translation, rotation (unit quaternion) and
// symmetric stretch: M = [R·S t; 0 1] (column-major), R·S the polar
// decomposition of M's upper 3x3 block.
// Not gl-matrix's mat4.getRotation / mat4.decompose: they mean to divide each
// column by its length and read a quaternion off the result, which is only a
// rotation when the 3x3 block is a rotation times an axis-aligned scale; under
// shear or a stretch along turned axes that matrix is not orthogonal and the
// rotation is wrong. In gl-matrix 3.4.4 they even divide the entries of each
// column by the three different column lengths, so any non-uniform scale
// already breaks them (bench/polar.bench.ts measures both effects).
// Invariants: compose(decompose(M)) = M to ~1e-15 relative for affine M (the
// bottom row is assumed to be 0 0 0 1 and is not read). Cost: one polar
// decomposition; no allocation.
import type { mat4, quat, ReadonlyMat4, ReadonlyQuat, ReadonlyMat3, ReadonlyVec3, vec3, mat3 } from 'gl-matrix';
import { polarDecompose } from './polar';
import { mat3FromQuat, quatFromMat3 } from './quat';

const M3 = new Float64Array(9);
const R3 = new Float64Array(9);

/**
 * Splits the affine `m` into translation `outT`, rotation `outQ` (unit, w ≥ 0)
 * and symmetric stretch `outS` (3x3, column-major). Returns the polar
 * decomposition's iteration count.
 */
export function decomposeTransform(outT: vec3, outQ: quat, outS: mat3, m: ReadonlyMat4): number {
  for (let c = 0; c < 3; c++) {
    for (let r = 0; r < 3; r++) M3[c * 3 + r] = m[c * 4 + r];
  }
  const tx = m[12], ty = m[13], tz = m[14];
  const iterations = polarDecompose(R3, outS, M3);
  quatFromMat3(outQ, R3);
  outT[0] = tx; outT[1] = ty; outT[2] = tz;
  return iterations;
}

/** Builds the affine matrix [R(q)·s t; 0 1] into `out` and returns it. */
export function composeTransform<T extends mat4>(out: T, t: ReadonlyVec3, q: ReadonlyQuat, s: ReadonlyMat3): T {
  mat3FromQuat(R3, q);
  for (let c = 0; c < 3; c++) {
    const s0 = s[c * 3], s1 = s[c * 3 + 1], s2 = s[c * 3 + 2];
    for (let r = 0; r < 3; r++) M3[c * 3 + r] = R3[r] * s0 + R3[3 + r] * s1 + R3[6 + r] * s2;
  }
  const tx = t[0], ty = t[1], tz = t[2];
  for (let c = 0; c < 3; c++) {
    out[c * 4] = M3[c * 3]; out[c * 4 + 1] = M3[c * 3 + 1]; out[c * 4 + 2] = M3[c * 3 + 2]; out[c * 4 + 3] = 0;
  }
  out[12] = tx; out[13] = ty; out[14] = tz; out[15] = 1;
  return out;
}
