// The CSS cubic-bezier timing function (CSS Easing Functions Level 1): a
// curve from (0, 0) to (1, 1) with control points (x1, y1), (x2, y2). An
// input u is mapped by solving x(s) = u for the curve parameter s and
// returning y(s). Curves are stored as six polynomial coefficients,
//   x(s) = ((ax·s + bx)·s + cx)·s,  y(s) = ((ay·s + by)·s + cy)·s,
// at an offset in any number array; the prepared form (bezierPrepare) adds
// a table of s and ds/du at u = j/64 and one flag per interval. Where the
// flag is set, a cubic Hermite guess from the table and one Newton step that
// takes its slope from the same Hermite (no division) finish the solve;
// the flag is set, on the interval's first use, only where that matched
// the plain solver to 1e-12 in y at nine samples across the interval (all
// but the few intervals next to a flat spot of x, e.g. ease-in's end,
// ease-out's start). So a prepared curve is written once more after
// bezierPrepare: each interval's flag, by the first evaluation in it.
// Invariants: with x1, x2 in [0, 1], x(s) is non-decreasing on [0, 1] (its
// derivative is a non-negative quadratic there), so the root is bracketed
// and unique up to flat spots; the solver keeps the bracket [lo, hi] and
// takes Newton steps inside it, bisecting when a step would leave it, until
// a step is below BEZIER_S_TOLERANCE: s to ~1e-12, hence y to ~1e-11
// (|y'| <= 9 for y1, y2 in [-1, 2]), except where x(s) is so flat that
// rounding in x alone moves y by more (|dy/du|·1e-16 > 1e-9: within ~1e-14
// of u = 1 on curves with x2 ~ 1, or at an inner flat spot, x1 = 1, x2 = 0).
// In an interval without the flag the prepared path accepts its Newton step
// only when a second residual shows the step below the same tolerance, else
// it runs the bracketed loop inside the table interval. u <= 0 gives
// exactly 0, u >= 1 exactly 1.
// bezierEaseAt works in place on a { t } object, so that per-frame callers pass
// and get no double across a call (V8 boxes those where it does not inline).
// Cost: plain solve about 4-5 Newton steps (~6 multiply-adds and a division
// each) for the presets, at most BEZIER_MAX_ITERATIONS; prepared, flagged
// interval: a table lookup and ~30 multiply-adds, no division; otherwise
// one Newton step and one more residual, rarely the loop; no allocation.
// Preparing costs 65 plain solves, certifying an interval ~18, once each.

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
  root.u = u;
  root.lo = 0;
  root.hi = 1;
  root.s = u;
  solveIn(c, o, root);
  return root.s;
}

/** A solve in progress: target u, bracket [lo, hi], current s (an object, so no double is boxed in calls). */
interface Root {
  u: number;
  lo: number;
  hi: number;
  s: number;
}

const root: Root = { u: 0, lo: 0, hi: 1, s: 0 };

/** The bracketed Newton / bisection loop from r.s for a root in [r.lo, r.hi]; leaves the root in r.s. */
function solveIn(c: ArrayLike<number>, o: number, r: Root): void {
  const ax = c[o], bx = c[o + 1], cx = c[o + 2];
  const u = r.u;
  let lo = r.lo;
  let hi = r.hi;
  let s = r.s;
  for (let i = 0; i < BEZIER_MAX_ITERATIONS; i++) {
    const x = ((ax * s + bx) * s + cx) * s - u;
    if (x === 0) break;
    if (x > 0) hi = s;
    else lo = s;
    const newton = s - x / ((3 * ax * s + 2 * bx) * s + cx);
    const next = newton >= lo && newton <= hi ? newton : 0.5 * (lo + hi);
    const step = next - s;
    s = next;
    if (step < BEZIER_S_TOLERANCE && step > -BEZIER_S_TOLERANCE) break;
  }
  r.s = s;
}

/** The eased value y(s) where x(s) = u; exactly 0 at u <= 0 and 1 at u >= 1. */
export function bezierEase(c: ArrayLike<number>, o: number, u: number): number {
  if (!(u > 0)) return 0;
  if (u >= 1) return 1;
  const s = bezierSolve(c, o, u);
  return ((c[o + 3] * s + c[o + 4]) * s + c[o + 5]) * s;
}

