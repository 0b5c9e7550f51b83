// The speed plot: the selected object's angular speed (°/frame, upper chart)
// and translational speed (units/frame, lower chart) over the frame range, one
// line per interpolation mode shown, keyframes marked, the current frame as a
// cursor. slerp's constant speed, lerp's sag and squad's smooth joins show here.
// Invariants: entry k of a series is the interval [start + k, start + k + 1]
// (src/anim/motion.ts) and is drawn at its middle, start + k + 0.5; both charts
// share the x axis of the frame range; the y axes start at 0 and end at a
// "nice" ceiling of the largest value shown, or below rare spikes, which are
// then clipped and marked with a triangle (plotCeiling). Text (title, legend, axis labels)
// enters the DOM through textContent; the canvas is sized from clientWidth ×
// devicePixelRatio when drawn; drawing happens only in draw(), which the owner
// calls when something changed. Cost: O(series × frames) path calls per draw,
// no allocation in draw().
import type { Mode } from '../../anim/mode';
import { el } from '../widgets/dom';

/** One line of the plot: a mode's speeds, `count` entries per array. */
export interface SpeedSeries {
  readonly mode: Mode;
  readonly angular: Float64Array;
  readonly linear: Float64Array;
  count: number;
}

/** The colour of each mode's line (shared with the compare-pane labels). */
export const MODE_COLOURS: Readonly<Record<Mode, string>> = {
  'step': '#a7adba',
  'linear-matrix': '#ffad5c',
  'polar-slerp': '#62c6ff',
  'catmull-rom': '#7ee07e',
};

/** The smallest of 1, 2, 2.5, 5 × 10^k that is ≥ v (and 1 for v ≤ 0 or non-finite v). */
export function niceCeiling(v: number): number {
  if (!(v > 0) || !Number.isFinite(v)) return 1;
  const p = 10 ** Math.floor(Math.log10(v));
  for (const f of NICE) if (f * p >= v * (1 - 1e-12)) return f * p;
  return 10 * p;
}
const NICE: readonly number[] = [1, 2, 2.5, 5, 10];

/** The largest of the first `count` entries of each series' angular or linear array. */
export function seriesPeak(series: readonly SpeedSeries[], which: 'angular' | 'linear'): number {
  let peak = 0;
  for (let i = 0; i < series.length; i++) {
    const a = series[i][which];
    for (let k = 0; k < series[i].count; k++) if (a[k] > peak) peak = a[k];
  }
  return peak;
}

/**
 * The y-axis top for one chart: the nice ceiling of the largest value, unless a
 * few spikes (a linear-matrix blend flipping through a flat pose turns up to
 * 180° in one frame) exceed twice the 95th percentile of all entries; then the
 * nice ceiling of 1.25 × that percentile, so the other lines keep their shape
 * and the spikes are drawn clipped. Allocates a sorted copy (on data changes).
 */
export function plotCeiling(series: readonly SpeedSeries[], which: 'angular' | 'linear'): number {
  const peak = seriesPeak(series, which);
  const all: number[] = [];
  for (const s of series) for (let k = 0; k < s.count; k++) all.push(s[which][k]);
  if (all.length === 0) return niceCeiling(peak);
  all.sort((a, b) => a - b);
  const p95 = all[Math.min(all.length - 1, Math.floor(0.95 * all.length))];
  return p95 > 0 && peak > 2 * p95 ? niceCeiling(1.25 * p95) : niceCeiling(peak);
}

/** Formats an axis value: at most 2 decimals, trailing zeros trimmed. */
export function axisLabel(v: number): string {
  return String(Math.round(v * 100) / 100);
}

const PAD_L = 34, PAD_R = 8, PAD_T = 4, GAP = 8, PAD_B = 14;
/** Room at the top of each chart for its title; the axis maximum sits just below it. */
const HEAD = 14;

