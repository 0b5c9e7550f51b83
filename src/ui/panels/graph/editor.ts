// The graph editor panel (design.md 3.10), loaded on demand by dock.ts: for
// the selected object, its derived channels over the timeline under its mode
// (anim/channels.ts, sampled from its Timeline, never the live engine), each
// segment's timing curve with two draggable handles, the ease controls
// (controls.ts), zoom and pan in time (wheel, drag, buttons) and a click to
// go to a frame. Docked below the viewport (Layout.dock).
// Invariants: samples are recomputed only when the timeline's version, the
// mode, the selection, the scene or the frame range changed; a handle drag
// changes the key's ease live (so viewport, ghosts, path and speed plot
// follow) and on release restores it and commits one undoable edit
// (session/eases.ts), or restores it on cancel; the timing lane's value range
// holds still while a handle is dragged. Presets and typed numbers apply to
// the dope sheet's selected keys when the host reports some, else to the key
// whose segment holds the current frame (view.ts targetKey). A handle edits
// its own segment's key only.
// Cost: a resample is O(samples) evaluations and decompositions (at most
// MAX_SAMPLES); a paint is O(samples + segments) canvas path calls.
import { sameEase, type Ease, type Mode } from '../../../anim';
import { channelRange, channelSamples, sampleChannels } from '../../../anim/channels';
import { easeKeys, easeName, targetKeys, type KeyTargets } from '../../session/eases';
import { button, el } from '../../widgets/dom';
import { EaseControls } from './controls';
import { drawGraph, laneBands } from './draw';
import { HandleLayer, type HandleSpot } from './handles';
import type { GraphHost } from './host';
import {
  dragHandle, fitWindow, frameToX, handlePoint, panWindow, paddedRange, targetKey, valueToY, xToFrame, yToValue, zoomWindow,
  type Lane, type PlotBox, type TimeWindow,
} from './view';
import './graph.css';

const LEFT = 44;
const RIGHT = 10;
/** Most samples per resample (the per-frame density falls for long timelines). */
const MAX_SAMPLES = 2400;
/** Wheel zoom per pixel of wheel delta. */
const WHEEL_ZOOM = 0.0015;

interface Drag {
  readonly object: number;
  readonly frame: number;
  readonly next: number;
  readonly which: 1 | 2;
  readonly original: Ease;
  last: Ease;
}

/** What the ease controls apply to now. */
interface Targets {
  readonly keys: KeyTargets;
  /** The key whose ease the controls show, or null. */
  readonly shown: { object: number; frame: number } | null;
  readonly text: string;
}

/** The panel. */
export class GraphEditor {
  readonly element: HTMLElement;
  private readonly canvas: HTMLCanvasElement;
  private readonly title: HTMLElement;
  private readonly controls: EaseControls;
  private readonly handles: HandleLayer;
  private readonly samples = channelSamples();
  private window: TimeWindow = { from: 0, to: 1 };
  private lanes: Lane[] = laneBands(200);
  private keys: number[] = [];
  private eases: Ease[] = [];
  private sessionSeen: unknown = null;
  private node = -1;
  private version = -1;
  private mode: Mode | null = null;
  private range = '';
  private refit = true;
  private drag: Drag | null = null;
  private pan: { x: number; from: number; moved: boolean } | null = null;
  private box: PlotBox = { left: LEFT, width: 1 };

  constructor(private readonly host: GraphHost) {
    this.canvas = el('canvas', { class: 'graph-canvas', testid: 'graph-canvas', attrs: { role: 'img', 'aria-label': 'Channels and timing curves' } });
    this.title = el('span', { class: 'graph-title' });
    this.controls = new EaseControls((e) => this.apply(e));
    this.handles = new HandleLayer({
      start: (f, which) => this.dragStart(f, which),
      move: (x, y) => this.dragMove(x, y),
      release: () => this.dragEnd(true),
      cancel: () => this.dragEnd(false),
    });
    const zoom = el('div', { class: 'graph-zoom', attrs: { role: 'group', 'aria-label': 'Zoom in time' } }, [
      button('−', 'Zoom out in time (wheel)', () => this.zoomBy(1.5), { testid: 'graph-zoom-out', attrs: { 'aria-label': 'Zoom out' } }),
      button('+', 'Zoom in in time (wheel)', () => this.zoomBy(1 / 1.5), { testid: 'graph-zoom-in', attrs: { 'aria-label': 'Zoom in' } }),
      button('Fit', 'Show the whole timeline', () => this.fit(), { testid: 'graph-fit' }),
    ]);
    this.element = el('section', { class: 'graph-editor', testid: 'graph-editor', attrs: { 'aria-label': 'Graph editor' } }, [
      el('div', { class: 'graph-head' }, [this.title, this.controls.element, zoom]),
      el('div', { class: 'graph-body' }, [this.canvas, this.handles.element]),
    ]);
    this.element.hidden = true;
    this.canvasGestures();
    host.layout.dock(this.element);
  }

  /** Shows or hides the panel. */
  setOpen(on: boolean): void {
    if (!on) this.handles.layout([]);
    this.element.hidden = !on;
  }