/** Intervals of the prepared table (u = j / 64). */
export const BEZIER_TABLE_INTERVALS = 64;
const N = BEZIER_TABLE_INTERVALS;
/** Offset of the table in a prepared curve: s and ds/du·(1/64) at each of the 65 nodes. */
const TABLE = BEZIER_COEFFICIENTS;
/** Offset of the per-interval flags: CERTIFIED, REFUSED, or UNCHECKED until the interval is first used. */
const FLAGS = TABLE + 2 * (N + 1);
/** Numbers a prepared curve takes: the coefficients, the node table, one flag per interval. */
export const BEZIER_PREPARED = FLAGS + N;
/** The prepared path's Newton step must be this small for its derivative to stand for the root's. */
const GUESS_STEP = 1e-6;
const CERTIFIED = 1;
const REFUSED = 0;
const UNCHECKED = 2;
/** Samples per interval when certifying it (t = k / CERTIFY_SAMPLES, both ends included). */
const CERTIFY_SAMPLES = 8;
/** A certified interval's one-step results are within this of the plain solver's at every sample. */
const CERTIFY_TOLERANCE = 1e-12;

/**
 * Writes the prepared curve at out[o..o + BEZIER_PREPARED) and returns out:
 * the coefficients; the table of s and the slope ds/du (scaled by the
 * interval 1/64) at u = j/64 (a node where x is flat, slope unbounded, gets
 * the neighbouring secant instead); then per interval a flag, UNCHECKED
 * here. The first evaluation in an interval decides it (certify): CERTIFIED
 * when the one-step path (Hermite guess, one Newton step with the Hermite
 * slope) matches the plain solver to 1e-12 in y at 9 samples across the
 * interval, else REFUSED (near flat spots of x, where the guess is poor;
 * those take the checked path). The flag depends on the curve alone, so
 * results do not depend on which intervals were visited first. Cost: 65
 * plain solves; each interval's first use ~18 more.
 */
export function bezierPrepare<T extends { [i: number]: number }>(out: T, o: number, x1: number, y1: number, x2: number, y2: number): T {
  bezierCoefficients(out, o, x1, y1, x2, y2);
  const c = [out[o], out[o + 1], out[o + 2]];
  const nodes = Array.from({ length: N + 1 }, (_, j) => bezierSolve(c, 0, j / N));
  for (let j = 0; j <= N; j++) {
    const s = nodes[j];
    const dx = (3 * c[0] * s + 2 * c[1]) * s + c[2];
    const secant = (nodes[Math.min(N, j + 1)] - nodes[Math.max(0, j - 1)]) / (Math.min(N, j + 1) - Math.max(0, j - 1));
    out[o + TABLE + 2 * j] = s;
    out[o + TABLE + 2 * j + 1] = dx > 1e-6 ? 1 / (dx * N) : secant;
  }
  for (let j = 0; j < N; j++) out[o + FLAGS + j] = UNCHECKED;
  return out;
}

/** Decides and returns the flag of interval j of the prepared curve at c[o..] (bezierPrepare leaves it UNCHECKED). */
function certify(c: { [i: number]: number }, o: number, j: number): number {
  c[o + FLAGS + j] = CERTIFIED;
  return (c[o + FLAGS + j] = certified(c, o, j) ? CERTIFIED : REFUSED);
}

/**
 * Whether interval j of the prepared curve at c[o..] (its flag set to CERTIFIED)
 * gives the plain solver's y at every sample across it.
 */
function certified(c: { [i: number]: number }, o: number, j: number): boolean {
  for (let k = 0; k <= CERTIFY_SAMPLES; k++) {
    const u = (j + Math.min(k / CERTIFY_SAMPLES, 1 - 2 ** -20)) / N;
    if (!(u > 0 && u < 1)) continue;
    const fast = bezierEasePrepared(c as ArrayLike<number>, o, u);
    if (!(Math.abs(fast - bezierEase(c as ArrayLike<number>, o, u)) <= CERTIFY_TOLERANCE)) return false;
  }
  return true;
}

/**
 * bezierEase for a prepared curve at c[o..]: in a certified interval the
 * one-step path; elsewhere a Hermite guess and one Newton step, accepted when
 * the next residual's step is below BEZIER_S_TOLERANCE, otherwise the
 * bracketed loop inside the table interval.
 */