/** The plot widget: a titled box with a canvas (`data-testid=speed-plot`) and a legend. */
export class SpeedPlot {
  readonly element: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  private readonly title: HTMLElement;
  private readonly legend: HTMLElement;
  private series: readonly SpeedSeries[] = [];
  private keys: readonly number[] = [];
  private start = 0;
  private end = 1;
  private frame = 0;
  private angularMax = 1;
  private linearMax = 1;

  constructor() {
    this.canvas = el('canvas', { class: 'speed-canvas', testid: 'speed-plot', attrs: { role: 'img' } });
    this.title = el('span', { class: 'speed-title' });
    this.legend = el('span', { class: 'speed-legend' });
    this.element = el('section', { class: 'speed-box', attrs: { 'aria-label': 'Speed plot' } }, [
      el('div', { class: 'speed-head' }, [this.title, this.legend]),
      this.canvas,
    ]);
  }

  /**
   * Sets what is plotted: the series (kept by reference; call again after
   * refilling them), the key frames, the frame range and the object's name.
   */
  setData(series: readonly SpeedSeries[], keys: readonly number[], start: number, end: number, name: string): void {
    this.series = series;
    this.keys = keys;
    this.start = start;
    this.end = Math.max(end, start + 1);
    this.angularMax = plotCeiling(series, 'angular');
    this.linearMax = plotCeiling(series, 'linear');
    this.title.textContent = name ? `Speed · ${name}` : 'Speed · no object selected';
    this.legend.replaceChildren(...series.map((s) => legendItem(s.mode)));
    const modes = series.map((s) => s.mode).join(' ');
    this.canvas.dataset.modes = modes;
    this.canvas.dataset.peakAngular = axisLabel(seriesPeak(series, 'angular'));
    this.canvas.dataset.peakLinear = axisLabel(seriesPeak(series, 'linear'));
    this.canvas.setAttribute('aria-label', `Angular and translational speed of ${name || 'nothing'} per frame (${modes})`);
  }

  /** Moves the current-frame cursor (draw() shows it). */
  setFrame(frame: number): void {
    this.frame = frame;
  }

