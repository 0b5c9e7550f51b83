// Storage helpers for the math core: Float64Array-backed matrices, quaternions
// and vectors in gl-matrix's layouts (column-major matrices, quaternions as
// [x, y, z, w]). These are the only allocating functions of src/math; call them
// when a key is edited or at module scope, never per frame. A Float64Array is
// accepted wherever gl-matrix's mat3/mat4/quat/vec3 types are.
export type {
  mat3, mat4, quat, vec3, ReadonlyMat3, ReadonlyMat4, ReadonlyQuat, ReadonlyVec3,
} from 'gl-matrix';

/** Allocates a 3x3 column-major matrix (identity unless `values` are given). */
export function mat3f(values?: ArrayLike<number>): Float64Array {
  return fill(new Float64Array(9), values, [1, 0, 0, 0, 1, 0, 0, 0, 1]);
}

/** Allocates a 4x4 column-major matrix (identity unless `values` are given). */
export function mat4f(values?: ArrayLike<number>): Float64Array {
  return fill(new Float64Array(16), values, [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
}

/** Allocates a quaternion [x, y, z, w] (identity unless `values` are given). */
export function quatf(values?: ArrayLike<number>): Float64Array {
  return fill(new Float64Array(4), values, [0, 0, 0, 1]);
}

/** Allocates a 3-vector (zero unless `values` are given). */
export function vec3f(values?: ArrayLike<number>): Float64Array {
  return fill(new Float64Array(3), values, [0, 0, 0]);
}

function fill(out: Float64Array, values: ArrayLike<number> | undefined, initial: number[]): Float64Array {
  const src = values ?? initial;
  if (src.length !== out.length) {
    throw new RangeError(`expected ${out.length} values, got ${src.length}`);
  }
  for (let i = 0; i < out.length; i++) out[i] = src[i];
  return out;
}
