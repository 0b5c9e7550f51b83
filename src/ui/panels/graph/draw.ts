// Drawing the graph editor on a canvas 2D context: a frame axis on top, then
// four lanes over the visible time window — translation x, y, z; the angle
// from the previous key (degrees); the stretch's principal values; the timing
// curve of each segment (eased u against frame) with its handle lines — the
// keys as vertical lines, the segment the preset applies to tinted, and the
// current frame as a cursor. The handles themselves are DOM (handles.ts).
// Invariants: everything is drawn inside its lane's clip; pure drawing from a
// GraphPicture (no state kept); text is drawn with fillText, never as HTML.
// Cost: O(samples + segments × TIMING_SAMPLES) path calls per draw.
import { CHANNELS, type ChannelSamples } from '../../../anim/channels';
import { applyEase, type Ease } from '../../../anim';
import { tickFrames, tickSteps } from '../../widgets/ticks';
import { frameToX, handlePoint, valueToY, type Lane, type PlotBox, type TimeWindow } from './view';

/** Everything one draw needs. */
export interface GraphPicture {
  readonly window: TimeWindow;
  readonly box: PlotBox;
  /** move, turn, stretch, timing. */
  readonly lanes: readonly Lane[];
  readonly samples: ChannelSamples;
  readonly keys: readonly number[];
  readonly eases: readonly Ease[];
  readonly frame: number;
  /** The first key of the segment the preset applies to (NaN: none). */
  readonly target: number;
}

/** The lanes' titles and their lines' colours (channel index, colour). */
const LANES: readonly { title: string; lines: readonly (readonly [number, string, string])[] }[] = [
  { title: 'move', lines: [[0, '#ff7b7b', 'x'], [1, '#7be07b', 'y'], [2, '#7bb0ff', 'z']] },
  { title: 'turn from key, °', lines: [[3, '#62c6ff', 'angle']] },
  { title: 'stretch', lines: [[4, '#e0a0ff', 's1'], [5, '#b890ff', 's2'], [6, '#8f84ff', 's3']] },
  { title: 'timing (eased u)', lines: [] },
];

/** The y positions of the frame axis and the lanes for a canvas height. */
export const AXIS_HEIGHT = 16;
const GAP = 5;
const SHARES = [0.24, 0.18, 0.18, 0.4];
/** Points per segment of a drawn timing curve. */
const TIMING_SAMPLES = 48;

/** The four lanes' pixel bands for a canvas `height` px tall (value ranges left at 0..1). */
export function laneBands(height: number): Lane[] {
  const room = Math.max(40, height - AXIS_HEIGHT - GAP * SHARES.length);
  let top = AXIS_HEIGHT + GAP;
  return SHARES.map((share) => {
    const lane = { top, height: Math.floor(room * share), lo: 0, hi: 1 };
    top += lane.height + GAP;
    return lane;
  });
}

/** Draws the whole picture into a canvas of CSS size cw × ch. */
export function drawGraph(ctx: CanvasRenderingContext2D, cw: number, ch: number, p: GraphPicture): void {
  ctx.clearRect(0, 0, cw, ch);
  ctx.font = '10px system-ui, sans-serif';
  axis(ctx, cw, p);
  for (let i = 0; i < p.lanes.length; i++) {
    const lane = p.lanes[i];
    ctx.save();
    ctx.fillStyle = '#191b20';
    ctx.fillRect(p.box.left, lane.top, p.box.width, lane.height);
    ctx.beginPath();
    ctx.rect(p.box.left, lane.top, p.box.width, lane.height);
    ctx.clip();
    tint(ctx, p, lane);
    keyLines(ctx, p, lane);
    if (i === 3) timing(ctx, p, lane);
    for (const [c, colour] of LANES[i].lines) series(ctx, p, lane, c, colour);
    cursor(ctx, p, lane);
    ctx.restore();
    labels(ctx, p, lane, i);
  }
}

function axis(ctx: CanvasRenderingContext2D, cw: number, p: GraphPicture): void {
  const { window: w, box } = p;
  const steps = tickSteps(Math.max(1, w.to - w.from), box.width);
  ctx.fillStyle = '#9298a5';
  ctx.strokeStyle = '#4a4f5c';
  ctx.textAlign = 'center';
  ctx.textBaseline = 'top';
  ctx.beginPath();
  for (const f of tickFrames(Math.ceil(w.from), Math.floor(w.to), steps.label)) {
    const x = Math.round(frameToX(w, box, f)) + 0.5;
    ctx.moveTo(x, AXIS_HEIGHT - 4);
    ctx.lineTo(x, AXIS_HEIGHT);
    ctx.fillText(String(f), x, 1);
  }
  ctx.stroke();
  ctx.fillStyle = '#f0c23a';
  for (const k of p.keys) {
    const x = frameToX(w, box, k);
    if (x < box.left - 4 || x > cw) continue;
    ctx.beginPath();
    ctx.moveTo(x, AXIS_HEIGHT - 8); ctx.lineTo(x + 4, AXIS_HEIGHT - 4); ctx.lineTo(x, AXIS_HEIGHT); ctx.lineTo(x - 4, AXIS_HEIGHT - 4);
    ctx.fill();
  }
}

