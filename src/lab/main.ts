// Entry of the 2D lab page (lab.html): Written Problem 1 live. Owns the lab's
// state (poses M0 and M1, their polar factors, t, playback) and wires the
// controls to the two drawings and the read-outs.
// Invariants: an invalid pose text shows its error and leaves the last valid
// pose in force; Space plays / pauses unless the focus is in a text field, on
// a button or in the select (which use Space themselves); drawing happens in
// one animation frame after a change, never continuously unless playing. Cost: a pose change re-traces the corner trails
// (O(TRAIL_SAMPLES)); a t change only blends two 2x2 poses and redraws.
import './lab.css';
import { blendLinear, blendPolar, createPolar, decompose2, det2, type Polar } from './blend';
import { drawPane, type PaneView } from './draw';
import { findPreset, formatNumber, parseMatrix, PRESETS, type Mat2 } from './pose';
import { createTrail, tracePolar, traceLinear, trailReach } from './trail';
import { buildLab, setMatrix, type FactorOut, type PaneOut } from './view';
import { attachHandles } from './handles';

/** Seconds for t to sweep from 0 to 1 while playing. */
const SWEEP_SECONDS = 2;

const view = buildLab(document.body);
const m0 = Float64Array.of(1, 0, 0, 1);
const m1 = Float64Array.of(1, 0, 0, 1);
const p0: Polar = createPolar();
const p1: Polar = createPolar();
const lin = new Float64Array(4);
const pol: Polar = createPolar();
/** The elementwise result's own polar factors, shown to say what that blend amounts to. */
const linFactors: Polar = createPolar();
const linearView: PaneView = { current: lin, m0, m1, trail: createTrail(), reach: 1.5 };
const polarView: PaneView = { current: pol.m, m0, m1, trail: createTrail(), reach: 1.5 };
const errors = { m0: '', m1: '' };
let t = 0.5;
let playing = false;
let direction = 1;
let lastTime = -1;
let drawQueued = false;
/** While a handle drags, the view's scale holds still. */
let dragging = false;

function showFactors(out: FactorOut, p: Polar): void {
  out.angle.textContent = `${formatNumber((p.angle * 180) / Math.PI)}°`;
  setMatrix(out.r, p.r);
  setMatrix(out.s, p.s);
  out.det.textContent = formatNumber(det2(p.m));
}

/** Re-decomposes the poses and re-traces the trails after a pose change. */
function posesChanged(): void {
  decompose2(p0, m0);
  decompose2(p1, m1);
  traceLinear(linearView.trail, m0, m1);
  tracePolar(polarView.trail, p0, p1);
  if (!dragging) {
    const reach = Math.max(1.25, 1.15 * trailReach(linearView.trail, polarView.trail));
    linearView.reach = reach;
    polarView.reach = reach;
    view.linear.canvas.dataset.reach = String(reach);
    view.polar.canvas.dataset.reach = String(reach);
  }
  showFactors(view.pose0, p0);
  showFactors(view.pose1, p1);
  const preset = findPreset(m0, m1);
  view.preset.value = preset ? preset.id : 'custom';
  view.hint.textContent = preset ? preset.hint : 'Your own poses: compare where the two blends put the corners.';
  timeChanged();
}

/** Blends at the current t and updates the read-outs; schedules a draw. */
function timeChanged(): void {
  blendLinear(lin, m0, m1, t);
  blendPolar(pol, p0, p1, t);
  view.tValue.textContent = t.toFixed(3);
  decompose2(linFactors, lin);
  setMatrix(view.linear.matrix, lin);
  showFactors(view.linear.factors, linFactors);
  setMatrix(view.polar.matrix, pol.m);
  showFactors(view.polar.factors, pol);
  queueDraw();
}

function queueDraw(): void {
  if (drawQueued) return;
  drawQueued = true;
  requestAnimationFrame(frame);
}

