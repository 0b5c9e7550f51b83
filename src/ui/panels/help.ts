// The key-binding overlay (`?`), generated from the binding table so it always
// lists what the keys really do. Escape, `?` or a click outside closes it.
// Invariants: it is a modal dialog (role=dialog, aria-modal) while open and is
// hidden (not just transparent) while closed.
// Cost: built once.
import { button, el } from '../widgets/dom';
import { BINDINGS, HELD_HELP } from '../input/keys';

/** The help overlay widget. */
export class HelpOverlay {
  readonly element: HTMLElement;
  private readonly dialog: HTMLElement;

  constructor() {
    const rows = new Map<string, string[]>();
    for (const b of BINDINGS) rows.set(b.help, [...(rows.get(b.help) ?? []), b.label]);
    const table = el('table', {}, [
      el('tbody', {}, [
        ...[...rows].map(([help, labels]) => row(labels.join(', '), help)),
        ...HELD_HELP.map(([keys, help]) => row(keys, help)),
      ]),
    ]);
    this.dialog = el('div', { class: 'help-dialog', attrs: { role: 'dialog', 'aria-modal': 'true', 'aria-labelledby': 'help-title' } }, [
      el('h2', { text: 'Key bindings', attrs: { id: 'help-title' } }),
      table,
      el('p', { class: 'muted', text: 'No binding fires while typing in a field; Escape leaves the field.' }),
      button('Close', 'Close (Escape)', () => this.close(), { class: 'close' }),
    ]);
    this.element = el('div', { class: 'help-overlay', testid: 'help' }, [this.dialog]);
    this.element.hidden = true;
    this.element.addEventListener('click', (e) => {
      if (e.target === this.element) this.close();
    });
  }

  get open(): boolean {
    return !this.element.hidden;
  }

  toggle(): void {
    if (this.open) this.close();
    else this.show();
  }

  show(): void {
    this.element.hidden = false;
    (this.dialog.querySelector('button.close') as HTMLElement).focus();
  }

  close(): void {
    this.element.hidden = true;
    if (this.element.contains(document.activeElement)) (document.activeElement as HTMLElement).blur();
  }
}

function row(keys: string, help: string): HTMLElement {
  return el('tr', {}, [el('th', {}, [el('kbd', { text: keys })]), el('td', { text: help })]);
}
