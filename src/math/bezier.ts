// The CSS cubic-bezier timing function (CSS Easing Functions Level 1): a
// curve from (0, 0) to (1, 1) with control points (x1, y1), (x2, y2). An
// input u is mapped by solving x(s) = u for the curve parameter s and
// returning y(s). Curves are stored as six polynomial coefficients,
//   x(s) = ((ax·s + bx)·s + cx)·s,  y(s) = ((ay·s + by)·s + cy)·s,
// at an offset in any number array; the prepared form (bezierPrepare) adds
// a table of s at u = j/256 and per interval a block of a flag and a
// quintic. An interval's first use decides its flag (certify):
// POLYNOMIAL when the quintic Hermite of y(u) over it (matching y, dy/du and
// d²y/du² at both ends, from the table's s) gives the plain solver's y to
// 1e-12 at 17 samples across it; evaluating it is then five multiply-adds.
// Else REFUSED (a few intervals next to a flat spot of x, e.g. ease-in's
// end, ease-out's start, where y(u) has unbounded derivatives): a checked
// Newton step from the table, or the bracketed loop. So a prepared curve is
// written again after bezierPrepare, on first use of each interval, and
// results never depend on which intervals were used first.
// Invariants: with x1, x2 in [0, 1], x(s) is non-decreasing on [0, 1] (its
// derivative is a non-negative quadratic there), so the root is bracketed
// and unique up to flat spots; the solver keeps the bracket [lo, hi] and
// takes Newton steps inside it, bisecting when a step would leave it, until
// a step is below BEZIER_S_TOLERANCE: s to ~1e-12, hence y to ~1e-11
// (|y'| <= 9 for y1, y2 in [-1, 2]), except where x(s) is so flat that
// rounding in x alone moves y by more (|dy/du|·1e-16 > 1e-9: within ~1e-14
// of u = 1 on curves with x2 ~ 1, or at an inner flat spot, x1 = 1, x2 = 0).
// In a REFUSED interval the prepared path accepts its Newton step only when
// a second residual shows the step below the same tolerance, else it runs
// the bracketed loop inside the table interval. u <= 0 gives exactly 0,
// u >= 1 exactly 1.
// bezierEaseAt works in place on a { t } object, so that per-frame callers pass
// and get no double across a call (V8 boxes those where it does not inline).
// Cost: plain solve about 4-5 Newton steps (~6 multiply-adds and a division
// each) for the presets, at most BEZIER_MAX_ITERATIONS; prepared: a quintic
// interval (all but 0-7 of the 256 for the CSS presets) a table lookup and
// five multiply-adds; otherwise one Newton step and one more residual,
// rarely the loop; no allocation. Preparing costs 257 plain solves;
// certifying an interval 17 more, once each. A prepared curve is 2,311
// numbers (18 KB), one per distinct curve (anim/ease.ts shares them).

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

/** Intervals of the prepared table (u = j / 256). */
export const BEZIER_TABLE_INTERVALS = 256;
const N = BEZIER_TABLE_INTERVALS;
/** Offset of the table in a prepared curve: s at each of the N + 1 nodes u = j / N. */
const TABLE = BEZIER_COEFFICIENTS;
/**
 * Offset of the per-interval blocks, BLOCK numbers each (one cache line):
 * the flag (POLYNOMIAL, REFUSED, or UNCHECKED until the interval is first
 * used), then the quintic of y in the interval's local t (6 power-basis
 * coefficients), then one unused number.
 */
const BLOCKS = TABLE + N + 1;
const BLOCK = 8;
/** Numbers a prepared curve takes: the coefficients, the node table, one block per interval. */
export const BEZIER_PREPARED = BLOCKS + BLOCK * N;
/** The checked path's Newton step must be this small for its derivative to stand for the root's. */
const GUESS_STEP = 1e-6;
const POLYNOMIAL = 3;
const REFUSED = 0;
const UNCHECKED = 2;
/** Samples per interval when certifying its quintic (t = k / CERTIFY_SAMPLES, both ends included; its error peaks inside). */
const CERTIFY_SAMPLES = 16;
/** A certified quintic is within this of the plain solver's y at every sample. */
const CERTIFY_TOLERANCE = 1e-12;

/**
 * Writes the prepared curve at out[o..o + BEZIER_PREPARED) and returns out:
 * the coefficients; the table of s at u = j/N, N = 256; then per interval a
 * flag, UNCHECKED here, and room for its quintic. The first evaluation in an
 * interval decides the flag (certify): POLYNOMIAL where the quintic matches
 * the plain solver to 1e-12 in y at 17 samples across the interval, else
 * REFUSED. The flag depends on the curve alone, so results do not depend on
 * which intervals were visited first. Cost: 257 plain solves; each
 * interval's first use ~17 more.
 */
export function bezierPrepare<T extends { [i: number]: number }>(out: T, o: number, x1: number, y1: number, x2: number, y2: number): T {
  bezierCoefficients(out, o, x1, y1, x2, y2);
  const x = [out[o], out[o + 1], out[o + 2]];
  for (let j = 0; j <= N; j++) out[o + TABLE + j] = bezierSolve(x, 0, j / N);
  for (let j = 0; j < N; j++) out[o + BLOCKS + BLOCK * j] = UNCHECKED;
  return out;
}

