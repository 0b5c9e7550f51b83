// The inspector's fields (loaded on the first selection; inspector.ts is the
// eager shell): the selected object's name, mesh, parent, key status and
// interpolation mode, and its local transform as translation, rotation (XYZ
// Euler degrees), stretch (the symmetric factor of the polar decomposition:
// diagonal "scale" and off-diagonal "shear") and the raw 4x4 matrix. Every
// field is editable; an edit reports a whole new local matrix.
// Invariants: the full-precision decomposition is kept, so editing one field
// changes only that component (the rounded text of the others is never read
// back); the field being typed in is never overwritten by updates; invalid
// text marks the field aria-invalid and reports nothing; names are text only.
// Cost: prime() a few ms once, at idle; setMatrix decomposes once (one polar decomposition) and rewrites 30
// input values, only when the matrix differs from the one shown.
import { composeTransform, decomposeTransform, mat3FromQuat, quatFromMat3 } from '../../../math';
import { DEFAULT_MODE, MODES, type Mode } from '../../../anim/mode';
import { warmKeying } from '../../session/warm';
import { button, el, setOptions, setText } from '../../widgets/dom';
import { eulerFromMat3, mat3FromEuler } from './euler';
import { formatNumber, parseNumber } from '../../widgets/format';
import type { InspectorCallbacks, InspectorInfo } from './types';

type Group = 't' | 'r' | 's' | 'h' | 'm';
const SHEAR = [[0, 1], [0, 2], [1, 2]] as const; // (row, col) of S's off-diagonal entries
/** prime()'s sample: a rotation about a tilted axis times a non-uniform stretch, moved. */
const SAMPLE = [0.6, 0.64, -0.48, 0, -0.8, 0.96, 0.72, 0, 0, -0.36, 1.6, 0, 1, 2, 3, 1];

/** The inspector's fields for one object at a time. */
export class InspectorFields {
  /** The fields' container (the shell shows or hides it). */
  readonly body: HTMLElement;
  private readonly title: HTMLElement;
  private readonly facts: HTMLElement;
  /** The dd of Mesh, Material and Parent, rewritten in place. */
  private readonly factValues: readonly HTMLElement[];
  /** The scene mode the select's first option names ('' before the first show). */
  private sceneMode = '';
  private readonly keyState: HTMLElement;
  private readonly modeSelect: HTMLSelectElement;
  private readonly inputs = new Map<string, HTMLInputElement>();
  private readonly shown = new Float64Array(16);
  private readonly t = new Float64Array(3);
  private readonly q = new Float64Array(4);
  private readonly s = new Float64Array(9);
  private readonly euler = new Float64Array(3);
  private readonly r3 = new Float64Array(9);
  private hasMatrix = false;
  /** Escape asked for a refill from the engine on the next setMatrix. */
  private stale = false;

  constructor(private readonly callbacks: InspectorCallbacks) {
    this.title = el('h3', { class: 'object-name' });
    this.factValues = [el('dd'), el('dd'), el('dd')];
    this.facts = el('dl', { class: 'facts' }, ['Mesh', 'Material', 'Parent'].flatMap((term, k) => [el('dt', { text: term }), this.factValues[k]]));
    this.keyState = el('p', { class: 'key-state', testid: 'key-state' });
    this.modeSelect = el('select', { attrs: { 'aria-label': 'Object interpolation' }, testid: 'object-interpolation' });
    setOptions(this.modeSelect, [['', 'scene'], ...MODES.map((m) => [m, m] as const)]); // the first names the scene's mode on show
    this.modeSelect.addEventListener('change', () => {
      const v = this.modeSelect.value;
      this.callbacks.onMode(v === '' ? null : (v as Mode));
    });
    const keyButtons = el('div', { class: 'row-buttons' }, [
      button('Key (n)', 'Key the current pose at this frame', () => this.callbacks.onKey()),
      button('Remove key (m)', 'Remove the key at this frame', () => this.callbacks.onUnkey()),
    ]);
    this.body = el('div', { class: 'inspector-body' }, [
      this.title, this.facts, this.keyState, keyButtons,
      el('label', { class: 'field-row' }, [el('span', { text: 'Interpolation' }), this.modeSelect]),
      this.vectorFieldset('Translation', 't', ['x', 'y', 'z']),
      this.vectorFieldset('Rotation (XYZ °)', 'r', ['x', 'y', 'z']),
      this.vectorFieldset('Scale (stretch diagonal)', 's', ['x', 'y', 'z']),
      this.vectorFieldset('Shear (stretch off-diagonal)', 'h', ['xy', 'xz', 'yz']),
      this.matrixFieldset(),
    ]);
    this.body.addEventListener('change', (e) => this.onField(e.target as HTMLInputElement));
    this.body.addEventListener('keydown', (e) => this.onFieldKey(e));
  }

  /** Shows an object's facts (its matrix follows with setMatrix). */
  show(info: InspectorInfo): void {
    this.hasMatrix = false;
    // Rewrite only what differs: a selection change then restyles a few text nodes, not the panel.
    setText(this.title, info.name);
    setText(this.factValues[0], info.mesh);
    setText(this.factValues[1], info.material);
    setText(this.factValues[2], info.parent);
    if (this.sceneMode !== info.sceneMode) {
      this.sceneMode = info.sceneMode;
      this.modeSelect.options[0].text = `scene (${info.sceneMode})`;
    }
    const mode = info.mode ?? '';
    if (this.modeSelect.value !== mode) this.modeSelect.value = mode;
  }

