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
// vacant (skipped: invisible, unfocusable, no height) but keep the style and
// layout they got as they arrived, so the first selection restyles the body
// alone and lays out only the fields whose text it writes.
// Cost: one dynamic import and the fields' DOM (~200 ms CPU on a slow
// machine), at idle when preloaded; O(1) per call.
import { atIdle } from '../../session/idle';
import { el } from '../../widgets/dom';
import type { InspectorFields } from './fields';
import type { InspectorCallbacks, InspectorInfo } from './types';

export type { InspectorCallbacks, InspectorInfo } from './types';

/** The inspector panel. */
export class Inspector {
  readonly element: HTMLElement;
  private readonly empty: HTMLElement;
  private fields: InspectorFields | null = null;
  private loading: Promise<void> | null = null;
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
    this.empty.hidden = !!info;
    // No selection: the fields are vacant (studio.css: content-visibility: hidden, no height; styled and laid
    // out before they first went vacant, see load), so the first selection only reveals them.
    this.fields?.body.classList.toggle('vacant', !info);
    if (info) this.fields ? this.fields.show(info) : this.load();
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
    atIdle(() => this.load());
  }

  private load(): void {
    this.loading ??= import('./fields').then(({ InspectorFields }) => {
      const f = new InspectorFields(this.callbacks);
      this.element.append(f.body);
      f.prime();
      this.fields = f;
      // Style and lay the fields out now (at idle when preloaded), while they still show: vacant, their
      // contents are skipped, and would otherwise wait for the first selection to be styled and laid out.
      if (!this.info) void f.body.offsetHeight;
      this.show(this.info); // vacant, or the selection's facts
      if (this.keyState) f.setKeyState(...this.keyState);
      if (this.matrix) f.setMatrix(this.matrix);
    });
  }
}
