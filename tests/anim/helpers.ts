// Matrices written out by hand for the animation tests (column-major).
import { expect } from 'vitest';

export const I = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
/** Exact 90° and 180° turns about z. */
export const RZ90 = [0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
export const RZ180 = [-1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];

/** Translation by (x, y, z). */
export function tr(x: number, y: number, z: number): number[] {
  return [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, y, z, 1];
}

/** Rotation about z by deg degrees, then translation t. */
export function rz(deg: number, t: [number, number, number] = [0, 0, 0]): number[] {
  const c = Math.cos((deg * Math.PI) / 180);
  const s = Math.sin((deg * Math.PI) / 180);
  return [c, s, 0, 0, -s, c, 0, 0, 0, 0, 1, 0, t[0], t[1], t[2], 1];
}

/** Every entry within tol of the expected matrix. */
export function expectMatrix(actual: ArrayLike<number>, expected: ArrayLike<number>, tol = 1e-14): void {
  expect(actual.length).toBe(expected.length);
  const diff = Array.from(actual, (x, i) => Math.abs(x - expected[i]));
  const worst = Math.max(...diff);
  expect(worst, `got [${Array.from(actual).join(', ')}]`).toBeLessThanOrEqual(tol);
}
