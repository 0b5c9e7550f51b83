// The studio page's skeleton: toolbar on top; outliner, the centre column and
// inspector side by side; the centre column holds the viewport stage over the
// docked panels (dock(): the graph editor); over the stage the viewport tool
// bar, the pane labels, the error area, the status line and the timeline
// strip; the drop highlight and the help overlay over everything.
// Invariants: the canvas is `canvas#viewport` and fills the stage; pane
// labels match the pane layout (one `[data-testid=compare-pane]` with
// `data-mode` per pane when there is more than one); a hidden docked panel
// takes no room, so the stage keeps the whole column.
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
  /** The viewport canvas when the page made it already (viewportCanvas), else a new one. */
  canvas?: HTMLCanvasElement;
}

/** A new `canvas#viewport` (the page may make it, and its context, before the studio). */
export function viewportCanvas(): HTMLCanvasElement {
  return el('canvas', { attrs: { id: 'viewport', 'aria-label': '3D viewport: right-click or Ctrl+click picks, drag orbits, wheel zooms' } });
}

/** The page, built into `root` (usually document.body). */
export class Layout {
  readonly canvas: HTMLCanvasElement;
  readonly stage: HTMLElement;
  private readonly panes: HTMLElement;
  private readonly center: HTMLElement;

  constructor(root: HTMLElement, parts: LayoutParts) {
    this.canvas = parts.canvas ?? viewportCanvas();
    this.panes = el('div', { class: 'panes', attrs: { 'aria-hidden': 'true' } });
    this.stage = el('main', { class: 'stage' }, [this.canvas, this.panes, parts.viewbar, parts.errors, parts.status, parts.timeline]);
    this.center = el('div', { class: 'center' }, parts.dock ? [this.stage, parts.dock] : [this.stage]);
    const workspace = el('div', { class: 'workspace' }, [parts.outliner, this.center, parts.inspector]);
    root.replaceChildren(parts.toolbar, workspace, parts.drop, parts.help);
  }

  /** Docks a panel below the viewport stage (the stage shrinks while it shows). */
  dock(panel: HTMLElement): void {
    this.center.append(panel);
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
