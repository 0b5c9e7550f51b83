// The error area (`[data-testid=error]`, role=alert) and the status line
// (role=status) for transient confirmations ("saved robot.json").
// Invariants: messages are text only (validator lines keep their line breaks
// through `white-space: pre-line`); the error stays until dismissed or
// replaced; the dismiss button sits outside the alert so the alert's text is
// exactly the message.
// Cost: O(message length) per show.
import { button, el } from '../widgets/dom';

/** The error area. */
export class ErrorArea {
  readonly element: HTMLElement;
  private readonly text: HTMLElement;

  constructor() {
    this.text = el('div', { class: 'error-text', testid: 'error', attrs: { role: 'alert' } });
    this.element = el('div', { class: 'error-area' }, [
      this.text,
      button('×', 'Dismiss', () => this.clear(), { class: 'dismiss', attrs: { 'aria-label': 'Dismiss the error' } }),
    ]);
    this.element.hidden = true;
  }

  /** Shows lines of error text (replacing any earlier error). */
  show(lines: string | readonly string[]): void {
    this.text.textContent = typeof lines === 'string' ? lines : lines.join('\n');
    this.element.hidden = false;
  }

  clear(): void {
    this.text.textContent = '';
    this.element.hidden = true;
  }
}

/** A status line whose message fades after a few seconds. */
export class StatusLine {
  readonly element: HTMLElement;
  private timer: ReturnType<typeof setTimeout> | null = null;

  constructor() {
    this.element = el('div', { class: 'status', testid: 'status', attrs: { role: 'status', 'aria-live': 'polite' } });
  }

  show(message: string, ms = 4000): void {
    this.element.textContent = message;
    this.element.classList.add('shown');
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = setTimeout(() => this.element.classList.remove('shown'), ms);
  }
}