  /**
   * Runs show, setKeyState and setMatrix once on a sample (a turned, stretched
   * matrix) and blanks the fields again, then the keying path of the Key
   * button and `n` on a throwaway session (session/warm.ts): called once, at
   * idle, as the fields arrive, so the first selection and the first key run
   * code that is already compiled (a big scene's keys were packed on the
   * parse worker, never on the page).
   */
  prime(): void {
    warmKeying(DEFAULT_MODE);
    this.show({ name: '', mesh: '', material: '', parent: '', mode: null, sceneMode: MODES[0] });
    this.setKeyState(0, true, 1, false);
    this.setMatrix(SAMPLE);
    this.hasMatrix = false;
    for (const input of this.inputs.values()) input.value = '';
    setText(this.keyState, '');
  }

  /** Shows whether the current frame holds a key, how many there are, and whether the pose is unkeyed. */
  setKeyState(frame: number, keyed: boolean, keyCount: number, posed: boolean): void {
    const where = keyed ? `key at frame ${frame}` : `frame ${frame}: between keys`;
    const text = `${where} · ${keyCount} key${keyCount === 1 ? '' : 's'}${posed ? ' · unkeyed pose (n keys it)' : ''}`;
    setText(this.keyState, text);
  }

  /** Shows a local matrix (skips the work when it is the one already shown). */
  setMatrix(m: ArrayLike<number>): void {
    if (this.hasMatrix && !this.stale && sameMatrix(this.shown, m)) return;
    this.stale = false;
    for (let i = 0; i < 16; i++) this.shown[i] = m[i];
    this.hasMatrix = true;
    decomposeTransform(this.t, this.q, this.s, this.shown);
    mat3FromQuat(this.r3, this.q);
    eulerFromMat3(this.euler, this.r3);
    this.fill();
  }

  private fill(): void {
    for (let i = 0; i < 3; i++) {
      this.put(`t${i}`, this.t[i]);
      this.put(`r${i}`, this.euler[i]);
      this.put(`s${i}`, this.s[i * 4]);
      this.put(`h${i}`, this.s[SHEAR[i][1] * 3 + SHEAR[i][0]]);
    }
    for (let i = 0; i < 16; i++) this.put(`m${i}`, this.shown[i]);
  }

  /** Writes a field only when its text changes (playback refills every frame; an unchanged write would still dirty the layout). */
  private put(id: string, v: number): void {
    const input = this.inputs.get(id)!;
    if (document.activeElement === input) return;
    const text = formatNumber(v, id[0] === 'r' ? 3 : 4);
    if (input.value !== text) input.value = text;
    if (input.hasAttribute('aria-invalid')) input.removeAttribute('aria-invalid');
  }

  private onField(input: HTMLInputElement): void {
    const id = input.dataset.field;
    if (!id || !this.hasMatrix) return;
    const v = parseNumber(input.value);
    if (v === null) {
      input.setAttribute('aria-invalid', 'true');
      return;
    }
    input.removeAttribute('aria-invalid');
    const out = this.edited(id[0] as Group, Number(id.slice(1)), v);
    if (!sameMatrix(out, this.shown)) this.callbacks.onMatrix(out);
  }

  /** The matrix with one component replaced, recomposed from the precise parts. */
  private edited(group: Group, k: number, v: number): Float64Array {
    const out = Float64Array.from(this.shown);
    if (group === 'm') {
      out[k] = v;
      return out;
    }
    const t = Float64Array.from(this.t), q = Float64Array.from(this.q), s = Float64Array.from(this.s);
    if (group === 't') t[k] = v;
    if (group === 's') s[k * 4] = v;
    if (group === 'h') {
      const [r, c] = SHEAR[k];
      s[c * 3 + r] = v;
      s[r * 3 + c] = v;
    }
    if (group === 'r') {
      const e = Float64Array.from(this.euler);
      e[k] = v;
      quatFromMat3(q, mat3FromEuler(new Float64Array(9), e));
    }
    return composeTransform(out, t, q, s) as Float64Array;
  }

  private onFieldKey(e: KeyboardEvent): void {
    const input = e.target as HTMLInputElement;
    if (input.tagName !== 'INPUT') return;
    if (e.key === 'Enter') input.select(); // the browser commits (fires change) on Enter
    else if (e.key === 'Escape') {
      // drop the typing at once, and refill from the engine on the next frame
      // even when its matrix equals the cached one (which may predate an edit)
      input.blur();
      this.fill();
      this.stale = true;
    }
  }

  private vectorFieldset(legend: string, group: Group, labels: readonly string[]): HTMLElement {
    const cells = labels.map((label, i) => this.field(`${group}${i}`, `${legend} ${label}`, label));
    return el('fieldset', { class: `vector group-${group}` }, [el('legend', { text: legend }), ...cells]);
  }

  private matrixFieldset(): HTMLElement {
    const grid = el('div', { class: 'matrix-grid' });
    for (let row = 0; row < 4; row++) {
      for (let col = 0; col < 4; col++) {
        const input = this.input(`m${col * 4 + row}`, `matrix row ${row + 1} column ${col + 1}`);
        if (row === 3) input.disabled = true; // the affine bottom row is fixed
        grid.appendChild(input);
      }
    }
    return el('fieldset', { class: 'matrix' }, [el('legend', { text: 'Local matrix (rows)' }), grid]);
  }

  private field(id: string, ariaLabel: string, label: string): HTMLElement {
    return el('label', { class: 'cell' }, [el('span', { text: label }), this.input(id, ariaLabel)]);
  }

  private input(id: string, ariaLabel: string): HTMLInputElement {
    const input = el('input', { attrs: { type: 'text', inputmode: 'decimal', spellcheck: 'false', 'aria-label': ariaLabel, 'data-field': id } });
    this.inputs.set(id, input);
    return input;
  }
}

function sameMatrix(a: ArrayLike<number>, b: ArrayLike<number>): boolean {
  for (let i = 0; i < 16; i++) if (a[i] !== b[i]) return false;
  return true;
}