  /** Redraws the canvas at its current CSS size. */
  draw(): void {
    const ctx = this.canvas.getContext('2d');
    if (!ctx) return;
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(this.canvas.clientWidth * dpr));
    const h = Math.max(1, Math.round(this.canvas.clientHeight * dpr));
    if (this.canvas.width !== w || this.canvas.height !== h) {
      this.canvas.width = w;
      this.canvas.height = h;
    }
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const cw = w / dpr, ch = h / dpr;
    ctx.clearRect(0, 0, cw, ch);
    const chartH = (ch - PAD_T - GAP - PAD_B) / 2;
    this.chart(ctx, cw, PAD_T, chartH, 'angular', this.angularMax, 'turn, °/frame');
    this.chart(ctx, cw, PAD_T + chartH + GAP, chartH, 'linear', this.linearMax, 'move, units/frame');
    this.frameAxis(ctx, cw, ch);
  }

  private x(frame: number, cw: number): number {
    return PAD_L + ((frame - this.start) / (this.end - this.start)) * (cw - PAD_L - PAD_R);
  }

  private chart(ctx: CanvasRenderingContext2D, cw: number, top: number, height: number,
    which: 'angular' | 'linear', max: number, title: string): void {
    const left = PAD_L, right = cw - PAD_R, bottom = top + height;
    ctx.fillStyle = '#191b20';
    ctx.fillRect(left, top, right - left, height);
    ctx.strokeStyle = '#2c3038';
    ctx.lineWidth = 1;
    ctx.beginPath();
    const mid = Math.round(bottom - (height - HEAD) / 2) + 0.5;
    ctx.moveTo(left, mid); ctx.lineTo(right, mid);
    ctx.moveTo(left, top + HEAD + 0.5); ctx.lineTo(right, top + HEAD + 0.5);
    ctx.stroke();
    this.keyLines(ctx, cw, top, bottom);
    for (let i = 0; i < this.series.length; i++) this.line(ctx, cw, this.series[i], this.series[i][which], top, height, max);
    this.cursor(ctx, cw, top, bottom);
    ctx.fillStyle = '#9298a5';
    ctx.font = '10px system-ui, sans-serif';
    ctx.textAlign = 'right';
    ctx.textBaseline = 'middle';
    ctx.fillText(axisLabel(max), left - 4, top + HEAD);
    ctx.textBaseline = 'bottom';
    ctx.fillText('0', left - 4, bottom);
    ctx.textAlign = 'left';
    ctx.textBaseline = 'top';
    ctx.fillStyle = 'rgba(190, 196, 208, 0.85)';
    ctx.fillText(title, left + 4, top + 2);
  }

  private keyLines(ctx: CanvasRenderingContext2D, cw: number, top: number, bottom: number): void {
    ctx.strokeStyle = 'rgba(240, 194, 58, 0.35)';
    ctx.fillStyle = '#f0c23a';
    ctx.beginPath();
    for (let i = 0; i < this.keys.length; i++) {
      const f = this.keys[i];
      if (f < this.start || f > this.end) continue;
      const x = Math.round(this.x(f, cw)) + 0.5;
      ctx.moveTo(x, top); ctx.lineTo(x, bottom);
    }
    ctx.stroke();
    for (let i = 0; i < this.keys.length; i++) {
      const f = this.keys[i];
      if (f < this.start || f > this.end) continue;
      const x = this.x(f, cw);
      ctx.beginPath();
      ctx.moveTo(x, bottom - 7); ctx.lineTo(x + 3.5, bottom - 3.5); ctx.lineTo(x, bottom); ctx.lineTo(x - 3.5, bottom - 3.5);
      ctx.fill();
    }
  }

  private line(ctx: CanvasRenderingContext2D, cw: number, s: SpeedSeries, values: Float64Array,
    top: number, height: number, max: number): void {
    ctx.strokeStyle = MODE_COLOURS[s.mode];
    ctx.lineWidth = 1.75;
    ctx.lineJoin = 'round';
    ctx.beginPath();
    for (let k = 0; k < s.count; k++) {
      const x = this.x(this.start + k + 0.5, cw);
      const y = top + height - (Math.min(values[k], max) / max) * (height - HEAD);
      if (k === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
    }
    ctx.stroke();
    ctx.fillStyle = MODE_COLOURS[s.mode];
    for (let k = 0; k < s.count; k++) {
      if (values[k] <= max) continue;
      const x = this.x(this.start + k + 0.5, cw), y = top + HEAD;
      ctx.beginPath();
      ctx.moveTo(x, y - 6); ctx.lineTo(x + 4, y); ctx.lineTo(x - 4, y);
      ctx.fill();
    }
  }

  private cursor(ctx: CanvasRenderingContext2D, cw: number, top: number, bottom: number): void {
    const x = Math.round(this.x(Math.min(Math.max(this.frame, this.start), this.end), cw)) + 0.5;
    ctx.strokeStyle = '#f0a63a';
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    ctx.moveTo(x, top); ctx.lineTo(x, bottom);
    ctx.stroke();
  }

  private frameAxis(ctx: CanvasRenderingContext2D, cw: number, ch: number): void {
    ctx.fillStyle = '#9298a5';
    ctx.font = '10px system-ui, sans-serif';
    ctx.textBaseline = 'bottom';
    ctx.textAlign = 'left';
    ctx.fillText(String(this.start), PAD_L, ch);
    ctx.textAlign = 'right';
    ctx.fillText(String(this.end), cw - PAD_R, ch);
    ctx.textAlign = 'center';
    ctx.fillText('frame', (PAD_L + cw - PAD_R) / 2, ch);
  }
}

function legendItem(mode: Mode): HTMLElement {
  const swatch = el('span', { class: 'speed-swatch' });
  swatch.style.background = MODE_COLOURS[mode];
  return el('span', { class: 'speed-item' }, [swatch, el('span', { text: mode })]);
}
