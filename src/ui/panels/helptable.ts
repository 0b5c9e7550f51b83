// The help overlay's dialog (loaded on the first `?`): the key table generated
// from the binding table, plus what held keys and the pointer do.
// Invariants: every binding appears once per help text with all its keys.
// Cost: built once.
import { button, el } from '../widgets/dom';
import { BINDINGS } from '../input/keys';

/** Rows the help overlay adds for held keys and the mouse (not in the action table). */
export const HELD_HELP: readonly (readonly [string, string])[] = [
  ['w a s d', 'fly forward / left / back / right'],
  ['Space / Shift', 'fly up / down'],
  ['q / e', 'roll'],
  ['arrows', 'turn (pitch / yaw)'],
  ['drag', 'orbit the camera (or drag a manipulator handle)'],
  ['wheel', 'zoom'],
  ['right-click, Ctrl+click', 'pick the object under the pointer'],
  ['Ctrl+C / Ctrl+V', 'dope sheet: copy keys / paste at this frame'],
  ['dope sheet: click, Shift, box; drag, Ctrl+drag', 'select keys; move / scale them'],
];

/** Builds the dialog; `close` is the Close button's action. */
export function helpDialog(close: () => void): HTMLElement {
  const rows = new Map<string, string[]>();
  for (const b of BINDINGS) rows.set(b.help, [...(rows.get(b.help) ?? []), b.label]);
  const table = el('table', {}, [
    el('tbody', {}, [
      ...[...rows].map(([help, labels]) => row(labels.join(', '), help)),
      ...HELD_HELP.map(([keys, help]) => row(keys, help)),
    ]),
  ]);
  return el('div', { class: 'help-dialog', attrs: { role: 'dialog', 'aria-modal': 'true', 'aria-labelledby': 'help-title' } }, [
    el('h2', { text: 'Key bindings', attrs: { id: 'help-title' } }),
    table,
    el('p', { class: 'muted', text: 'No binding fires while typing in a field; Escape leaves the field.' }),
    button('Close', 'Close (Escape)', close, { class: 'close' }),
  ]);
}

function row(keys: string, help: string): HTMLElement {
  return el('tr', {}, [el('th', {}, [el('kbd', { text: keys })]), el('td', { text: help })]);
}
