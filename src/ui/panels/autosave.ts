// The autosave's face: a small indicator in the toolbar (`[data-testid=
// autosave-state]`, data-state saved / pending / failed / off) and, when a
// write fails, a warning over the viewport (`[data-testid=autosave-warning]`)
// that stays until a later write or a file save succeeds, with a Save button.
// Invariants: the warning can only be hidden by a success, never by a timer
// or another message; after a file save, failing retries of the work that
// file holds do not raise it again, a failure after the next change does;
// text only via textContent.
// Cost: O(1) per status change; a status equal to the one shown writes nothing.
import type { AutosaveStatus } from '../session/autosave';
import { button, el, setAttr, setText } from '../widgets/dom';

/** The indicator and the warning. */
export class AutosaveView {
  /** Goes in the toolbar. */
  readonly indicator: HTMLElement;
  /** Goes over the viewport. */
  readonly warning: HTMLElement;
  private readonly warningText: HTMLElement;
  /** A file save holds everything since the last change: failures do not warn until the next change. */
  private covered = false;

  constructor(onSave: () => void) {
    this.indicator = el('span', { class: 'autosave-state', testid: 'autosave-state', attrs: { 'data-state': 'pending', title: 'Autosave' } });
    this.warningText = el('span', { class: 'autosave-warning-text' });
    this.warning = el('div', { class: 'autosave-warning', testid: 'autosave-warning', attrs: { role: 'alert' } }, [
      this.warningText,
      button('Save file…', 'Download the scene file now (Ctrl+S)', onSave, { class: 'autosave-save' }),
    ]);
    this.warning.hidden = true;
  }

  /** Shows a status of the autosave (null: no storage in this browser). */
  show(status: AutosaveStatus | null): void {
    const state = status?.state ?? 'off';
    // an unchanged state writes nothing (no restyle of the toolbar)
    setAttr(this.indicator, 'data-state', state);
    setText(this.indicator, state === 'saved' ? 'Saved' : state === 'pending' ? 'Saving…' : state === 'failed' ? 'Not saved' : 'No autosave');
    setAttr(this.indicator, 'title', state === 'saved' ? 'Your work is autosaved in this browser'
      : state === 'failed' ? 'Autosave is failing: save the scene file to keep your latest changes'
        : state === 'off' ? 'This browser gives the page no storage: nothing is autosaved' : 'Autosaving…');
    if (status?.state === 'failed') {
      this.warningText.textContent = `Autosave failed: ${status.message}. Your latest changes are only in this tab; save the scene file to keep them (the studio keeps retrying).`;
      this.warning.hidden = this.covered;
    } else if (status?.state === 'saved' && !this.warning.hidden) this.warning.hidden = true; // no write (no restyle) when already hidden
  }

  /** A file save succeeded: the work is safe, so the warning may go. */
  saved(): void {
    this.covered = true;
    this.warning.hidden = true;
  }

  /** The scene changed (load, edit, undo, redo): a failing autosave matters again. */
  edited(): void {
    this.covered = false;
  }
}
