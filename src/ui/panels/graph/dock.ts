// The graph editor's eager part (design.md 3.10): the `[data-testid=graph-toggle]`
// button in the toolbar's view slot; the editor itself (editor.ts, with its
// drawing and CSS) loads on the first toggle and docks below the viewport.
// Invariants: aria-pressed mirrors the state at once; the editor follows as
// soon as it is loaded; while open it refreshes on each studio redraw
// (frame, edits, selection, live drags all redraw the viewport).
// Cost: O(1) per toggle and per redraw until loaded.
import { button, setPressed } from '../../widgets/dom';
import type { GraphEditor } from './editor';
import type { GraphHost } from './host';

/** The toggle and, once loaded, the editor. */
export class GraphDock {
  private readonly toggleButton: HTMLButtonElement;
  private editor: GraphEditor | null = null;
  private loading: Promise<void> | null = null;
  private on = false;

  constructor(private readonly host: GraphHost) {
    this.toggleButton = button('Graph', 'Graph editor (b)', () => this.toggle(), { testid: 'graph-toggle' });
    setPressed(this.toggleButton, false);
    host.toolbar.viewSlot.append(this.toggleButton);
    host.overlays.push(this);
  }

  /** Shows or hides the editor (the button and its key). */
  toggle(): void {
    this.on = !this.on;
    setPressed(this.toggleButton, this.on);
    if (this.editor) this.editor.setOpen(this.on);
    else this.loading ??= import('./editor').then(({ GraphEditor }) => {
      this.editor = new GraphEditor(this.host);
      this.editor.setOpen(this.on);
      this.host.requestDraw();
    });
    this.host.requestDraw();
  }

  /** On each redraw of the first pane: the editor follows the studio. */
  contribute(_pane: unknown, ctx: { readonly paneIndex: number }): void {
    if (ctx.paneIndex === 0 && this.on) this.editor?.refresh();
  }
}
