// The dope sheet's place in the studio before and after its code loads: the
// toggle button, the dock below the viewport, the key commands the bindings
// call, the binding context, the fps change (whose
// "keep key times in seconds" offer comes with the panel's code) and the key
// selection for other panels (the timeline strip, the graph editor's ease
// preset). The panel itself (feature.ts) loads on the first toggle, so the
// studio's first load stays small.
// Invariants: until the panel is loaded every command but toggle is a no-op
// and `selectedKeys()` is null (copy and paste, feature.ts, listen only once
// it is loaded); `keySelection` fires after every
// change of the selected keys (payload: selectedKeys()).
// Cost: O(1) until loaded; then the panel's.
import type { BindingContext } from '../../input/keys';
import { setFps } from '../../session/edits';
import { Emitter } from '../../session/signal';
import type { SessionStore } from '../../session/store';
import { button, el, setPressed } from '../../widgets/dom';
import type { DopeSheetFeature } from './feature';

/** Selected keys: object index -> frames. */
export type SelectedKeys = ReadonlyMap<number, ReadonlySet<number>>;

/** What the dock needs from the studio. */
export interface DopeSheetDockHost {
  readonly store: SessionStore;
  goTo(frame: number): void;
  status(message: string): void;
  /** Where the fps offer goes (over the viewport). */
  stage(): HTMLElement;
}

const OPEN: ReadonlySet<BindingContext> = new Set(['dopesheet']);
const CLOSED: ReadonlySet<BindingContext> = new Set();

/** The toggle, the dock and the lazily loaded panel. */
export class DopeSheetDock {
  readonly toggleButton: HTMLButtonElement;
  /** Stands where the panel goes until it loads. */
  readonly element = el('div', { class: 'dock' });
  /** After every change of the selected keys. */
  readonly keySelection = new Emitter<SelectedKeys | null>();
  private feature: DopeSheetFeature | null = null;
  private loading: Promise<DopeSheetFeature> | null = null;

  constructor(private readonly host: DopeSheetDockHost) {
    this.toggleButton = button('Dope sheet', 'Dope sheet: every key of every object (u)', () => this.toggle(), { testid: 'dopesheet-toggle' });
    setPressed(this.toggleButton, false);
  }

  get open(): boolean {
    return !!this.feature?.panel.open;
  }

  /** The binding contexts active now (`when: 'dopesheet'` bindings act while it is open). */
  contexts(): ReadonlySet<BindingContext> {
    return this.open ? OPEN : CLOSED;
  }

  /** The dope sheet's selected keys; null while it is closed or nothing is selected. */
  selectedKeys(): SelectedKeys | null {
    const sel = this.open ? this.feature!.selection : null;
    return sel && sel.size > 0 ? sel : null;
  }

  toggle(): void {
    void this.load().then((d) => {
      d.panel.toggle();
      setPressed(this.toggleButton, d.panel.open);
      this.keySelection.emit(this.selectedKeys());
    });
  }

  selectAll(): void {
    this.feature?.panel.selectAll();
  }

  escape(): void {
    this.feature?.panel.escape();
  }

  deleteSelected(): void {
    this.feature?.deleteSelected();
  }

  /** The shown frame changed: the cursor moves on the next animation frame. */
  frameChanged(): void {
    this.feature?.panel.invalidate();
  }

  /** Sets the fps (one edit) and offers to keep every key's time in seconds instead (design.md 3.9). */
  changeFps(fps: number): void {
    const { store } = this.host;
    const s = store.session;
    const old = s?.scene.timeline.fps;
    const edit = s && setFps(s, fps);
    if (!edit || old === undefined) return;
    store.commit(edit);
    void this.load().then((d) => d.offerKeepSeconds(this.host.stage(), old, fps, edit.label));
  }

  /** Loads the dope sheet's code on first use. */
  private load(): Promise<DopeSheetFeature> {
    this.loading ??= import('./feature').then(({ DopeSheetFeature }) => {
      const h = this.host;
      const d = new DopeSheetFeature({ store: h.store, goTo: (f) => h.goTo(f), status: (m) => h.status(m) });
      d.panel.keySelection.subscribe(() => this.keySelection.emit(this.selectedKeys()));
      this.element.replaceWith(d.panel.element);
      this.feature = d;
      return d;
    });
    return this.loading;
  }
}