  /** Follows the studio (called on each redraw while open): resamples when needed, then paints. */
  refresh(): void {
    const s = this.host.store.session;
    const i = this.host.store.selected;
    if (!s || i < 0) {
      this.clear(s ? 'Select an object to see its channels and timing curves' : '');
      return;
    }
    const { engine } = s;
    const timeline = engine.timelineOf(i);
    const mode = engine.modeOf(i);
    const range = `${engine.start}:${engine.end}`;
    if (s !== this.sessionSeen || i !== this.node) this.refit = true;
    if (this.refit || timeline.version !== this.version || mode !== this.mode || range !== this.range) {
      this.sessionSeen = s;
      this.node = i;
      this.version = timeline.version;
      this.mode = mode;
      this.range = range;
      const keys = timeline.keys();
      this.keys = keys.map((k) => k.frame);
      this.eases = keys.map((k) => k.ease);
      const lo = Math.min(engine.start, this.keys[0]), hi = Math.max(engine.end, this.keys[this.keys.length - 1]);
      const perFrame = Math.max(1, Math.min(8, Math.floor(MAX_SAMPLES / Math.max(1, hi - lo))));
      sampleChannels(this.samples, timeline, mode, engine.start, engine.end, perFrame);
      this.title.textContent = `Graph · ${engine.nameOf(i)} · ${mode}`;
      if (this.refit) this.window = fitWindow(lo, hi);
      this.refit = false;
    }
    this.paint();
  }

  // ---- painting ----

  private paint(): void {
    const s = this.host.store.session;
    const ctx = this.canvas.getContext('2d');
    if (!s || !ctx || this.element.hidden) return;
    const dpr = window.devicePixelRatio || 1;
    const cw = this.canvas.clientWidth, ch = this.canvas.clientHeight;
    const w = Math.max(1, Math.round(cw * dpr)), h = Math.max(1, Math.round(ch * dpr));
    if (this.canvas.width !== w || this.canvas.height !== h) {
      this.canvas.width = w;
      this.canvas.height = h;
    }
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    this.box = { left: LEFT, width: Math.max(1, cw - LEFT - RIGHT) };
    if (!this.drag) this.lanes = this.laneRanges(laneBands(ch));
    const targets = this.targets();
    const shown = targets.shown;
    const target = shown && shown.object === this.node ? shown.frame : NaN;
    drawGraph(ctx, cw, ch, {
      window: this.window, box: this.box, lanes: this.lanes, samples: this.samples,
      keys: this.keys, eases: this.eases, frame: s.engine.frame, target,
    });
    this.handles.layout(this.spots(target));
    const ease = shown ? s.engine.timelineOf(shown.object).easeAt(shown.frame) : null;
    this.controls.show(ease, targets.text);
  }

  private laneRanges(lanes: Lane[]): Lane[] {
    const set = (lane: Lane, [lo, hi]: [number, number]) => {
      lane.lo = lo;
      lane.hi = hi;
    };
    const [tlo, thi] = channelRange(this.samples, 0, 3);
    set(lanes[0], paddedRange(tlo, thi));
    const [, ahi] = channelRange(this.samples, 3, 4);
    set(lanes[1], paddedRange(0, Math.max(0, ahi)));
    const [slo, shi] = channelRange(this.samples, 4, 7);
    set(lanes[2], paddedRange(slo, shi));
    let lo = 0, hi = 1;
    for (let k = 0; k + 1 < this.keys.length; k++) {
      for (const which of [1, 2] as const) {
        const v = handlePoint(this.eases[k], which, 0, 1).value;
        lo = Math.min(lo, v);
        hi = Math.max(hi, v);
      }
    }
    const pad = 0.12 * (hi - lo);
    set(lanes[3], [lo - pad, hi + pad]);
    return lanes;
  }

  /** Handle positions of the segments in view. */
  private spots(target: number): HandleSpot[] {
    const out: HandleSpot[] = [];
    const lane = this.lanes[3];
    const right = this.box.left + this.box.width;
    for (let k = 0; k + 1 < this.keys.length; k++) {
      const f0 = this.keys[k], f1 = this.keys[k + 1];
      if (frameToX(this.window, this.box, f1) < this.box.left || frameToX(this.window, this.box, f0) > right) continue;
      for (const which of [1, 2] as const) {
        const p = handlePoint(this.eases[k], which, f0, f1);
        out.push({ frame: f0, which, x: frameToX(this.window, this.box, p.frame), y: valueToY(lane, p.value), current: f0 === target });
      }
    }
    return out;
  }

  private clear(text: string): void {
    this.sessionSeen = null;
    this.node = -1;
    this.samples.count = 0;
    this.keys = [];
    this.eases = [];
    this.title.textContent = 'Graph · no object selected';
    this.handles.layout([]);
    this.controls.show(null, text);
    const ctx = this.canvas.getContext('2d');
    ctx?.clearRect(0, 0, this.canvas.width, this.canvas.height);
  }

  // ---- what the controls apply to ----

