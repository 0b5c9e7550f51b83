// The graph editor's ease controls: the preset select `[data-testid=ease-preset]`
// (design.md 3.10), the four bezier numbers (x1, y1, x2, y2; applied on Enter
// or change), what they apply to, and a message line for typed numbers that
// are not a curve. Choosing `custom` applies the four numbers shown.
// Invariants: a bad number never reaches the scene: the field is marked
// aria-invalid and the message names it and the allowed range; show() does
// not overwrite a field being typed in; the select blurs after a pointer
// choice, so the keys work again at once.
// Cost: O(1) per call.
import type { Ease } from '../../../anim';
import { el, setOptions } from '../../widgets/dom';
import { CURVE_FIELDS, PRESET_CHOICES, curveTexts, parseCurve, presetChoice, type PresetChoice } from './curve';

/** The controls and what they report. */
export class EaseControls {
  readonly element: HTMLElement;
  private readonly select: HTMLSelectElement;
  private readonly inputs: HTMLInputElement[];
  private readonly target: HTMLElement;
  private readonly message: HTMLElement;

  /** @param apply sets the ease of the keys the controls apply to */
  constructor(private readonly apply: (ease: Ease) => void) {
    this.select = el('select', { testid: 'ease-preset', attrs: { 'aria-label': 'Ease of the selected keys', title: 'Ease of the segment leaving the key' } });
    setOptions(this.select, PRESET_CHOICES.map((c) => [c, c] as const));
    let pointer = false;
    this.select.addEventListener('pointerdown', () => (pointer = true));
    this.select.addEventListener('keydown', () => (pointer = false));
    this.select.addEventListener('change', () => {
      if (pointer) this.select.blur();
      pointer = false;
      this.choose(this.select.value as PresetChoice);
    });
    this.inputs = CURVE_FIELDS.map((name) => {
      const input = el('input', { testid: `ease-${name}`, attrs: { type: 'text', inputmode: 'decimal', size: '4', 'aria-label': `Ease ${name}`, title: name.startsWith('x') ? `${name}: 0 to 1` : `${name}: -1 to 2` } });
      input.addEventListener('change', () => this.typed());
      input.addEventListener('keydown', (e) => {
        if (e.key === 'Enter') this.typed();
      });
      return input;
    });
    this.target = el('span', { class: 'graph-target', testid: 'ease-target' });
    this.message = el('span', { class: 'graph-message', testid: 'ease-message', attrs: { role: 'status' } });
    this.element = el('div', { class: 'graph-ease', attrs: { role: 'group', 'aria-label': 'Ease' } }, [
      el('span', { class: 'muted', text: 'Ease' }), this.select,
      ...this.inputs.flatMap((input, i) => [el('span', { class: 'graph-field', text: CURVE_FIELDS[i] }), input]),
      this.target, this.message,
    ]);
  }

  /** Shows the ease of the key the controls apply to (null: nothing to apply to) and what they apply to. */
  show(ease: Ease | null, target: string): void {
    this.target.textContent = target;
    this.target.title = target && `The ease (the timing of the segment after a key) applies to ${target.slice(2)}`;
    this.select.disabled = ease === null;
    for (const input of this.inputs) input.disabled = ease === null;
    if (ease === null) return;
    if (document.activeElement !== this.select) this.select.value = presetChoice(ease);
    const texts = curveTexts(ease);
    this.inputs.forEach((input, i) => {
      if (document.activeElement !== input && input.getAttribute('aria-invalid') !== 'true') input.value = texts[i];
    });
  }

  private choose(choice: PresetChoice): void {
    if (choice !== 'custom') {
      this.clearProblem();
      this.apply(choice);
    } else this.typed();
  }

  private typed(): void {
    const parsed = parseCurve(this.inputs.map((i) => i.value));
    this.clearProblem();
    if (!parsed.ok) {
      this.inputs[parsed.field].setAttribute('aria-invalid', 'true');
      this.message.textContent = parsed.message;
      return;
    }
    this.apply(parsed.curve);
  }

  private clearProblem(): void {
    for (const input of this.inputs) input.removeAttribute('aria-invalid');
    this.message.textContent = '';
  }
}
