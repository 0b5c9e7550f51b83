// Float64Array storage helpers: identities by default, values copied, wrong
// lengths refused.
import { describe, expect, it } from 'vitest';
import { mat3f, mat4f, quatf, vec3f } from '../../src/math/index';

describe('storage helpers', () => {
  it('allocate identities (zero vector) by default', () => {
    expect(Array.from(mat3f())).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
    expect(Array.from(mat4f())).toEqual([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
    expect(Array.from(quatf())).toEqual([0, 0, 0, 1]);
    expect(Array.from(vec3f())).toEqual([0, 0, 0]);
    expect(mat3f()).toBeInstanceOf(Float64Array);
  });

  it('copy initial values (a new buffer each time) and refuse a wrong length', () => {
    const src = [1, 2, 3];
    const v = vec3f(src);
    src[0] = 9;
    expect(Array.from(v)).toEqual([1, 2, 3]);
    expect(Array.from(quatf(new Float32Array([0.5, 0.5, 0.5, 0.5])))).toEqual([0.5, 0.5, 0.5, 0.5]);
    expect(() => mat3f([1, 2, 3])).toThrow(RangeError);
    expect(() => mat4f(new Float64Array(9))).toThrow('expected 16 values, got 9');
  });
});
