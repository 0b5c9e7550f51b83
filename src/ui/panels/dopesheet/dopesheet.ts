// The dope sheet (design.md 3.9): a row per object in outliner order, its
// keys as markers, the current-frame cursor, the play range on a ruler that
// scrubs, zoom (Ctrl+wheel) and pan (Shift+wheel or a horizontal wheel) in
// time, the key selection (panel state, never history) and the gestures of
// gestures.ts. It docks below the viewport, which stays usable.
// Invariants: only the rows in view and, in them, the keys inside the
// visible frame span are DOM elements (each `[data-testid=dopesheet-key]`
// with data-name, data-frame, aria-selected), so 10,000 keys cost what the
// few hundred in view cost; rendering happens at most once per animation
// frame (render requests coalesce); names reach the DOM as text only.
// Cost: a render is O(rows in view x log keys + keys in view).
import { el } from '../../widgets/dom';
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
  private readonly rowEls = new Map<number, HTMLElement>();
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
    this.content = el('div', { class: 'ds-content' });
    this.scroller = el('div', { class: 'ds-scroll' }, [this.content]);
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
    new ResizeObserver(() => this.invalidate()).observe(this.scroller);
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
    for (const row of this.rowEls.values()) row.remove();
    this.rowEls.clear();
    this.content.style.height = `${this.order.length * ROW_PX}px`;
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
    const top = Math.floor(this.scroller.scrollTop / ROW_PX);
    const bottom = Math.min(this.order.length, Math.ceil((this.scroller.scrollTop + this.scroller.clientHeight) / ROW_PX) + 1);
    const keep = new Set<number>();
    for (let r = top; r < bottom; r++) {
      const i = this.order[r];
      keep.add(i);
      this.renderRow(i, r, Math.floor(this.first) - 1, Math.ceil(last) + 1);
    }
    for (const [i, row] of this.rowEls) {
      if (!keep.has(i)) {
        row.remove();
        this.rowEls.delete(i);
      }
    }
    this.shown = true;
  }

  private renderRow(i: number, r: number, f0: number, f1: number): void {
    const s = this.host.store.session!;
    let row = this.rowEls.get(i);
    if (!row) {
      const name = s.engine.nameOf(i);
      row = el('div', { class: 'ds-row', testid: 'dopesheet-row', attrs: { 'data-name': name, 'data-index': String(i) } }, [
        el('div', { class: 'ds-name', text: name, attrs: { title: name } }),
        el('div', { class: 'ds-track' }),
      ]);
      this.rowEls.set(i, row);
      this.content.appendChild(row);
    }
    row.style.top = `${r * ROW_PX}px`;
    row.classList.toggle('object-selected', this.host.store.selected === i);
    const name = row.dataset.name!;
    const frames = s.engine.timelineOf(i).frames();
    const chosen = this.sel.get(i);
    const keys: HTMLElement[] = [];
    for (let k = lowerBound(frames, f0); k < frames.length && frames[k] <= f1; k++) {
      const f = frames[k];
      const on = chosen?.has(f) ?? false;
      const key = el('div', { class: on ? 'ds-key selected' : 'ds-key', testid: 'dopesheet-key', attrs: { 'data-name': name, 'data-frame': String(f), 'aria-selected': String(on), title: `${name}: key at ${f}` } });
      key.style.left = `${this.x(f)}px`;
      keys.push(key);
    }
    row.lastElementChild!.replaceChildren(...keys);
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

  private trackWidth(): number {
    return this.scroller.clientWidth - NAMES_PX;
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
    this.scroller.addEventListener('scroll', () => this.invalidate());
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
