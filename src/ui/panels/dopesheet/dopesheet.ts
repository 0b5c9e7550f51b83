// The dope sheet (design.md 3.9): a row per object in outliner order, its
// keys as markers, the current-frame cursor, the play range on a ruler that
// scrubs, zoom (Ctrl+wheel) and pan (Shift+wheel or a horizontal wheel) in
// time, the key selection (panel state, never history) and the gestures of
// gestures.ts. It docks below the viewport, which stays usable.
// Invariants: only the rows in view (a VirtualList: pooled rows, DOM order
// = outliner order) and, in them, the keys inside the visible frame span are
// DOM elements (each `[data-testid=dopesheet-key]` with data-name,
// data-frame, aria-selected), so 10,000 keys cost what the few hundred in
// view cost; rows and keys are reused and only attributes whose value
// changed are written (a selection or frame change restyles the keys it
// changes, nothing else; tooltips are written on pointer-over); rendering
// happens at most once per animation frame (render requests coalesce);
// names reach the DOM as text only.
// Cost: a render is O(rows in view x log keys + keys in view) in script and
// O(what changed) in the DOM.
import { el } from '../../widgets/dom';
import { VirtualList } from '../../widgets/virtuallist';
import { tickFrames, tickSteps } from '../../widgets/ticks';
import { boxSelect, lowerBound, type KeySelection } from '../../session/keyops';
import { Emitter } from '../../session/signal';
import type { SessionStore } from '../../session/store';
import { readPlayback, type PlaybackFields } from '../../session/playfields';
import { setPlayback } from '../../session/edits';
import { DopeSheetGestures, type GestureHost } from './gestures';
import { commitKeys } from './commands';
import { RetimePreview } from '../../session/retimer';
import { commitPlayRange } from '../../session/playrange';
import { type EasePreset, PlayBar } from './playbar';
import { RangeDrag } from './ranges';
import './dopesheet.css';

/** Row height and the names column's width, CSS px. */
export const ROW_PX = 22;
export const NAMES_PX = 150;

/** What the dope sheet needs from the studio. */
export interface DopeSheetHost {
  readonly store: SessionStore;
  goTo(frame: number): void;
  status(message: string): void;
  /** The selection's time scale (the `dopesheet-scale` input). */
  scale(factor: number): void;
  /** An ease preset for the selected keys (the `dopesheet-ease` select). */
  ease(ease: EasePreset): void;
}

/** The dope sheet panel. */
export class DopeSheet {
  readonly element: HTMLElement;
  /** After every selection change (payload: the selection). */
  readonly keySelection = new Emitter<KeySelection>();
  readonly playbar: PlayBar;
  private readonly ruler: HTMLElement;
  private readonly ticks: HTMLElement;
  private readonly band: HTMLElement;
  private readonly cursor: HTMLElement;
  private readonly scroller: HTMLElement;
  private readonly content: HTMLElement;
  private readonly box: HTMLElement;
  private readonly list: VirtualList;
  private readonly rowState = new WeakMap<HTMLElement, RowState>();
  /** The frame span whose keys the rows show (set by render). */
  private f0 = 0;
  private f1 = -1;
  /** The rows the list holds (set on the next render while closed), and the scroller's width (-1: unmeasured). */
  private listed = -1;
  private width = -1;
  private readonly gestures: DopeSheetGestures;
  private order: number[] = [];
  private sel = new Map<number, Set<number>>();
  private first = 0;
  private ppf = 8;
  private fitted = false;
  private fitRange = '';
  private request = 0;
  private tickKey = '';
  private shown = false;

