// The timeline strip along the bottom of the viewport: frame ticks and
// numbers, the current-frame cursor, the selected object's keyframes as
// markers, click / drag to scrub; the play range's band and its draggable
// handles come with rangedrag.ts, imported once the strip exists (so the
// first load carries none of it). Like the original it hides until the pointer
// nears the bottom edge and fades out when it leaves; pinning (the `'` key)
// keeps it shown.
// Invariants: positions are percentages of the track, so a resize only
// rebuilds the tick density, never the markers; one marker element per key
// (`data-testid=keyframe-marker`, `data-frame`); scrubbing reports integer
// frames clamped to the range; hidden means `visibility: hidden` after the fade.
// Cost: ticks rebuilt on range / width change (<= ~200 elements); markers
// touched only when the key list changes, and then only for the keys added
// or removed (one insert or removal for a key set or undone); setFrame
// touches two styles.
import type { SessionStore } from '../../session/store';
import { el, setAttr } from '../../widgets/dom';
import { clampFrame } from '../../session/playback';
import { releaseFocus } from '../../input/pointer';
import { reuseSorted } from '../../widgets/reuse';
import { tickFrames, tickSteps } from '../../widgets/ticks';

/** How close (px) to the bottom edge the pointer must come to reveal the strip. */
export const REVEAL_ZONE_PX = 64;

/** What the strip reports. */
export interface TimelineCallbacks {
  /** The user scrubbed to `frame` (integer, in range). */
  onScrub(frame: number): void;
  /** The store whose play range the band shows and its handles edit (rangedrag.ts). */
  readonly store: SessionStore;
}

/** The timeline strip widget. */
export class TimelineStrip {
  readonly element: HTMLElement;
  /** The track (rangedrag.ts puts the play range's band in it). */
  readonly track: HTMLElement;
  private readonly ticks: HTMLElement;
  private readonly markers: HTMLElement;
  private readonly cursor: HTMLElement;
  private readonly cursorLabel: HTMLElement;
  private readonly rangeLabel: HTMLElement;
  private playRange: [number, number] | null = null;
  private start = 0;
  private end = 0;
  private frame = 0;
  private keyFrames: readonly number[] = [];
  /** The frames of the markers shown, in DOM order. */
  private markerFrames: readonly number[] = [];
  private selectedKeys: ReadonlySet<number> = new Set();
  private tickWidth = -1;
  private scrubbing = false;
  private near = false;

  constructor(readonly callbacks: TimelineCallbacks) {
    this.cursorLabel = el('span', { class: 'tl-cursor-label' });
    this.cursor = el('div', { class: 'tl-cursor' }, [this.cursorLabel]);
    this.ticks = el('div', { class: 'tl-ticks', attrs: { 'aria-hidden': 'true' } });
    this.markers = el('div', { class: 'tl-markers' });
    this.track = el('div', { class: 'tl-track', attrs: { role: 'slider', 'aria-label': 'Frame', tabindex: '0' } }, [
      this.ticks,
      this.markers,
      this.cursor,
    ]);
    this.rangeLabel = el('span', { class: 'tl-range' });
    this.element = el('section', { class: 'timeline', testid: 'timeline', attrs: { 'aria-label': 'Timeline' } }, [
      this.track,
      this.rangeLabel,
    ]);
    this.listen();
    new ResizeObserver(() => this.layoutTicks()).observe(this.track);
    void import('./rangedrag').then((m) => m.attachRange(this));
  }

  /** Sets the frame range (inclusive). */
  setRange(start: number, end: number): void {
    if (start === this.start && end === this.end) return;
    this.start = start;
    this.end = end;
    this.track.setAttribute('aria-valuemin', String(start));
    this.track.setAttribute('aria-valuemax', String(end));
    this.labelRange();
    this.tickWidth = -1;
    this.layoutTicks();
    this.placeMarkers();
    this.setFrame(this.frame, true);
  }

  /** Shows the play range (null: the whole timeline plays) in the range label (rangedrag.ts calls this). */
  showPlayRange(range: readonly [number, number] | null): void {
    if (range?.[0] === this.playRange?.[0] && range?.[1] === this.playRange?.[1]) return;
    this.playRange = range ? [range[0], range[1]] : null;
    this.labelRange();
  }

  /** The label: the frame range, or the play range "of" it. */
  private labelRange(): void {
    const whole = `${this.start}–${this.end}`;
    const r = this.playRange;
    this.rangeLabel.textContent = r ? `${r[0]}–${r[1]} of ${whole}` : whole;
    this.rangeLabel.title = r ? `Plays frames ${r[0]}–${r[1]} of ${whole}` : `Frames ${whole}`;
  }

  /** Moves the cursor to `frame`. */
  setFrame(frame: number, force = false): void {
    if (frame === this.frame && !force) return;
    this.frame = frame;
    this.cursor.style.left = `${this.percent(frame)}%`;
    this.cursorLabel.textContent = String(frame);
    this.track.setAttribute('aria-valuenow', String(frame));
    for (const m of this.markers.children) (m as HTMLElement).classList.toggle('current', Number((m as HTMLElement).dataset.frame) === frame);
  }

  /** Shows the selected object's keyframes (empty when nothing is selected). */
  setKeys(frames: readonly number[]): void {
    if (frames.length === this.keyFrames.length && frames.every((f, i) => f === this.keyFrames[i])) return;
    this.keyFrames = frames.slice();
    this.placeMarkers();
  }

