// The graph editor's geometry without any DOM: the visible time window (zoom
// and pan), the lanes' value axes, and the handle math (a handle's pixel
// position from a key's ease, and the ease a dragged handle makes).
// Invariants: a TimeWindow spans at least MIN_SPAN frames; zooming keeps the
// frame under the pointer in place; a dragged handle's x is clamped to
// [0, 1] and its y to [-1, 2] (design.md 3.6) and rounded to HANDLE_STEP, so
// every curve a drag makes is a valid ease; linear and hold keys show handles
// at curves that draw like them (LINEAR_HANDLES, HOLD_HANDLES), so dragging
// one turns the key into a custom curve starting from what was shown.
// Cost: O(1) per call (targetKey: O(log keys)).
import { EASE_X_RANGE, EASE_Y_RANGE, easeCurve, type Ease, type EaseCurve } from '../../../anim';

/** Frames shown: [from, to]. */
export interface TimeWindow {
  from: number;
  to: number;
}

/** A horizontal plot area in CSS pixels. */
export interface PlotBox {
  readonly left: number;
  readonly width: number;
}

/** A lane: its pixel band and its value range (lo at the bottom). */
export interface Lane {
  readonly top: number;
  readonly height: number;
  lo: number;
  hi: number;
}

/** The narrowest window (frames). */
export const MIN_SPAN = 2;
/** Handle coordinates are rounded to this step. */
export const HANDLE_STEP = 0.001;
/** Handles shown for a linear key: cubic-bezier(1/3, 1/3, 2/3, 2/3) is the straight line. */
export const LINEAR_HANDLES: EaseCurve = [1 / 3, 1 / 3, 2 / 3, 2 / 3];
/** Handles shown for a hold key: flat at first (a cubic ease-in, the nearest curve to a hold). */
export const HOLD_HANDLES: EaseCurve = [1 / 3, 0, 2 / 3, 0];

/** The window that shows frames a..b with a margin of `margin` of the span on each side. */
export function fitWindow(a: number, b: number, margin = 0.02): TimeWindow {
  const span = Math.max(MIN_SPAN, b - a);
  const mid = (a + b) / 2;
  return { from: mid - span * (0.5 + margin), to: mid + span * (0.5 + margin) };
}

/** The x pixel of a frame. */
export function frameToX(w: TimeWindow, box: PlotBox, frame: number): number {
  return box.left + ((frame - w.from) / (w.to - w.from)) * box.width;
}

/** The frame at an x pixel. */
export function xToFrame(w: TimeWindow, box: PlotBox, x: number): number {
  return w.from + ((x - box.left) / box.width) * (w.to - w.from);
}

/**
 * Zooms by `factor` (< 1 zooms in) about frame `about`, which stays where it
 * is on screen; the span stays within [MIN_SPAN, maxSpan]. Returns out.
 */
export function zoomWindow(out: TimeWindow, w: TimeWindow, factor: number, about: number, maxSpan: number): TimeWindow {
  const span = w.to - w.from;
  const next = Math.min(Math.max(MIN_SPAN, maxSpan), Math.max(MIN_SPAN, span * factor));
  const k = next / span;
  const from = about - (about - w.from) * k;
  out.from = from;
  out.to = from + next;
  return out;
}

/** Moves the window by `frames` (positive: later frames come into view). Returns out. */
export function panWindow(out: TimeWindow, w: TimeWindow, frames: number): TimeWindow {
  const from = w.from + frames, to = w.to + frames;
  out.from = from;
  out.to = to;
  return out;
}

/** The y pixel of a value in a lane. */
export function valueToY(lane: Lane, v: number): number {
  return lane.top + lane.height - ((v - lane.lo) / (lane.hi - lane.lo)) * lane.height;
}

/** The value at a y pixel in a lane. */
export function yToValue(lane: Lane, y: number): number {
  return lane.lo + ((lane.top + lane.height - y) / lane.height) * (lane.hi - lane.lo);
}

/** A value range [lo, hi] padded by `pad` of its size; a flat range gets ±0.5 around its value. */
export function paddedRange(lo: number, hi: number, pad = 0.08): [number, number] {
  if (!(hi >= lo)) return [-1, 1];
  if (hi - lo < 1e-9) return [lo - 0.5, hi + 0.5];
  const d = (hi - lo) * pad;
  return [lo - d, hi + d];
}

/** The control points a key's handles sit at: its curve, or LINEAR_HANDLES / HOLD_HANDLES. */
export function handleCurve(e: Ease): EaseCurve {
  return easeCurve(e) ?? (e === 'hold' ? HOLD_HANDLES : LINEAR_HANDLES);
}

/** Where handle `which` (1 or 2) of the segment [f0, f1] under `e` sits: { frame, value }. */
export function handlePoint(e: Ease, which: 1 | 2, f0: number, f1: number): { frame: number; value: number } {
  const c = handleCurve(e);
  const x = which === 1 ? c[0] : c[2];
  const y = which === 1 ? c[1] : c[3];
  return { frame: f0 + x * (f1 - f0), value: y };
}

function clampRound(v: number, [lo, hi]: readonly [number, number]): number {
  const r = Math.round(Math.min(hi, Math.max(lo, v)) / HANDLE_STEP) * HANDLE_STEP;
  return Math.min(hi, Math.max(lo, Number(r.toFixed(3)))) + 0; // + 0: no -0 in files
}

/**
 * The curve made by dragging handle `which` of the segment [f0, f1] (whose
 * key has ease `e`) to (frame, value): x = (frame - f0)/(f1 - f0) clamped to
 * [0, 1], y = value clamped to [-1, 2], both rounded to HANDLE_STEP; the
 * other handle stays (rounded too, so a linear key's 1/3 becomes 0.333).
 */
export function dragHandle(e: Ease, which: 1 | 2, f0: number, f1: number, frame: number, value: number): EaseCurve {
  const c = handleCurve(e).map((v, i) => clampRound(v, i % 2 === 0 ? EASE_X_RANGE : EASE_Y_RANGE));
  const x = clampRound((frame - f0) / (f1 - f0), EASE_X_RANGE);
  const y = clampRound(value, EASE_Y_RANGE);
  return which === 1 ? [x, y, c[2], c[3]] : [c[0], c[1], x, y];
}

/**
 * The key whose ease the preset applies to when no dope-sheet keys are
 * selected: the key whose segment holds `frame` (the last key at or before
 * it; the first key when `frame` comes before every key). `keys` ascend.
 */
export function targetKey(keys: readonly number[], frame: number): number {
  let lo = 0, hi = keys.length;
  while (lo < hi) {
    const mid = (lo + hi) >>> 1;
    if (keys[mid] <= frame) lo = mid + 1;
    else hi = mid;
  }
  return keys[Math.max(0, lo - 1)];
}
