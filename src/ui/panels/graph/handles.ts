// The graph editor's ease handles as DOM elements over its canvas (so tests
// and assistive tech find them): two `[data-testid=ease-handle]` per segment
// (`data-frame` = the segment's first key, `data-which` 1 or 2), placed at
// pixel positions the editor computes, and the drag gesture on them.
// Invariants: a drag captures the pointer from press to release; it reports
// every move (live preview), then exactly one of release or cancel (Escape,
// pointercancel, or a lost capture before release); elements are reused
// between layouts (a pool), so a redraw mid-drag keeps the dragged element.
// Cost: O(segments) per layout; O(1) per pointer event.
import { el } from '../../widgets/dom';

/** Where one handle goes. */
export interface HandleSpot {
  readonly frame: number;
  readonly which: 1 | 2;
  readonly x: number;
  readonly y: number;
  /** Whether the handle belongs to the segment the preset applies to. */
  readonly current: boolean;
}

/** What a drag reports: pixel positions relative to the layer. */
export interface HandleDrag {
  start(frame: number, which: 1 | 2): void;
  move(x: number, y: number): void;
  release(): void;
  cancel(): void;
}

/** The layer of handles. */
export class HandleLayer {
  readonly element: HTMLElement;
  private readonly pool: HTMLElement[] = [];
  private dragging: HTMLElement | null = null;
  private readonly onKey = (e: KeyboardEvent) => {
    if (e.key === 'Escape' && this.dragging) {
      e.preventDefault();
      e.stopPropagation();
      this.end(false);
    }
  };

  constructor(private readonly drag: HandleDrag) {
    this.element = el('div', { class: 'graph-handles' });
  }

  /** Whether a handle is being dragged. */
  get active(): boolean {
    return this.dragging !== null;
  }

  /** Shows one element per spot (the rest hidden). */
  layout(spots: readonly HandleSpot[]): void {
    while (this.pool.length < spots.length) this.pool.push(this.create());
    for (let i = 0; i < this.pool.length; i++) {
      const h = this.pool[i];
      const s = spots[i];
      h.hidden = !s;
      if (!s) continue;
      h.dataset.frame = String(s.frame);
      h.dataset.which = String(s.which);
      h.classList.toggle('current', s.current);
      h.setAttribute('aria-label', `Ease handle ${s.which} of the segment from frame ${s.frame}`);
      h.style.transform = `translate(${s.x.toFixed(1)}px, ${s.y.toFixed(1)}px)`;
    }
  }

  private create(): HTMLElement {
    const h = el('div', { class: 'ease-handle', testid: 'ease-handle', attrs: { role: 'button' } });
    h.addEventListener('pointerdown', (e) => this.down(h, e));
    h.addEventListener('pointermove', (e) => {
      if (this.dragging === h) this.drag.move(...this.local(e));
    });
    h.addEventListener('pointerup', () => this.end(true));
    h.addEventListener('pointercancel', () => this.end(false));
    h.addEventListener('lostpointercapture', () => this.end(false));
    this.element.append(h);
    return h;
  }

  private down(h: HTMLElement, e: PointerEvent): void {
    if (e.button !== 0 || this.dragging) return;
    e.preventDefault();
    e.stopPropagation();
    h.setPointerCapture(e.pointerId);
    this.dragging = h;
    h.classList.add('dragging');
    window.addEventListener('keydown', this.onKey, true);
    this.drag.start(Number(h.dataset.frame), h.dataset.which === '2' ? 2 : 1);
  }

  private end(release: boolean): void {
    const h = this.dragging;
    if (!h) return;
    this.dragging = null;
    h.classList.remove('dragging');
    window.removeEventListener('keydown', this.onKey, true);
    if (release) this.drag.release();
    else this.drag.cancel();
  }

  private local(e: PointerEvent): [number, number] {
    const r = this.element.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  }
}
