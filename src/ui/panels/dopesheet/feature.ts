// The dope sheet as one loadable feature: the panel plus its key commands
// (scale, delete, copy, paste, fps keeping seconds) behind one small
// interface, so the studio can load all of it on demand (dynamic import on
// first use) and the first page load stays small.
// Invariants: every method works on the panel's own selection; messages go
// to the host's status line.
// Cost: loading is one chunk; each call is its command's cost.
import type { KeySelection } from '../../session/keyops';
import type { SessionStore } from '../../session/store';
import { copySelection, deleteSelection, pasteText, scaleSelection, setFpsKeepingSeconds } from './commands';
import { DopeSheet } from './dopesheet';

/** What the studio gives the feature. */
export interface DopeSheetFeatureHost {
  readonly store: SessionStore;
  goTo(frame: number): void;
  status(message: string): void;
  /** The selection changed (the timeline strip marks the selected keys). */
  selectionChanged(): void;
}

/** The dope sheet and its commands. */
export class DopeSheetFeature {
  readonly panel: DopeSheet;

  constructor(private readonly host: DopeSheetFeatureHost) {
    this.panel = new DopeSheet({
      store: host.store, goTo: (f) => host.goTo(f), status: (m) => host.status(m),
      scale: (factor) => this.done(scaleSelection(host.store, this.panel.selection, factor)),
    });
    this.panel.keySelection.subscribe(() => host.selectionChanged());
  }

  get selection(): KeySelection {
    return this.panel.selection;
  }

  /** Delete: the selected keys (each object keeps one). */
  deleteSelected(): void {
    if (this.host.store.session) this.done(deleteSelection(this.host.store, this.panel.selection));
  }

  /** The clipboard text of the selected keys (null: none selected). */
  copy(): string | null {
    const s = this.host.store.session;
    const text = s ? copySelection(s, this.panel.selection) : null;
    const n = [...this.panel.selection.values()].reduce((sum, f) => sum + f.size, 0);
    this.host.status(text === null ? 'Select keys in the dope sheet to copy them.' : `Copied ${n} key${n === 1 ? '' : 's'}.`);
    return text;
  }

  /** Pastes clipboard text at the current frame. */
  paste(text: string): void {
    if (this.host.store.session) this.done(pasteText(this.host.store, text));
  }

  /** Changes the fps keeping every key's time in seconds. */
  keepSeconds(fps: number): void {
    const message = setFpsKeepingSeconds(this.host.store, fps);
    if (message) this.host.status(message);
  }

  /** After an undo or redo of a key edit: select the keys it brought back. */
  reselect(changes: readonly { kind: string; object?: number; slots?: readonly { frame: number; before: unknown; after: unknown }[] }[], undo: boolean): void {
    const sel = new Map<number, Set<number>>();
    for (const c of changes) {
      if (c.kind !== 'keys' || !c.slots || c.object === undefined) continue;
      const frames = new Set(c.slots.filter((slot) => (undo ? slot.before : slot.after)).map((slot) => slot.frame));
      if (frames.size > 0) sel.set(c.object, frames);
    }
    if (sel.size > 0) this.panel.setSelection(sel);
  }

  private done(r: { message: string; result: { selection: Map<number, Set<number>> } | null }): void {
    this.host.status(r.message);
    if (r.result) this.panel.setSelection(r.result.selection);
  }
}
