// What the graph editor needs from the studio, as narrow interfaces (src/app.ts's
// Studio satisfies GraphHost), shared by the eager dock and the lazy editor.
// Invariants: types only.
import type { SessionStore } from '../../session/store';
import type { KeyTargets } from '../../session/eases';

/** The dope sheet's key selection (object index -> frames), or null when nothing is selected there. */
export type SelectedKeys = KeyTargets | null;

/**
 * The studio's per-redraw hook, structurally (viewport/drawlist.ts's
 * OverlayProvider, which panels may not import): called when a frame is
 * redrawn, once per pane.
 */
export interface RedrawHook {
  contribute(pane: unknown, ctx: { readonly paneIndex: number }): void;
}

/** The studio as the graph editor sees it. */
export interface GraphHost {
  readonly store: SessionStore;
  readonly toolbar: { readonly viewSlot: HTMLElement };
  readonly layout: { dock(panel: HTMLElement): void };
  readonly overlays: RedrawHook[];
  readonly status: { show(message: string, ms?: number): void };
  requestDraw(): void;
  goTo(frame: number): void;
  /**
   * The dope sheet's selected keys, when a dope sheet is wired (absent or
   * null: none; the preset then applies to the key whose segment holds the
   * current frame).
   */
  selectedKeys?(): SelectedKeys;
}