  constructor(private readonly host: DopeSheetHost) {
    this.playbar = new PlayBar({
      onRange: (range) => this.editRange(range),
      onLoop: (loop) => this.editPlayback((p) => ({ ...p, loop }), `loop mode ${loop}`),
      onSpeed: (speed) => this.editPlayback((p) => ({ ...p, speed }), `speed ${speed}x`),
      onScale: (f) => host.scale(f),
      onEase: (e) => host.ease(e),
      onProblem: (m) => host.status(m),
    });
    this.ticks = el('div', { class: 'ds-ticks', attrs: { 'aria-hidden': 'true' } });
    this.band = el('div', { class: 'ds-band', attrs: { title: 'Play range: drag its ends' } }, [
      el('div', { class: 'ds-range-handle', attrs: { 'data-end': 'from', title: 'Drag: play range start' } }),
      el('div', { class: 'ds-range-handle', attrs: { 'data-end': 'to', title: 'Drag: play range end' } }),
    ]);
    this.cursor = el('div', { class: 'ds-cursor' });
    this.ruler = el('div', { class: 'ds-ruler', attrs: { role: 'slider', 'aria-label': 'Dope sheet frame: drag to scrub' } }, [this.ticks, this.band]);
    this.box = el('div', { class: 'ds-box' });
    this.box.hidden = true;
    this.list = new VirtualList({ rowHeight: ROW_PX, overscan: 1, create: () => this.createRow(), render: (row, r) => this.renderRow(row, r) });
    this.content = this.list.body;
    this.content.classList.add('ds-content');
    this.scroller = this.list.element;
    this.scroller.classList.add('ds-scroll');
    const grid = el('div', { class: 'ds-grid' }, [el('div', { class: 'ds-corner', text: 'Objects' }), this.ruler, this.scroller, this.cursor, this.box]);
    this.element = el('section', { class: 'dopesheet', testid: 'dopesheet', attrs: { 'aria-label': 'Dope sheet' } }, [
      el('header', { class: 'ds-bar' }, [el('h2', { text: 'Dope sheet' }), this.playbar.element]),
      grid,
    ]);
    this.element.hidden = true;
    this.gestures = new DopeSheetGestures(this.gestureHost());
    new RangeDrag(this.ruler, {
      frameAt: (x) => this.frameAtClient(x),
      fields: () => (host.store.session ? readPlayback(host.store.session.scene) : null),
      scrub: (f) => host.goTo(f),
      preview: (from, to) => this.placeBand(from, to),
      commit: (range) => this.editRange(range),
    });
    this.listen();
    new ResizeObserver(([e]) => {
      this.width = e.contentRect.width;
      this.invalidate();
    }).observe(this.scroller);
  }

  get open(): boolean {
    return !this.element.hidden;
  }

  /** Opens or closes the panel. */
  toggle(): void {
    this.element.hidden = this.open;
    if (!this.open) this.gestures.cancel();
    this.fitted = false;
    this.invalidate();
  }

  /** The selected keys. */
  get selection(): KeySelection {
    return this.sel;
  }

  /** Replaces the selection (and tells the timeline strip). */
  setSelection(sel: Map<number, Set<number>>): void {
    for (const [i, f] of sel) if (f.size === 0) sel.delete(i);
    this.sel = sel;
    this.keySelection.emit(sel);
    this.invalidate();
  }

  /** Ctrl+A: every key of every object. */
  selectAll(): void {
    const s = this.host.store.session;
    if (!s) return;
    const sel = new Map<number, Set<number>>();
    for (let i = 0; i < s.engine.size; i++) sel.set(i, new Set(s.engine.timelineOf(i).frames()));
    this.setSelection(sel);
  }

  /** Escape: cancels a gesture, else clears the selection. */
  escape(): void {
    if (!this.gestures.cancel()) this.setSelection(new Map());
  }

  /** A new scene: the rows (outliner order), a fresh selection and fit. */
  setObjects(parents: readonly number[]): void {
    this.order = outlinerOrder(parents);
    this.listed = -1; // the rows follow on the next render (none while closed)
    this.fitted = false;
    this.setSelection(new Map());
  }

  /** Something changed (keys, frame, playback fields): redraw on the next animation frame. */
  invalidate(): void {
    if (this.request === 0 && this.open) this.request = requestAnimationFrame(() => this.render());
  }

  private render(): void {
    this.request = 0;
    const s = this.host.store.session;
    if (!s || !this.open) return;
    const width = this.trackWidth();
    if (width <= 0) return;
    const p = readPlayback(s.scene);
    if (!this.fitted || this.fitRange !== `${p.start}:${p.end}`) this.fit(p, width);
    const last = this.first + width / this.ppf;
    this.renderTicks(width, last);
    const [from, to] = p.playRange ?? [p.start, p.end];
    this.placeBand(from, to);
    this.band.classList.toggle('set', p.playRange !== null);
    this.cursor.style.left = `${NAMES_PX + this.x(Math.round(s.engine.frame))}px`;
    this.playbar.show(p);
    this.f0 = Math.floor(this.first) - 1;
    this.f1 = Math.ceil(last) + 1;
    if (this.listed !== this.order.length) {
      this.listed = this.order.length;
      this.list.setCount(this.listed);
    } else this.list.refresh();
    this.shown = true;
  }

  private createRow(): HTMLElement {
    const name = document.createTextNode('');
    const label = el('div', { class: 'ds-name' }, [name]);
    const track = el('div', { class: 'ds-track' });
    const row = el('div', { class: 'ds-row', testid: 'dopesheet-row' }, [label, track]);
    this.rowState.set(row, { name, track, object: -1 });
    return row;
  }