  /** Marks the markers of keys selected in the dope sheet (class `selected`). */
  setSelectedKeys(frames: ReadonlySet<number> | undefined): void {
    this.selectedKeys = frames ?? new Set();
    for (const m of this.markers.children) (m as HTMLElement).classList.toggle('selected', this.selectedKeys.has(Number((m as HTMLElement).dataset.frame)));
  }

  /** Pinned: always shown; unpinned: revealed on hover near the bottom edge. */
  setPinned(pinned: boolean): void {
    this.element.classList.toggle('pinned', pinned);
  }

  get pinned(): boolean {
    return this.element.classList.contains('pinned');
  }

  private percent(frame: number): number {
    const span = this.end - this.start;
    return span <= 0 ? 0 : ((frame - this.start) / span) * 100;
  }

  /**
   * One marker per key: a shown key keeps its marker, an added key inserts one,
   * a removed key's marker goes or is rewritten for a new key at its place
   * (widgets/reuse.ts), and in each only what differs is written; so keying a
   * frame touches one marker, not every marker after it.
   */
  private placeMarkers(): void {
    const shown = Array.from(this.markers.children) as HTMLElement[];
    const plan = reuseSorted(this.markerFrames, this.keyFrames);
    let last = -1; // the last shown marker kept so far
    let fresh: HTMLElement[] = []; // new markers waiting to go in before shown[last + 1], in one insertion
    const insert = () => {
      if (fresh.length === 0) return;
      const before = shown[last + 1];
      if (before) before.before(...fresh);
      else this.markers.append(...fresh);
      fresh = [];
    };
    this.keyFrames.forEach((f, k) => {
      const from = plan[k];
      if (from >= 0) {
        insert();
        for (let r = last + 1; r < from; r++) shown[r].remove();
        last = from;
        this.fillMarker(shown[from], f);
      } else {
        const m = el('div', { class: 'tl-marker', testid: 'keyframe-marker' });
        this.fillMarker(m, f); // filled before it joins the page
        fresh.push(m);
      }
    });
    insert();
    for (let r = last + 1; r < shown.length; r++) shown[r].remove();
    this.markerFrames = this.keyFrames;
  }

  private fillMarker(m: HTMLElement, f: number): void {
    setAttr(m, 'data-frame', String(f));
    setAttr(m, 'title', `key at frame ${f}`);
    const left = `${this.percent(f)}%`;
    if (m.style.left !== left) m.style.left = left;
    m.classList.toggle('current', f === this.frame);
    m.classList.toggle('selected', this.selectedKeys.has(f));
  }

  private layoutTicks(): void {
    const width = this.track.clientWidth;
    if (width === 0 || width === this.tickWidth) return;
    this.tickWidth = width;
    const { minor, label } = tickSteps(this.end - this.start, width);
    const nodes = tickFrames(this.start, this.end, minor).map((f) => {
      const major = f % label === 0;
      const tick = el('div', { class: major ? 'tl-tick major' : 'tl-tick' }, major ? [el('span', { text: String(f) })] : []);
      tick.style.left = `${this.percent(f)}%`;
      return tick;
    });
    this.ticks.replaceChildren(...nodes);
  }

  /** The frame (whole, in range) under a client x. */
  frameAtX(clientX: number): number {
    const box = this.track.getBoundingClientRect();
    const t = box.width > 0 ? (clientX - box.left) / box.width : 0;
    return clampFrame(this.start + t * (this.end - this.start), this.start, this.end);
  }

  private scrubTo(clientX: number): void {
    const f = this.frameAtX(clientX);
    if (f !== this.frame) this.callbacks.onScrub(f);
  }

  private listen(): void {
    this.track.addEventListener('pointerdown', (e) => {
      if (e.button !== 0) return;
      releaseFocus();
      this.scrubbing = true;
      this.track.setPointerCapture(e.pointerId);
      this.scrubTo(e.clientX);
      e.preventDefault();
    });
    this.track.addEventListener('pointermove', (e) => {
      if (this.scrubbing) this.scrubTo(e.clientX);
    });
    const stop = () => {
      this.scrubbing = false;
      this.updateReveal();
    };
    this.track.addEventListener('pointerup', stop);
    this.track.addEventListener('pointercancel', stop);
    this.track.addEventListener('keydown', (e) => this.onKey(e));
    this.element.addEventListener('focusin', () => this.updateReveal());
    this.element.addEventListener('focusout', () => queueMicrotask(() => this.updateReveal()));
    window.addEventListener('pointermove', (e) => {
      this.near = e.clientY >= window.innerHeight - REVEAL_ZONE_PX || this.element.contains(e.target as Node);
      this.updateReveal();
    });
    document.documentElement.addEventListener('pointerleave', () => {
      this.near = false;
      this.updateReveal();
    });
  }

  private updateReveal(): void {
    this.element.classList.toggle('revealed', this.near || this.scrubbing || this.element.matches(':focus-within'));
  }

  private onKey(e: KeyboardEvent): void {
    const step = e.key === 'ArrowLeft' ? -1 : e.key === 'ArrowRight' ? 1 : 0;
    if (step === 0) return;
    e.preventDefault();
    e.stopPropagation(); // the arrows scrub here instead of flying the camera
    const f = clampFrame(this.frame + step, this.start, this.end);
    if (f !== this.frame) this.callbacks.onScrub(f);
  }
}
