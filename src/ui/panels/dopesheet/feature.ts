// The dope sheet as one loadable feature: the panel plus its key commands
// (scale, ease, delete, copy and paste through the clipboard events, fps
// keeping seconds) behind one small
// interface, so the studio loads all of it on demand (dock.ts imports it on
// first use) and the first page load stays small. It follows the store
// itself: a new scene gives new rows, an edit redraws, an undo or redo
// selects the keys it brought back.
// Invariants: every method works on the panel's own selection; messages go
// to the host's status line.
// Cost: loading is one chunk; each call is its command's cost.
import type { Change } from '../../session/edits';
import type { KeySelection } from '../../session/keyops';
import type { SessionStore } from '../../session/store';
import { button, el, isTypingTarget } from '../../widgets/dom';
import { copySelection, deleteSelection, easeSelection, pasteText, scaleSelection, setFpsKeepingSeconds } from './commands';
import { DopeSheet } from './dopesheet';

/** What the studio gives the feature. */
export interface DopeSheetFeatureHost {
  readonly store: SessionStore;
  goTo(frame: number): void;
  status(message: string): void;
}

/** The dope sheet and its commands. */
export class DopeSheetFeature {
  readonly panel: DopeSheet;

  constructor(private readonly host: DopeSheetFeatureHost) {
    this.panel = new DopeSheet({
      store: host.store, goTo: (f) => host.goTo(f), status: (m) => host.status(m),
      scale: (factor) => this.done(scaleSelection(host.store, this.panel.selection, factor)),
      ease: (e) => this.done(easeSelection(host.store, this.panel.selection, e)),
    });
    const store = host.store;
    const rows = () => {
      const { scene, engine } = store.session!;
      this.panel.setObjects(scene.objects.map((o) => (o.parent === null ? -1 : engine.indexOf(o.parent))));
    };
    if (store.session) rows();
    store.changed.subscribe((c) => {
      if (c.kind === 'load') rows();
      else if (c.kind !== 'edit' && c.edit) this.reselect(c.edit.changes, c.kind === 'undo');
      this.panel.invalidate();
    });
    store.selection.subscribe(() => this.panel.invalidate());
    this.listenClipboard();
  }

  /** Ctrl+C / Ctrl+V through the document's copy and paste events (JSON in the system clipboard), while open. */
  private listenClipboard(): void {
    const active = (e: ClipboardEvent) => this.panel.open && !!this.host.store.session && !isTypingTarget(e.target);
    document.addEventListener('copy', (e) => {
      if (!active(e)) return;
      const text = this.copy();
      if (text === null) return;
      e.clipboardData?.setData('text/plain', text);
      e.preventDefault();
    });
    document.addEventListener('paste', (e) => {
      if (!active(e)) return;
      e.preventDefault();
      this.paste(e.clipboardData?.getData('text/plain') ?? '');
    });
  }

  /** After an fps change: offers to keep every key's time in seconds instead (undoes the fps edit, then scales). */
  offerKeepSeconds(stage: HTMLElement, old: number, fps: number, label: string): void {
    stage.querySelector('.fps-offer')?.remove();
    const store = this.host.store;
    const offer = el('div', { class: 'fps-offer', testid: 'fps-offer', attrs: { role: 'group', 'aria-label': 'Keep key times' } }, [
      el('span', { text: `${old} → ${fps} fps: the keys keep their frames.` }),
      button('Keep key times in seconds', 'Scale every key (and the range) so its time in seconds stays', () => {
        offer.remove();
        if (store.history.undoLabel === label && store.undo()) this.keepSeconds(fps);
      }, { testid: 'fps-keep-seconds' }),
      button('×', 'Keep the frames', () => offer.remove(), { attrs: { 'aria-label': 'Keep the frames' } }),
    ]);
    stage.append(offer);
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
  reselect(changes: readonly Change[], undo: boolean): void {
    const sel = new Map<number, Set<number>>();
    for (const c of changes) {
      if (c.kind !== 'keys') continue;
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
