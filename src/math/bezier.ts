// The CSS cubic-bezier timing function (CSS Easing Functions Level 1): a
// curve from (0, 0) to (1, 1) with control points (x1, y1), (x2, y2). An
// input u is mapped by solving x(s) = u for the curve parameter s and
// returning y(s). Curves are stored as six polynomial coefficients,
//   x(s) = ((ax·s + bx)·s + cx)·s,  y(s) = ((ay·s + by)·s + cy)·s,
// at an offset in any number array (so key data packs them in place).
// Invariants: with x1, x2 in [0, 1], x(s) is non-decreasing on [0, 1] (its
// derivative is a non-negative quadratic there), so the root is bracketed
// and unique up to flat spots; the solver keeps the bracket [lo, hi] and
// takes Newton steps inside it, bisecting when a step would leave it, until
// a step is below BEZIER_S_TOLERANCE: s to ~1e-12, hence y to ~1e-11
// (|y'| <= 9 for y1, y2 in [-1, 2]), except where x(s) is so flat that
// rounding in x alone moves y by more (|dy/du|·1e-16 > 1e-9: within ~1e-14
// of u = 1 on curves with x2 ~ 1, or at an inner flat spot, x1 = 1, x2 = 0).
// u <= 0 gives exactly 0, u >= 1 exactly 1.
// Cost: a handful of Newton steps (about 6 multiply-adds each) for usual
// curves, at most BEZIER_MAX_ITERATIONS; no allocation.

/** Numbers a curve takes in a coefficient array. */
export const BEZIER_COEFFICIENTS = 6;
/** The solver stops once a step in s is smaller than this. */
export const BEZIER_S_TOLERANCE = 1e-12;
/** Upper bound on solver steps (bisection alone reaches the tolerance in about 40). */
export const BEZIER_MAX_ITERATIONS = 64;

/**
 * Writes the polynomial coefficients of the curve with control points
 * (x1, y1), (x2, y2) at out[o..o + 6) (ax, bx, cx, ay, by, cy) and returns out.
 */
export function bezierCoefficients<T extends { [i: number]: number }>(out: T, o: number, x1: number, y1: number, x2: number, y2: number): T {
  const cx = 3 * x1;
  const bx = 3 * (x2 - x1) - cx;
  const cy = 3 * y1;
  const by = 3 * (y2 - y1) - cy;
  out[o] = 1 - cx - bx;
  out[o + 1] = bx;
  out[o + 2] = cx;
  out[o + 3] = 1 - cy - by;
  out[o + 4] = by;
  out[o + 5] = cy;
  return out;
}

/** x(s) of the curve whose coefficients start at c[o]. */
export function bezierX(c: ArrayLike<number>, o: number, s: number): number {
  return ((c[o] * s + c[o + 1]) * s + c[o + 2]) * s;
}

/** y(s) of the curve whose coefficients start at c[o]. */
export function bezierY(c: ArrayLike<number>, o: number, s: number): number {
  return ((c[o + 3] * s + c[o + 4]) * s + c[o + 5]) * s;
}

/**
 * The parameter s in [0, 1] with x(s) = u (Newton steps kept inside a
 * shrinking bracket, bisection when a step would leave it); 0 for u <= 0,
 * 1 for u >= 1. Needs x1, x2 in [0, 1].
 */
export function bezierSolve(c: ArrayLike<number>, o: number, u: number): number {
  if (!(u > 0)) return 0;
  if (u >= 1) return 1;
  const ax = c[o], bx = c[o + 1], cx = c[o + 2];
  let lo = 0;
  let hi = 1;
  let s = u;
  for (let i = 0; i < BEZIER_MAX_ITERATIONS; i++) {
    const x = ((ax * s + bx) * s + cx) * s - u;
    if (x === 0) return s;
    if (x > 0) hi = s;
    else lo = s;
    const newton = s - x / ((3 * ax * s + 2 * bx) * s + cx);
    const next = newton >= lo && newton <= hi ? newton : 0.5 * (lo + hi);
    const step = next - s;
    s = next;
    if (step < BEZIER_S_TOLERANCE && step > -BEZIER_S_TOLERANCE) return s;
  }
  return s;
}

/** The eased value y(s) where x(s) = u; exactly 0 at u <= 0 and 1 at u >= 1. */
export function bezierEase(c: ArrayLike<number>, o: number, u: number): number {
  if (!(u > 0)) return 0;
  if (u >= 1) return 1;
  const s = bezierSolve(c, o, u);
  return ((c[o + 3] * s + c[o + 4]) * s + c[o + 5]) * s;
}

const scratch = new Float64Array(BEZIER_COEFFICIENTS);

/** cubic-bezier(x1, y1, x2, y2) at u, as CSS defines it for u in [0, 1] (x1, x2 in [0, 1]). */
export function cubicBezier(x1: number, y1: number, x2: number, y2: number, u: number): number {
  return bezierEase(bezierCoefficients(scratch, 0, x1, y1, x2, y2), 0, u);
}