  /** Shows display row `r` in a pooled row element, writing only what differs from what it shows. */
  private renderRow(row: HTMLElement, r: number): void {
    const s = this.host.store.session;
    if (!s || !this.open || this.f1 < this.f0) return; // the next render (on open) refreshes every row
    const st = this.rowState.get(row)!;
    const i = this.order[r];
    const name = s.engine.nameOf(i);
    if (st.object !== i || st.name.data !== name) {
      st.object = i;
      st.name.data = name;
      row.dataset.name = name;
      row.dataset.index = String(i);
    }
    row.classList.toggle('object-selected', this.host.store.selected === i);
    const frames = s.engine.timelineOf(i).frames();
    const chosen = this.sel.get(i);
    const keys = st.track.children;
    let n = 0;
    for (let k = lowerBound(frames, this.f0); k < frames.length && frames[k] <= this.f1; k++, n++) {
      const key = (keys[n] as HTMLElement | undefined) ?? st.track.appendChild(el('div', { class: 'ds-key', testid: 'dopesheet-key' }));
      this.writeKey(key, name, frames[k], chosen?.has(frames[k]) ?? false);
    }
    while (keys.length > n) keys[keys.length - 1].remove();
  }

  /** Points a key element at (name, frame), writing only the attributes that change. */
  private writeKey(key: HTMLElement, name: string, f: number, on: boolean): void {
    const frame = String(f);
    if (key.dataset.name !== name || key.dataset.frame !== frame) {
      key.dataset.name = name;
      key.dataset.frame = frame;
    }
    const left = `${this.x(f)}px`;
    if (key.style.left !== left) key.style.left = left;
    const selected = String(on);
    if (key.getAttribute('aria-selected') !== selected) {
      key.setAttribute('aria-selected', selected);
      key.classList.toggle('selected', on);
    }
  }

  private renderTicks(width: number, last: number): void {
    const key = `${this.first}:${this.ppf}:${width}`;
    if (key === this.tickKey) return;
    this.tickKey = key;
    const { minor, label } = tickSteps(Math.max(1, last - this.first), width);
    this.ticks.replaceChildren(...tickFrames(Math.ceil(this.first), Math.floor(last), minor).map((f) => {
      const major = f % label === 0;
      const tick = el('div', { class: major ? 'ds-tick major' : 'ds-tick' }, major ? [el('span', { text: String(f) })] : []);
      tick.style.left = `${this.x(f)}px`;
      return tick;
    }));
  }

  private placeBand(from: number, to: number): void {
    this.band.style.left = `${this.x(from)}px`;
    this.band.style.width = `${Math.max(0, this.x(to) - this.x(from))}px`;
  }

  private fit(p: PlaybackFields, width: number): void {
    const span = p.end - p.start + 2;
    this.ppf = Math.max(0.05, width / span);
    this.first = p.start - 1;
    this.fitted = true;
    this.fitRange = `${p.start}:${p.end}`;
    this.tickKey = '';
  }

  /** The keys' width: the scroller's, as its ResizeObserver last reported (measured once before that). */
  private trackWidth(): number {
    if (this.width <= 0) this.width = this.scroller.clientWidth;
    return this.width - NAMES_PX;
  }

  private x(frame: number): number {
    return (frame - this.first) * this.ppf;
  }

  private frameAtClient(clientX: number): number {
    const left = this.scroller.getBoundingClientRect().left + NAMES_PX;
    return this.first + (clientX - left) / this.ppf;
  }

  private editPlayback(change: (p: PlaybackFields) => PlaybackFields, label: string): void {
    const s = this.host.store.session;
    if (!s) return;
    const before = readPlayback(s.scene);
    this.host.store.commit(setPlayback(s, before, change(before), label));
    this.invalidate();
  }

  private editRange(range: readonly [number, number] | null): void {
    commitPlayRange(this.host.store, range);
    this.invalidate();
  }

  private gestureHost(): GestureHost {
    const store = this.host.store;
    return {
      pixelsPerFrame: () => this.ppf,
      locate: (x, y) => ({ frame: this.frameAtClient(x), row: Math.floor((y - this.scroller.getBoundingClientRect().top + this.scroller.scrollTop) / ROW_PX) }),
      selection: () => this.sel,
      setSelection: (sel) => this.setSelection(sel),
      livePreview: (sel) => {
        const engine = store.session!.engine;
        const live = new RetimePreview((i) => engine.timelineOf(i), sel);
        return { show: (op) => (this.invalidate(), live.show(op)), snapshot: () => live.snapshot() };
      },
      commit: (snap, result, label) => this.host.status(commitKeys(store, snap, result, label, true)),
      keysInBox: (rowA, rowB, fa, fb) => this.keysInBox(rowA, rowB, fa, fb),
      showBox: (b) => this.showBox(b),
      currentFrame: () => Math.round(store.session?.engine.frame ?? 0),
      status: (m) => this.host.status(m),
    };
  }

