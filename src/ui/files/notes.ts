// The fidelity notes of the last glTF / XML import or glTF export
// (`[data-testid=import-notes]`, design.md 3.7): a closable panel listing one
// note per line, object first. Hidden while there is nothing to say.
// Invariants: note text (from files) reaches the DOM only as textContent.
// Cost: O(notes) per show.
import { button, el } from '../widgets/dom';

/** One note as shown: its kind and its line of text (io/notes.ts formats it). */
export interface NoteLine {
  readonly kind: string;
  readonly text: string;
}

/** The notes panel. */
export class NotesView {
  readonly element: HTMLElement;
  private readonly title: HTMLElement;
  private readonly list: HTMLElement;

  constructor() {
    this.title = el('strong', { text: '' });
    this.list = el('ul', { class: 'notes-list' });
    const close = button('×', 'Close the notes', () => this.hide(), { attrs: { 'aria-label': 'Close the notes' } });
    this.element = el('section', { class: 'import-notes', testid: 'import-notes', attrs: { role: 'region', 'aria-label': 'Import notes' } }, [
      el('div', { class: 'notes-head' }, [this.title, close]),
      this.list,
    ]);
    this.element.hidden = true;
  }

  /** Lists `notes` under `title`; hides the panel when there are none. */
  show(title: string, notes: readonly NoteLine[]): void {
    this.title.textContent = `${title}: ${notes.length} note${notes.length === 1 ? '' : 's'}`;
    this.list.replaceChildren(...notes.map((n) => el('li', { testid: 'import-note', text: n.text, attrs: { 'data-kind': n.kind } })));
    this.element.hidden = notes.length === 0;
  }

  hide(): void {
    this.element.hidden = true;
  }
}