/** Decides and returns the flag of interval j of the prepared curve at c[o..] (bezierPrepare leaves it UNCHECKED). */
function certify(c: { [i: number]: number }, o: number, j: number): number {
  writeQuintic(c, o, j);
  c[o + BLOCKS + BLOCK * j] = POLYNOMIAL;
  for (let k = 0; k <= CERTIFY_SAMPLES; k++) {
    const u = (j + Math.min(k / CERTIFY_SAMPLES, 1 - 2 ** -20)) / N;
    if (!(u > 0 && u < 1)) continue;
    const fast = bezierEasePrepared(c as ArrayLike<number>, o, u);
    if (!(Math.abs(fast - bezierEase(c as ArrayLike<number>, o, u)) <= CERTIFY_TOLERANCE)) return (c[o + BLOCKS + BLOCK * j] = REFUSED);
  }
  return POLYNOMIAL;
}

/**
 * Writes interval j's quintic: the Hermite polynomial in the local t
 * (u = (j + t) / N) matching y, dy/dt and d²y/dt² at both ends, from the
 * table's s there (dy/du = y'/x', d²y/du² = (y''x' - y'x'')/x'³). Where x is
 * flat at an end the numbers are huge or not finite; such an interval fails
 * certification.
 */
function writeQuintic(c: { [i: number]: number }, o: number, j: number): void {
  const [ax, bx, cx, ay, by, cy] = [c[o], c[o + 1], c[o + 2], c[o + 3], c[o + 4], c[o + 5]];
  const ends = [0, 1].map((e) => {
    const s = c[o + TABLE + j + e];
    const dx = (3 * ax * s + 2 * bx) * s + cx;
    const dy = (3 * ay * s + 2 * by) * s + cy;
    return [((ay * s + by) * s + cy) * s, dy / dx / N, ((6 * ay * s + 2 * by) * dx - dy * (6 * ax * s + 2 * bx)) / (dx * dx * dx) / (N * N)];
  });
  const [[p0, v0, a0], [p1, v1, a1]] = ends;
  const dp = p1 - p0;
  const q = o + BLOCKS + BLOCK * j + 1;
  c[q] = p0;
  c[q + 1] = v0;
  c[q + 2] = a0 / 2;
  c[q + 3] = 10 * dp - 6 * v0 - 4 * v1 - (3 * a0 - a1) / 2;
  c[q + 4] = -15 * dp + 8 * v0 + 7 * v1 + (3 * a0 - 2 * a1) / 2;
  c[q + 5] = 6 * dp - 3 * (v0 + v1) - (a0 - a1) / 2;
}

/**
 * bezierEase for a prepared curve at c[o..]: in a certified interval its
 * quintic; elsewhere a guess between the table's nodes and one Newton step,
 * accepted when the next residual's step is below BEZIER_S_TOLERANCE,
 * otherwise the bracketed loop inside the table interval.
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
  // Kept small so the JIT inlines it into per-frame loops: the quintic here, the rest in easeUnchecked.
  const u = ref.t;
  if (u > 0 && u < 1) {
    const f = u * N;
    const j = f | 0;
    const q = o + BLOCKS + BLOCK * j;
    if (c[q] === POLYNOMIAL) {
      const t = f - j;
      const t2 = t * t;
      // Estrin's scheme: three independent pairs, so the result waits on ~3 multiply-adds, not 5.
      ref.t = c[q + 1] + c[q + 2] * t + t2 * (c[q + 3] + c[q + 4] * t + t2 * (c[q + 5] + c[q + 6] * t));
    } else easeUnchecked(ref, c, o, j);
  } else ref.t = u >= 1 ? 1 : 0;
}

/**
 * bezierEaseAt in interval j when its flag is not POLYNOMIAL: decides an
 * UNCHECKED flag first (certify), then the quintic or, in a REFUSED
 * interval, a guess between the table's nodes and the checked solve.
 */
function easeUnchecked(ref: { t: number }, c: ArrayLike<number>, o: number, j: number): void {
  const u = ref.t;
  const f = u * N;
  const t = f - j;
  const q = o + BLOCKS + BLOCK * j;
  if (c[q] === UNCHECKED && certify(c as { [i: number]: number }, o, j) === POLYNOMIAL) {
    ref.t = u; // certify evaluates samples, maybe through this same ref (bezierEasePrepared's)
    bezierEaseAt(ref, c, o);
    return;
  }
  const p = o + TABLE + j;
  root.u = u;
  root.s = c[p] + (c[p + 1] - c[p]) * t;
  checkedSolve(c, o, p);
  const s = root.s;
  ref.t = ((c[o + 3] * s + c[o + 4]) * s + c[o + 5]) * s;
}

/**
 * The prepared path outside certified intervals (kept out of bezierEaseAt so
 * the hot function stays small enough to inline): from the guess root.s for
 * root.u in the table interval [c[p], c[p + 1]], one Newton step accepted
 * when the next residual's step is below BEZIER_S_TOLERANCE, else the
 * bracketed loop; leaves s in root.s. Numbers travel in `root`, so no double
 * is boxed.
 */
function checkedSolve(c: ArrayLike<number>, o: number, p: number): void {
  const ax = c[o], bx = c[o + 1], cx = c[o + 2];
  const u = root.u;
  const lo = c[p], hi = c[p + 1];
  const s = root.s;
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
