// Tiny DOM construction helpers shared by the widgets.
// Invariant: text only ever enters the DOM through `textContent`, never as HTML,
// so names and messages read from scene files cannot inject markup.
// setText / setAttr write only a value that differs: an equal write would
// still restyle or lay out the element (a `title` even restyles it).
// Cost: one element per call; no global state.

/** Options for {@link el}: class, text, attributes and dataset entries. */
export interface ElOptions {
  class?: string;
  text?: string;
  attrs?: Record<string, string>;
  testid?: string;
}

/** Creates an element; `text` becomes its textContent, `attrs` plain attributes. */
export function el<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  options: ElOptions = {},
  children: readonly Node[] = [],
): HTMLElementTagNameMap[K] {
  const node = document.createElement(tag);
  if (options.class) node.className = options.class;
  if (options.text !== undefined) node.textContent = options.text;
  if (options.testid) node.dataset.testid = options.testid;
  for (const [name, value] of Object.entries(options.attrs ?? {})) node.setAttribute(name, value);
  for (const child of children) node.appendChild(child);
  return node;
}

/**
 * A `<button type=button>` with a label, a tooltip and a click handler. A
 * mouse click does not move the focus to it (Tab still does), so the keys keep
 * going to the page: Space after clicking Play flies instead of pausing.
 */
export function button(label: string, title: string, onClick: () => void, options: ElOptions = {}): HTMLButtonElement {
  const b = el('button', { ...options, text: label, attrs: { type: 'button', title, ...(options.attrs ?? {}) } });
  b.addEventListener('click', onClick);
  b.addEventListener('mousedown', (e) => e.preventDefault());
  return b;
}

/** Sets `aria-pressed` on a toggle button. */
export function setPressed(b: HTMLElement, pressed: boolean): void {
  b.setAttribute('aria-pressed', pressed ? 'true' : 'false');
}

/** Fills a select with options (value, label); keeps the current value when it is still offered. */
export function setOptions(select: HTMLSelectElement, options: readonly (readonly [string, string])[]): void {
  const keep = select.value;
  select.replaceChildren(...options.map(([value, label]) => el('option', { text: label, attrs: { value } })));
  if (options.some(([value]) => value === keep)) select.value = keep;
}

/** True when keyboard input is going into a text-entry control, where no binding may fire. */
export function isTypingTarget(target: EventTarget | null): boolean {
  if (!(target instanceof HTMLElement)) return false;
  if (target.isContentEditable) return true;
  const tag = target.tagName;
  return tag === 'INPUT' || tag === 'SELECT' || tag === 'TEXTAREA';
}

/** Sets an element's text when it differs. */
export function setText(e: Element, text: string): void {
  if (e.textContent !== text) e.textContent = text;
}

/** Sets an attribute when it differs (null removes it). */
export function setAttr(e: Element, name: string, value: string | null): void {
  if (value === null) e.removeAttribute(name);
  else if (e.getAttribute(name) !== value) e.setAttribute(name, value);
}