export function bezierEasePrepared(c: ArrayLike<number>, o: number, u: number): number {
  held.t = u;
  bezierEaseAt(held, c, o);
  return held.t;
}

const held = { t: 0 };

/**
 * bezierEasePrepared in place: replaces ref.t (the input u) by the eased
 * value. For per-frame loops: no double crosses a call boundary, so nothing
 * is boxed even where the JIT does not inline.
 */
export function bezierEaseAt(ref: { t: number }, c: ArrayLike<number>, o: number): void {
  const u = ref.t;
  if (!(u > 0)) {
    ref.t = 0;
    return;
  }
  if (u >= 1) {
    ref.t = 1;
    return;
  }
  const ax = c[o], bx = c[o + 1], cx = c[o + 2];
  const f = u * N;
  const j = f | 0;
  const t = f - j;
  const p = o + TABLE + 2 * j;
  const lo = c[p], m0 = c[p + 1], hi = c[p + 2], m1 = c[p + 3];
  const t2 = t * t, t3 = t2 * t;
  const s = (2 * t3 - 3 * t2 + 1) * lo + (t3 - 2 * t2 + t) * m0 + (3 * t2 - 2 * t3) * hi + (t3 - t2) * m1;
  const ay = c[o + 3], by = c[o + 4], cy = c[o + 5];
  let flag = c[o + FLAGS + j];
  if (flag === UNCHECKED) flag = certify(c as { [i: number]: number }, o, j);
  if (flag === CERTIFIED) {
    // Certified: one Newton step d = -(x(s) - u)·ds/du, the slope from the
    // Hermite for 1 / x'(s), and y(s + d) to first order, y(s) + y'(s)·d
    // (d is below ~1e-6 here, so the rest is below the certified 1e-12).
    const slope = ((6 * t2 - 6 * t) * (lo - hi) + (3 * t2 - 4 * t + 1) * m0 + (3 * t2 - 2 * t) * m1) * N;
    const y = ((ay * s + by) * s + cy) * s;
    const dy = (3 * ay * s + 2 * by) * s + cy;
    ref.t = y - dy * ((((ax * s + bx) * s + cx) * s - u) * slope);
    return;
  }
  root.u = u;
  root.s = s;
  checkedSolve(c, o, p);
  const solved = root.s;
  ref.t = ((ay * solved + by) * solved + cy) * solved;
}

/**
 * The prepared path outside certified intervals (kept out of bezierEaseAt so
 * the hot function stays small enough to inline): from the guess root.s for
 * root.u in the table interval at c[p..], one Newton step accepted when the
 * next residual's step is below BEZIER_S_TOLERANCE, else the bracketed loop;
 * leaves s in root.s. Numbers travel in `root`, so no double is boxed.
 */
function checkedSolve(c: ArrayLike<number>, o: number, p: number): void {
  const ax = c[o], bx = c[o + 1], cx = c[o + 2];
  const u = root.u;
  const lo = c[p], hi = c[p + 2];
  let s = root.s;
  if (!(s >= lo)) s = lo;
  if (!(s <= hi)) s = hi;
  const inv = 1 / ((3 * ax * s + 2 * bx) * s + cx);
  const s1 = s - (((ax * s + bx) * s + cx) * s - u) * inv;
  const step = (((ax * s1 + bx) * s1 + cx) * s1 - u) * inv;
  const d = s1 - s;
  const solved = s1 - step;
  if (step < BEZIER_S_TOLERANCE && step > -BEZIER_S_TOLERANCE && d < GUESS_STEP && d > -GUESS_STEP && solved >= 0 && solved <= 1) {
    root.s = solved;
    return;
  }
  root.lo = Math.max(0, lo - 1e-9);
  root.hi = Math.min(1, hi + 1e-9);
  root.s = s;
  solveIn(c, o, root);
}

const scratch = new Float64Array(BEZIER_COEFFICIENTS);

/** cubic-bezier(x1, y1, x2, y2) at u, as CSS defines it for u in [0, 1] (x1, x2 in [0, 1]). */
export function cubicBezier(x1: number, y1: number, x2: number, y2: number, u: number): number {
  return bezierEase(bezierCoefficients(scratch, 0, x1, y1, x2, y2), 0, u);
}
