// The key-binding overlay (`?`); its dialog (helptable.ts, generated from the
// binding table so it always lists what the keys really do) loads on the first
// open. Escape, `?` or a click outside closes it.
// Invariants: it is a modal dialog (role=dialog, aria-modal) while open and is
// hidden (not just transparent) while closed; `open` is true from the moment
// it is asked to show, so keys are held back while the dialog loads.
// Cost: one dynamic import and one build, on the first open.
import { el } from '../widgets/dom';

/** The help overlay widget. */
export class HelpOverlay {
  readonly element: HTMLElement;
  private dialog: HTMLElement | null = null;
  private wanted = false;

  constructor() {
    this.element = el('div', { class: 'help-overlay', testid: 'help' });
    this.element.hidden = true;
    this.element.addEventListener('click', (e) => {
      if (e.target === this.element) this.close();
    });
  }

  get open(): boolean {
    return this.wanted;
  }

  toggle(): void {
    if (this.open) this.close();
    else this.show();
  }

  show(): void {
    this.wanted = true;
    if (this.dialog) return this.reveal();
    void import('./helptable').then(({ helpDialog }) => {
      if (!this.dialog) {
        this.dialog = helpDialog(() => this.close());
        this.element.append(this.dialog);
      }
      if (this.wanted) this.reveal();
    });
  }

  close(): void {
    this.wanted = false;
    this.element.hidden = true;
    if (this.element.contains(document.activeElement)) (document.activeElement as HTMLElement).blur();
  }

  private reveal(): void {
    this.element.hidden = false;
    (this.dialog!.querySelector('button.close') as HTMLElement).focus();
  }
}