/** The segment the preset applies to, lightly tinted. */
function tint(ctx: CanvasRenderingContext2D, p: GraphPicture, lane: Lane): void {
  const k = p.keys.indexOf(p.target);
  if (k < 0) return;
  const x0 = frameToX(p.window, p.box, p.keys[k]);
  const x1 = k + 1 < p.keys.length ? frameToX(p.window, p.box, p.keys[k + 1]) : x0 + 2;
  ctx.fillStyle = 'rgba(88, 166, 255, 0.09)';
  ctx.fillRect(x0, lane.top, x1 - x0, lane.height);
}

function keyLines(ctx: CanvasRenderingContext2D, p: GraphPicture, lane: Lane): void {
  ctx.strokeStyle = 'rgba(240, 194, 58, 0.35)';
  ctx.lineWidth = 1;
  ctx.beginPath();
  for (const k of p.keys) {
    const x = Math.round(frameToX(p.window, p.box, k)) + 0.5;
    ctx.moveTo(x, lane.top);
    ctx.lineTo(x, lane.top + lane.height);
  }
  ctx.stroke();
}

function series(ctx: CanvasRenderingContext2D, p: GraphPicture, lane: Lane, c: number, colour: string): void {
  const s = p.samples;
  ctx.strokeStyle = colour;
  ctx.lineWidth = 1.5;
  ctx.lineJoin = 'round';
  ctx.beginPath();
  for (let i = 0; i < s.count; i++) {
    const x = frameToX(p.window, p.box, s.frames[i]);
    const y = valueToY(lane, s.values[i * CHANNELS + c]);
    if (i === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
  }
  ctx.stroke();
}

/** Each segment's timing curve from (f0, 0) to (f1, 1), with lines to its handles. */
function timing(ctx: CanvasRenderingContext2D, p: GraphPicture, lane: Lane): void {
  const { window: w, box } = p;
  ctx.strokeStyle = '#2c3038';
  ctx.lineWidth = 1;
  ctx.beginPath();
  for (const v of [0, 1]) {
    const y = Math.round(valueToY(lane, v)) + 0.5;
    ctx.moveTo(box.left, y);
    ctx.lineTo(box.left + box.width, y);
  }
  ctx.stroke();
  for (let k = 0; k + 1 < p.keys.length; k++) {
    const f0 = p.keys[k], f1 = p.keys[k + 1], e = p.eases[k];
    if (frameToX(w, box, f1) < box.left || frameToX(w, box, f0) > box.left + box.width) continue;
    const x0 = frameToX(w, box, f0), x1 = frameToX(w, box, f1);
    const y0 = valueToY(lane, 0), y1 = valueToY(lane, 1);
    const h1 = handlePoint(e, 1, f0, f1), h2 = handlePoint(e, 2, f0, f1);
    ctx.strokeStyle = 'rgba(240, 166, 58, 0.55)';
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.moveTo(x0, y0); ctx.lineTo(frameToX(w, box, h1.frame), valueToY(lane, h1.value));
    ctx.moveTo(x1, y1); ctx.lineTo(frameToX(w, box, h2.frame), valueToY(lane, h2.value));
    ctx.stroke();
    ctx.strokeStyle = f0 === p.target ? '#ffffff' : '#c9ced8';
    ctx.lineWidth = f0 === p.target ? 2 : 1.5;
    ctx.beginPath();
    ctx.moveTo(x0, y0);
    if (e === 'hold') {
      ctx.lineTo(x1, y0);
      ctx.lineTo(x1, y1);
    } else {
      for (let j = 1; j <= TIMING_SAMPLES; j++) {
        const u = j / TIMING_SAMPLES;
        ctx.lineTo(x0 + u * (x1 - x0), valueToY(lane, applyEase(e, u)));
      }
    }
    ctx.stroke();
  }
}

function cursor(ctx: CanvasRenderingContext2D, p: GraphPicture, lane: Lane): void {
  const x = Math.round(frameToX(p.window, p.box, p.frame)) + 0.5;
  ctx.strokeStyle = '#f0a63a';
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  ctx.moveTo(x, lane.top);
  ctx.lineTo(x, lane.top + lane.height);
  ctx.stroke();
}

/** The lane's title and legend inside it, and its value range in the left margin. */
function labels(ctx: CanvasRenderingContext2D, p: GraphPicture, lane: Lane, i: number): void {
  const left = p.box.left;
  ctx.textBaseline = 'top';
  ctx.textAlign = 'left';
  ctx.fillStyle = 'rgba(190, 196, 208, 0.85)';
  ctx.fillText(LANES[i].title, left + 4, lane.top + 2);
  let x = left + 8 + ctx.measureText(LANES[i].title).width;
  for (const [, colour, name] of LANES[i].lines) {
    ctx.fillStyle = colour;
    ctx.fillText(name, x, lane.top + 2);
    x += ctx.measureText(name).width + 6;
  }
  ctx.fillStyle = '#9298a5';
  ctx.textAlign = 'right';
  ctx.fillText(short(lane.hi), left - 4, lane.top);
  ctx.textBaseline = 'bottom';
  ctx.fillText(short(lane.lo), left - 4, lane.top + lane.height);
}

/** A compact axis number. */
export function short(v: number): string {
  const a = Math.abs(v);
  return String(a >= 100 ? Math.round(v) : a >= 10 ? Math.round(v * 10) / 10 : Math.round(v * 100) / 100);
}
