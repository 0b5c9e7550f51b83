// What an ease does, for editors (the graph editor and dope sheet): whether
// two eases are the same, and the eased parameter of u for drawing timing
// curves. Kept apart from ease.ts, which evaluation and loading need, so
// that code that only editors use loads with them.
// Invariants: pure functions of valid eases (ease.ts).
// applyEase solves with the same math as the engine's loader (bezierSolve),
// not cubicBezier, which the first load does not otherwise need.
// Cost: sameEase O(1); applyEase a few Newton steps, no allocation.
import { bezierCoefficients, bezierSolve } from '../math';
import { CSS_EASES, type Ease } from './ease';

/** Whether two eases are the same (same preset, or equal numbers). */
export function sameEase(a: Ease, b: Ease): boolean {
  if (typeof a === 'string' || typeof b === 'string') return a === b;
  return a[0] === b[0] && a[1] === b[1] && a[2] === b[2] && a[3] === b[3];
}

/**
 * The eased parameter for u in [0, 1] (the graph editor's timing curve):
 * u for linear, 0 before the segment's end for hold (1 at u = 1), the
 * bezier's y otherwise (which may leave [0, 1]: overshoot).
 */
export function applyEase(e: Ease, u: number): number {
  if (e === 'linear') return u;
  if (e === 'hold') return u >= 1 ? 1 : 0;
  if (!(u > 0)) return 0;
  if (u >= 1) return 1;
  const c = typeof e === 'string' ? CSS_EASES[e] : e;
  const k = bezierCoefficients(scratch, 0, c[0], c[1], c[2], c[3]);
  const s = bezierSolve(k, 0, u);
  return ((k[3] * s + k[4]) * s + k[5]) * s;
}

/** Coefficients of the curve being applied (applyEase allocates nothing). */
const scratch = new Float64Array(6);
