// The inspector panel's eager shell: its heading and empty state are in the
// first load; the fields (fields.ts: translation, rotation, stretch, matrix,
// mode, key buttons) load at idle after start (preload, from app.ts) or on
// the first selection, whichever comes first, and then take every call.
// Once built, the fields are primed (fields.ts prime: their code and the
// keying path run once on samples), so the first selection and the first key
// do not pay for code running for the first time.
// Invariants: until the fields arrive, the latest show / setKeyState /
// setMatrix are remembered and replayed once, so nothing a caller said is
// lost; after that the shell only forwards. With no selection the fields are
// vacant (invisible, unfocusable, no height) but keep their style and layout.
// Cost: one dynamic import and the fields' DOM (~200 ms CPU on a slow
// machine), at idle when preloaded; O(1) per call.
import { el } from '../../widgets/dom';
import type { InspectorFields } from './fields';
import type { InspectorCallbacks, InspectorInfo } from './types';

export type { InspectorCallbacks, InspectorInfo } from './types';

/** The inspector panel. */
export class Inspector {
  readonly element: HTMLElement;
  private readonly empty: HTMLElement;
  private fields: InspectorFields | null = null;
  private loading = false;
  private info: InspectorInfo | null = null;
  private keyState: [number, boolean, number, boolean] | null = null;
  private matrix: number[] | null = null;

  constructor(private readonly callbacks: InspectorCallbacks) {
    this.empty = el('p', { class: 'muted', text: 'Select an object: click it in the outliner, right-click or Ctrl+click it in the viewport.' });
    this.element = el('aside', { class: 'panel inspector', testid: 'inspector', attrs: { 'aria-label': 'Inspector' } }, [
      el('h2', { text: 'Inspector' }), this.empty,
    ]);
  }

  /** Shows an object's facts, or the empty state for null. */
  show(info: InspectorInfo | null): void {
    this.info = info;
    this.empty.hidden = info !== null;
    if (this.fields) {
      vacate(this.fields.body, info === null);
      if (info) this.fields.show(info);
    } else if (info) this.load();
  }

  /** Shows whether the current frame holds a key, how many there are, and whether the pose is unkeyed. */
  setKeyState(frame: number, keyed: boolean, keyCount: number, posed: boolean): void {
    if (this.fields) this.fields.setKeyState(frame, keyed, keyCount, posed);
    else this.keyState = [frame, keyed, keyCount, posed];
  }

  /** Shows a local matrix (skips the work when it is the one already shown). */
  setMatrix(m: ArrayLike<number>): void {
    if (this.fields) this.fields.setMatrix(m);
    else this.matrix = Array.from(m);
  }

  /** Loads and builds the fields when the page is next idle, so a first selection does not wait for them. */
  preload(): void {
    const idle = (globalThis as { requestIdleCallback?: (f: () => void) => void }).requestIdleCallback;
    if (idle) idle(() => this.load());
    else setTimeout(() => this.load(), 0);
  }

  private load(): void {
    if (this.loading) return;
    this.loading = true;
    void import('./fields').then(({ InspectorFields }) => {
      const f = new InspectorFields(this.callbacks);
      this.element.append(f.body);
      f.prime();
      this.fields = f;
      this.show(this.info); // vacant, or the selection's facts
      if (this.keyState) f.setKeyState(...this.keyState);
      if (this.matrix) f.setMatrix(this.matrix);
    });
  }
}

/**
 * Hides the fields without dropping their layout (`.vacant`: invisible, no
 * height, still styled and laid out), so the first selection after the idle
 * preload only reveals them instead of styling and laying out ~150 elements.
 */
function vacate(body: HTMLElement, vacant: boolean): void {
  body.classList.toggle('vacant', vacant); // visibility: hidden also keeps the fields from focus and the pointer
}
