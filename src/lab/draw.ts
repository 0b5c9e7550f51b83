// Canvas 2D drawing of one lab pane: grid and axes, the corner trails of the
// blend, faint outlines of the poses M0 and M1, and the unit square under the
// current matrix with its four edges in four colours and a dot on its far corner.
// Invariants: world y points up; the origin sits at the canvas centre; the scale
// fits a disc of radius `reach` (shared by both panes, so they compare); draws
// into the canvas's backing size (set by the caller from clientWidth × dpr).
// Cost: O(trail samples) path calls per draw; no allocation.
import type { Mat2 } from './pose';
import { TRAIL_SAMPLES } from './trail';

/** What a pane shows. */
export interface PaneView {
  readonly current: Mat2;
  readonly m0: Mat2;
  readonly m1: Mat2;
  readonly trail: Float64Array;
  /** World radius the view must hold. */
  reach: number;
}

/** Edge colours, in the order bottom (0,0)-(1,0), right, top, left. */
export const EDGE_COLOURS: readonly string[] = ['#ff5d5d', '#4fd67f', '#5aa2ff', '#ffc53d'];
const SQUARE: readonly number[] = [0, 0, 1, 0, 1, 1, 0, 1];
const BG = '#14161b';
const GRID = '#20242c';
const AXIS = '#39404d';
const POSE = '#9aa3b5';

let cx = 0;
let cy = 0;
let k = 1;
let dpr = 1;
let font = '';
const DASH_M0: readonly number[] = [6, 5];
const DASH_M1: readonly number[] = [2, 4];
const dash = [0, 0];
const NO_DASH: number[] = [];
const GRID_STEPS: readonly number[] = [0.5, 1, 2, 5];

function sx(m: Mat2, x: number, y: number): number {
  return cx + k * (m[0] * x + m[2] * y);
}
function sy(m: Mat2, x: number, y: number): number {
  return cy - k * (m[1] * x + m[3] * y);
}

/** Draws a pane into ctx's canvas; `pixelRatio` is the backing pixels per CSS pixel. */
export function drawPane(ctx: CanvasRenderingContext2D, view: PaneView, pixelRatio: number): void {
  const { width, height } = ctx.canvas;
  if (pixelRatio !== dpr || font === '') font = `${12 * pixelRatio}px system-ui, sans-serif`;
  dpr = pixelRatio;
  cx = width / 2;
  cy = height / 2;
  k = Math.min(width, height) / (2 * Math.max(view.reach, 1e-6));
  ctx.fillStyle = BG;
  ctx.fillRect(0, 0, width, height);
  drawGrid(ctx, width, height);
  drawTrails(ctx, view.trail);
  drawOutline(ctx, view.m0, DASH_M0, 'M0');
  drawOutline(ctx, view.m1, DASH_M1, 'M1');
  drawSquare(ctx, view.current);
}

/** The world-to-canvas scale of the last draw (canvas backing pixels per unit). */
export function lastScale(): number {
  return k;
}

function drawGrid(ctx: CanvasRenderingContext2D, width: number, height: number): void {
  const step = k * gridStep();
  ctx.lineWidth = dpr;
  ctx.strokeStyle = GRID;
  ctx.beginPath();
  for (let x = cx % step; x < width; x += step) { ctx.moveTo(x, 0); ctx.lineTo(x, height); }
  for (let y = cy % step; y < height; y += step) { ctx.moveTo(0, y); ctx.lineTo(width, y); }
  ctx.stroke();
  ctx.strokeStyle = AXIS;
  ctx.beginPath();
  ctx.moveTo(0, cy); ctx.lineTo(width, cy);
  ctx.moveTo(cx, 0); ctx.lineTo(cx, height);
  ctx.stroke();
}

/** Grid spacing in world units: 0.5, 1, 2 or 5, keeping lines 24+ CSS px apart. */
function gridStep(): number {
  for (const s of GRID_STEPS) if ((k * s) / dpr >= 24) return s;
  return 10;
}

function drawTrails(ctx: CanvasRenderingContext2D, trail: Float64Array): void {
  ctx.lineWidth = 1.5 * dpr;
  ctx.setLineDash(NO_DASH);
  for (let c = 0; c < 3; c++) {
    ctx.strokeStyle = c === 1 ? 'rgba(255,255,255,0.45)' : 'rgba(255,255,255,0.2)';
    ctx.beginPath();
    for (let j = 0; j < TRAIL_SAMPLES; j++) {
      const i = 2 * (c * TRAIL_SAMPLES + j);
      const x = cx + k * trail[i], y = cy - k * trail[i + 1];
      if (j === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
    }
    ctx.stroke();
  }
}

function tracePolygon(ctx: CanvasRenderingContext2D, m: Mat2): void {
  ctx.beginPath();
  for (let i = 0; i < 8; i += 2) {
    const x = sx(m, SQUARE[i], SQUARE[i + 1]), y = sy(m, SQUARE[i], SQUARE[i + 1]);
    if (i === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
  }
  ctx.closePath();
}

function drawOutline(ctx: CanvasRenderingContext2D, m: Mat2, pattern: readonly number[], label: string): void {
  ctx.lineWidth = 1.5 * dpr;
  ctx.strokeStyle = POSE;
  ctx.globalAlpha = 0.7;
  dash[0] = pattern[0] * dpr;
  dash[1] = pattern[1] * dpr;
  ctx.setLineDash(dash);
  tracePolygon(ctx, m);
  ctx.stroke();
  ctx.setLineDash(NO_DASH);
  ctx.fillStyle = POSE;
  for (let c = 0; c < 2; c++) {
    ctx.beginPath();
    ctx.arc(cx + k * m[2 * c], cy - k * m[2 * c + 1], 4 * dpr, 0, 2 * Math.PI);
    ctx.fill();
  }
  ctx.font = font;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  const pad = 14 * dpr;
  const lx = clamp(sx(m, 1.18, 1.18), pad, ctx.canvas.width - pad);
  const ly = clamp(sy(m, 1.18, 1.18), pad, ctx.canvas.height - pad);
  ctx.fillText(label, lx, ly);
  ctx.globalAlpha = 1;
}

function clamp(v: number, lo: number, hi: number): number {
  return Math.min(Math.max(v, lo), hi);
}

function drawSquare(ctx: CanvasRenderingContext2D, m: Mat2): void {
  ctx.fillStyle = 'rgba(220,230,255,0.10)';
  tracePolygon(ctx, m);
  ctx.fill();
  ctx.lineWidth = 3.5 * dpr;
  ctx.lineCap = 'round';
  for (let e = 0; e < 4; e++) {
    const a = 2 * e, b = (2 * e + 2) % 8;
    ctx.strokeStyle = EDGE_COLOURS[e];
    ctx.beginPath();
    ctx.moveTo(sx(m, SQUARE[a], SQUARE[a + 1]), sy(m, SQUARE[a], SQUARE[a + 1]));
    ctx.lineTo(sx(m, SQUARE[b], SQUARE[b + 1]), sy(m, SQUARE[b], SQUARE[b + 1]));
    ctx.stroke();
  }
  ctx.fillStyle = '#ffffff';
  ctx.beginPath();
  ctx.arc(sx(m, 1, 1), sy(m, 1, 1), 5 * dpr, 0, 2 * Math.PI);
  ctx.fill();
}