  private keysInBox(rowA: number, rowB: number, fa: number, fb: number): Map<number, Set<number>> {
    const s = this.host.store.session!;
    const half = 5 / this.ppf; // a key is 10 px wide: touching it counts
    return boxSelect((i) => s.engine.timelineOf(i).frames(), this.order, rowA, rowB, fa - half, fb + half);
  }

  private showBox(b: { x0: number; y0: number; x1: number; y1: number } | null): void {
    this.box.hidden = b === null;
    if (!b) return;
    const origin = this.box.parentElement!.getBoundingClientRect();
    Object.assign(this.box.style, {
      left: `${Math.min(b.x0, b.x1) - origin.left}px`, top: `${Math.min(b.y0, b.y1) - origin.top}px`,
      width: `${Math.abs(b.x1 - b.x0)}px`, height: `${Math.abs(b.y1 - b.y0)}px`,
    });
  }

  private listen(): void {
    const c = this.content;
    c.addEventListener('pointerdown', (e) => {
      if (e.button !== 0) return;
      const target = e.target as HTMLElement;
      const row = target.closest<HTMLElement>('.ds-row');
      if (target.classList.contains('ds-name') && row) {
        this.host.store.select(Number(row.dataset.index));
        return;
      }
      e.preventDefault();
      (document.activeElement as HTMLElement | null)?.blur?.();
      c.setPointerCapture(e.pointerId);
      const hit = target.classList.contains('ds-key') && row ? { object: Number(row.dataset.index), frame: Number(target.dataset.frame) } : null;
      this.gestures.down(e, hit);
    });
    c.addEventListener('pointermove', (e) => this.gestures.move(e));
    c.addEventListener('pointerover', (e) => tooltip(e.target as HTMLElement));
    c.addEventListener('pointerup', (e) => this.gestures.up(e));
    c.addEventListener('pointercancel', () => this.gestures.cancel());
    window.addEventListener('blur', () => this.gestures.cancel());
    window.addEventListener('keydown', (e) => {
      if (e.key === 'Escape' && this.gestures.active) {
        e.preventDefault();
        e.stopImmediatePropagation();
        this.gestures.cancel();
      }
    }, true);
    this.element.querySelector('.ds-grid')!.addEventListener('wheel', (e) => this.wheel(e as WheelEvent), { passive: false });
  }

  private wheel(e: WheelEvent): void {
    if (e.ctrlKey || e.metaKey) {
      e.preventDefault();
      const at = this.frameAtClient(e.clientX);
      this.ppf = Math.min(80, Math.max(0.05, this.ppf * Math.exp(-e.deltaY * 0.002)));
      this.first = at - (e.clientX - (this.scroller.getBoundingClientRect().left + NAMES_PX)) / this.ppf;
    } else if (e.shiftKey || Math.abs(e.deltaX) > Math.abs(e.deltaY)) {
      e.preventDefault();
      this.first += (e.shiftKey ? e.deltaY : e.deltaX) / this.ppf;
    } else return;
    this.invalidate();
  }

  /** Whether the panel has drawn since it opened (tests and benches wait on it). */
  get drawn(): boolean {
    return this.shown;
  }
}

/** Object indices in outliner order: depth first, children under their parent, in file order. */
export function outlinerOrder(parents: readonly number[]): number[] {
  const children = parents.map(() => [] as number[]);
  const roots: number[] = [];
  parents.forEach((p, i) => (p >= 0 && p < parents.length && p !== i && !cycles(parents, i) ? children[p].push(i) : roots.push(i)));
  const out: number[] = [];
  const visit = (i: number) => {
    out.push(i);
    for (const c of children[i]) visit(c);
  };
  roots.forEach(visit);
  return out;
}

function cycles(parents: readonly number[], i: number): boolean {
  let steps = 0;
  for (let j = parents[i]; j >= 0 && j < parents.length; j = parents[j]) if (j === i || ++steps > parents.length) return true;
  return false;
}

/**
 * Names a key or a row's label in its tooltip when the pointer comes over it:
 * writing `title` restyles the element (the browser's own style sheet matches
 * on it), so rows and keys get it on demand, not on every render.
 */
function tooltip(target: HTMLElement): void {
  const row = target.closest<HTMLElement>('.ds-row');
  const name = row?.dataset.name;
  if (name === undefined) return;
  const text = target.classList.contains('ds-key') ? `${name}: key at ${target.dataset.frame}` : target.classList.contains('ds-name') ? name : null;
  if (text !== null && target.title !== text) target.title = text;
}

/** A pooled row's parts and the object it shows (-1: none yet). */
interface RowState {
  readonly name: Text;
  readonly track: HTMLElement;
  object: number;
}