function sizeCanvas(canvas: HTMLCanvasElement): number {
  const dpr = window.devicePixelRatio || 1;
  const w = Math.max(1, Math.round(canvas.clientWidth * dpr));
  const h = Math.max(1, Math.round(canvas.clientHeight * dpr));
  if (canvas.width !== w || canvas.height !== h) {
    canvas.width = w;
    canvas.height = h;
  }
  return dpr;
}

function drawInto(pane: PaneOut, paneView: PaneView): void {
  const dpr = sizeCanvas(pane.canvas);
  const ctx = pane.canvas.getContext('2d');
  if (ctx) drawPane(ctx, paneView, dpr);
}

function frame(now: number): void {
  drawQueued = false;
  if (playing) advance(now);
  drawInto(view.linear, linearView);
  drawInto(view.polar, polarView);
  document.body.dataset.ready = 'true';
  if (playing) queueDraw();
}

function advance(now: number): void {
  const dt = lastTime < 0 ? 0 : (now - lastTime) / 1000;
  lastTime = now;
  t += (direction * dt) / SWEEP_SECONDS;
  if (t >= 1) { t = 1; direction = -1; }
  if (t <= 0) { t = 0; direction = 1; }
  view.t.value = String(t);
  timeChanged();
}

function setPlaying(on: boolean): void {
  playing = on;
  lastTime = -1;
  view.play.textContent = on ? 'Pause' : 'Play';
  view.play.setAttribute('aria-pressed', String(on));
  if (on) queueDraw();
}

function showErrors(): void {
  view.error.textContent = errors.m0 || errors.m1;
  view.m0.setAttribute('aria-invalid', String(errors.m0 !== ''));
  view.m1.setAttribute('aria-invalid', String(errors.m1 !== ''));
}

/** Reads one pose input; on error keeps the last valid pose. */
function readPose(input: HTMLInputElement, into: Mat2, key: 'm0' | 'm1'): void {
  const parsed = parseMatrix(input.value);
  if (typeof parsed === 'string') {
    errors[key] = `${key.toUpperCase()}: ${parsed}`;
  } else {
    errors[key] = '';
    into.set(parsed);
  }
  showErrors();
  posesChanged();
}

function applyPreset(id: string): void {
  const preset = PRESETS.find((p) => p.id === id);
  if (!preset) return;
  view.m0.value = preset.m0;
  view.m1.value = preset.m1;
  readPose(view.m0, m0, 'm0');
  readPose(view.m1, m1, 'm1');
}

/** Writes a pose edited by a handle back into its input. */
function poseDragged(which: 0 | 1, done: boolean): void {
  dragging = !done;
  const m = which === 0 ? m0 : m1;
  const input = which === 0 ? view.m0 : view.m1;
  input.value = `${formatNumber(m[0])} ${formatNumber(m[2])} ${formatNumber(m[1])} ${formatNumber(m[3])}`;
  errors[which === 0 ? 'm0' : 'm1'] = '';
  showErrors();
  posesChanged();
}

view.m0.addEventListener('input', () => readPose(view.m0, m0, 'm0'));
view.m1.addEventListener('input', () => readPose(view.m1, m1, 'm1'));
view.preset.addEventListener('change', () => applyPreset(view.preset.value));
view.t.addEventListener('input', () => {
  t = Number(view.t.value);
  timeChanged();
});
view.play.addEventListener('click', () => setPlaying(!playing));
window.addEventListener('keydown', (e) => {
  const target = e.target as HTMLElement | null;
  const typing = target?.tagName === 'INPUT' && (target as HTMLInputElement).type === 'text';
  if (e.key === ' ' && !typing && target?.tagName !== 'BUTTON' && target?.tagName !== 'SELECT') {
    e.preventDefault();
    setPlaying(!playing);
  }
});
for (const pane of [view.linear, view.polar]) {
  new ResizeObserver(queueDraw).observe(pane.canvas);
  attachHandles(pane.canvas, [m0, m1], poseDragged, () => linearView.reach);
}
applyPreset(PRESETS[0].id);