  private targets(): Targets {
    const s = this.host.store.session!;
    const i = this.node;
    const selected = this.host.selectedKeys?.() ?? null;
    let count = 0;
    for (const frames of selected?.values() ?? []) count += frames.size;
    if (selected && count > 0) {
      const object = selected.has(i) && selected.get(i)!.size > 0 ? i : Math.min(...selected.keys());
      const frame = Math.min(...selected.get(object)!);
      return { keys: selected, shown: { object, frame }, text: `→ ${count} selected key${count === 1 ? '' : 's'}` };
    }
    if (i < 0 || this.keys.length === 0) return { keys: new Map(), shown: null, text: '' };
    const frame = targetKey(this.keys, Math.round(s.engine.frame));
    const next = this.keys[this.keys.indexOf(frame) + 1];
    const text = next === undefined ? `→ key ${frame} (the last)` : `→ key ${frame} (to ${next})`;
    return { keys: targetKeys(i, [frame]), shown: { object: i, frame }, text };
  }

  private apply(ease: Ease): void {
    const s = this.host.store.session;
    if (!s || this.node < 0) return;
    const edit = easeKeys(s, this.targets().keys, ease);
    if (edit) {
      this.host.store.commit(edit);
      this.host.status.show(`Set ${edit.label}`);
    } else this.host.status.show(`Already ${easeName(ease)}`);
    this.host.requestDraw();
  }

  // ---- handle drags ----

  private dragStart(frame: number, which: 1 | 2): void {
    const s = this.host.store.session;
    const k = this.keys.indexOf(frame);
    if (!s || this.node < 0 || k < 0 || k + 1 >= this.keys.length) return;
    const original = s.engine.timelineOf(this.node).easeAt(frame) ?? 'linear';
    this.drag = { object: this.node, frame, next: this.keys[k + 1], which, original, last: original };
  }

  private dragMove(x: number, y: number): void {
    const d = this.drag;
    const s = this.host.store.session;
    if (!d || !s) return;
    const curve = dragHandle(d.original, d.which, d.frame, d.next, xToFrame(this.window, this.box, x), yToValue(this.lanes[3], y));
    if (sameEase(curve, d.last)) return;
    d.last = curve;
    s.engine.timelineOf(d.object).setEase(d.frame, curve);
    this.host.requestDraw();
  }

  private dragEnd(release: boolean): void {
    const d = this.drag;
    const s = this.host.store.session;
    this.drag = null;
    if (!d || !s) return;
    const timeline = s.engine.timelineOf(d.object);
    if (!sameEase(d.last, d.original)) timeline.setEase(d.frame, d.original);
    if (release && !sameEase(d.last, d.original)) {
      const edit = easeKeys(s, targetKeys(d.object, [d.frame]), d.last);
      this.host.store.commit(edit);
      if (edit) this.host.status.show(`Set ${edit.label}`);
    }
    this.host.requestDraw();
  }

  // ---- zoom, pan, click ----

  private maxSpan(): number {
    const s = this.host.store.session;
    const span = s ? s.engine.end - s.engine.start : 100;
    return 4 * Math.max(10, span, this.keys.length ? this.keys[this.keys.length - 1] - this.keys[0] : 0);
  }

  private zoomBy(factor: number, about = (this.window.from + this.window.to) / 2): void {
    zoomWindow(this.window, this.window, factor, about, this.maxSpan());
    this.paint();
  }

  private fit(): void {
    this.refit = true;
    this.refresh();
  }

  private canvasGestures(): void {
    const c = this.canvas;
    c.addEventListener('wheel', (e) => {
      e.preventDefault();
      const x = e.clientX - c.getBoundingClientRect().left;
      const horizontal = e.shiftKey || Math.abs(e.deltaX) > Math.abs(e.deltaY);
      if (horizontal) {
        const d = e.shiftKey && e.deltaX === 0 ? e.deltaY : e.deltaX;
        panWindow(this.window, this.window, (d / this.box.width) * (this.window.to - this.window.from));
        this.paint();
      } else this.zoomBy(Math.exp(e.deltaY * WHEEL_ZOOM), xToFrame(this.window, this.box, x));
    }, { passive: false });
    c.addEventListener('pointerdown', (e) => {
      if (e.button !== 0) return;
      c.setPointerCapture(e.pointerId);
      this.pan = { x: e.clientX, from: this.window.from, moved: false };
    });
    c.addEventListener('pointermove', (e) => {
      const p = this.pan;
      if (!p) return;
      const dx = e.clientX - p.x;
      if (Math.abs(dx) > 3) p.moved = true;
      if (!p.moved) return;
      const span = this.window.to - this.window.from;
      this.window.from = p.from - (dx / this.box.width) * span;
      this.window.to = this.window.from + span;
      this.paint();
    });
    const end = (e: PointerEvent, click: boolean) => {
      const p = this.pan;
      this.pan = null;
      if (p && click && !p.moved) this.host.goTo(Math.round(xToFrame(this.window, this.box, e.clientX - c.getBoundingClientRect().left)));
    };
    c.addEventListener('pointerup', (e) => end(e, true));
    c.addEventListener('pointercancel', (e) => end(e, false));
  }
}
