import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { eulerFromMat3, mat3FromEuler } from '../../../../src/ui/panels/inspector/euler';

const close = (a: ArrayLike<number>, b: ArrayLike<number>, tol: number) => {
  for (let i = 0; i < b.length; i++) expect(Math.abs(a[i] - b[i]), `component ${i}`).toBeLessThan(tol);
};

describe('euler', () => {
  it('reads single-axis rotations (worked by hand)', () => {
    const s = Math.SQRT1_2;
    // 45 degrees about X: columns (1,0,0), (0,c,s), (0,-s,c)
    close(eulerFromMat3(new Float64Array(3), [1, 0, 0, 0, s, s, 0, -s, s]), [45, 0, 0], 1e-9);
    // 90 degrees about Z: x -> y
    close(eulerFromMat3(new Float64Array(3), [0, 1, 0, -1, 0, 0, 0, 0, 1]), [0, 0, 90], 1e-9);
    // 30 degrees about Y: columns (c,0,-s), (0,1,0), (s,0,c)
    const c = Math.cos(Math.PI / 6), n = 0.5;
    close(eulerFromMat3(new Float64Array(3), [c, 0, -n, 0, 1, 0, n, 0, c]), [0, 30, 0], 1e-9);
  });

  it('composes Z after Y after X', () => {
    // x 90 then z 90: the y axis goes to z, then stays z; the x axis goes to y
    const r = mat3FromEuler(new Float64Array(9), [90, 0, 90]);
    close(r, [0, 1, 0, 0, 0, 1, 1, 0, 0], 1e-12);
  });

  it('round-trips any rotation, including gimbal lock', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -179, max: 179, noNaN: true }),
        fc.double({ min: -90, max: 90, noNaN: true }),
        fc.double({ min: -179, max: 179, noNaN: true }),
        (x, y, z) => {
          const r = mat3FromEuler(new Float64Array(9), [x, y, z]);
          const e = eulerFromMat3(new Float64Array(3), r);
          close(mat3FromEuler(new Float64Array(9), e), r, 1e-6);
        },
      ),
    );
    const locked = mat3FromEuler(new Float64Array(9), [20, 90, 35]);
    const e = eulerFromMat3(new Float64Array(3), locked);
    expect(e[2]).toBe(0);
    close(mat3FromEuler(new Float64Array(9), e), locked, 1e-6);
  });
});
