// The studio page's skeleton: toolbar on top; outliner, viewport stage and
// inspector side by side; over the stage the viewport tool bar, the pane
// labels, the error area, the status line and the timeline strip; the drop
// highlight and the help overlay over everything.
// Invariants: the canvas is `canvas#viewport` and fills the stage; pane
// labels match the pane layout (one `[data-testid=compare-pane]` with
// `data-mode` per pane when there is more than one).
// Cost: built once; setPanes is O(panes).
import { el } from '../widgets/dom';

/** The widgets' root elements, in the order the page needs them. */
export interface LayoutParts {
  toolbar: HTMLElement;
  outliner: HTMLElement;
  inspector: HTMLElement;
  viewbar: HTMLElement;
  timeline: HTMLElement;
  errors: HTMLElement;
  status: HTMLElement;
  help: HTMLElement;
  drop: HTMLElement;
  /** Docked below the viewport (the dope sheet); hidden panels take no room. */
  dock?: HTMLElement;
}

/** The page, built into `root` (usually document.body). */
export class Layout {
  readonly canvas: HTMLCanvasElement;
  readonly stage: HTMLElement;
  private readonly panes: HTMLElement;

  constructor(root: HTMLElement, parts: LayoutParts) {
    this.canvas = el('canvas', { attrs: { id: 'viewport', 'aria-label': '3D viewport: right-click or Ctrl+click picks, drag orbits, wheel zooms' } });
    this.panes = el('div', { class: 'panes', attrs: { 'aria-hidden': 'true' } });
    this.stage = el('main', { class: 'stage' }, [this.canvas, this.panes, parts.viewbar, parts.errors, parts.status, parts.timeline]);
    const center = el('div', { class: 'center' }, parts.dock ? [this.stage, parts.dock] : [this.stage]);
    const workspace = el('div', { class: 'workspace' }, [parts.outliner, center, parts.inspector]);
    root.replaceChildren(parts.toolbar, workspace, parts.drop, parts.help);
  }

  /** Labels the panes: nothing for a single pane, one labelled region per mode otherwise. */
  setPanes(modes: readonly (string | null)[]): void {
    if (modes.length <= 1) {
      this.panes.replaceChildren();
      return;
    }
    this.panes.replaceChildren(
      ...modes.map((m) => el('div', { testid: 'compare-pane', attrs: { 'data-mode': m ?? 'scene' } }, [el('span', { class: 'pane-label', text: m ?? 'scene' })])),
    );
  }
}
