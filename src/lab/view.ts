// The lab page's DOM: header with the link back to the studio, the controls
// column (preset, poses M0 and M1, t slider and play, the poses' factors), and
// the two panes (elementwise and polar) with their drawings and read-outs.
// Invariants: all text goes in through textContent; the test hooks of
// design.md §3.5 sit on the elements named there; a matrix read-out's text is
// its four numbers row-major separated by single spaces (shown as a 2x2 grid).
// Cost: builds once at start; setters write text only.
import { EDGE_COLOURS } from './draw';
import { formatMatrix, formatNumber, PRESETS, type Mat2 } from './pose';

/** A 2x2 read-out: the element and its four cells (row-major). */
export interface MatrixOut {
  readonly root: HTMLElement;
  readonly cells: readonly HTMLElement[];
}

/** The read-outs of a pose and its factors R(θ)·S. */
export interface FactorOut {
  readonly angle: HTMLElement;
  readonly r: MatrixOut;
  readonly s: MatrixOut;
  readonly det: HTMLElement;
}

/** One drawing with its read-outs. */
export interface PaneOut {
  readonly canvas: HTMLCanvasElement;
  readonly matrix: MatrixOut;
  /** The current matrix's own polar factors (for the elementwise pane: what its blend amounts to). */
  readonly factors: FactorOut;
}

/** Every element the lab updates. */
export interface LabView {
  readonly preset: HTMLSelectElement;
  readonly hint: HTMLElement;
  readonly m0: HTMLInputElement;
  readonly m1: HTMLInputElement;
  readonly error: HTMLElement;
  readonly t: HTMLInputElement;
  readonly tValue: HTMLElement;
  readonly play: HTMLButtonElement;
  readonly pose0: FactorOut;
  readonly pose1: FactorOut;
  readonly linear: PaneOut;
  readonly polar: PaneOut;
}

function el<K extends keyof HTMLElementTagNameMap>(tag: K, cls = '', text = ''): HTMLElementTagNameMap[K] {
  const node = document.createElement(tag);
  if (cls) node.className = cls;
  if (text) node.textContent = text;
  return node;
}

function matrixOut(testId: string): MatrixOut {
  const root = el('span', 'mat');
  root.dataset.testid = testId;
  const cells: HTMLElement[] = [];
  for (let i = 0; i < 4; i++) {
    if (i > 0) root.append(' ');
    cells.push(root.appendChild(el('span', '', '0')));
  }
  return { root, cells };
}

/** Writes m (column-major) into a read-out, row-major. */
export function setMatrix(out: MatrixOut, m: Mat2): void {
  out.cells[0].textContent = formatNumber(m[0]);
  out.cells[1].textContent = formatNumber(m[2]);
  out.cells[2].textContent = formatNumber(m[1]);
  out.cells[3].textContent = formatNumber(m[3]);
  out.root.title = formatMatrix(m);
}

function key(text: string): HTMLElement {
  return el('span', 'key', text);
}

function factorOut(id: string, into: HTMLElement): FactorOut {
  const angle = el('span', 'num');
  angle.dataset.testid = `lab-angle-${id}`;
  const det = el('span', 'num');
  det.dataset.testid = `lab-det-${id}`;
  const r = matrixOut(`lab-r-${id}`);
  const s = matrixOut(`lab-s-${id}`);
  into.append(key('R'), r.root, key('θ'), angle, key('S'), s.root, key('det'), det);
  return { angle, r, s, det };
}

function header(): HTMLElement {
  const bar = el('header', 'bar');
  const back = el('a', 'back', '← Studio');
  back.href = './index.html';
  back.dataset.testid = 'lab-studio-link';
  bar.append(back, el('h1', '', 'Inbetween · 2D lab'));
  bar.append(el('p', 'sub', 'Blend two poses of a square: elementwise, or as rotation × stretch (Written Problem 1)'));
  return bar;
}

function poseInput(name: string, testId: string): { row: HTMLElement; input: HTMLInputElement } {
  const input = el('input');
  input.type = 'text';
  input.spellcheck = false;
  input.autocomplete = 'off';
  input.dataset.testid = testId;
  input.setAttribute('aria-label', `${name}, four numbers a b c d, row-major`);
  const row = el('label', 'pose');
  row.append(key(name), input);
  return { row, input };
}

function presetSelect(): HTMLSelectElement {
  const select = el('select');
  select.dataset.testid = 'lab-preset';
  select.setAttribute('aria-label', 'preset poses');
  for (const p of PRESETS) {
    const option = el('option', '', p.label);
    option.value = p.id;
    select.append(option);
  }
  const custom = el('option', '', 'custom (typed)');
  custom.value = 'custom';
  select.append(custom);
  return select;
}

function timeRow(): { row: HTMLElement; t: HTMLInputElement; value: HTMLElement; play: HTMLButtonElement } {
  const play = el('button', 'play', 'Play');
  play.type = 'button';
  play.dataset.testid = 'lab-play';
  play.setAttribute('aria-pressed', 'false');
  const t = el('input');
  t.type = 'range';
  t.min = '0';
  t.max = '1';
  t.step = '0.001';
  t.value = '0.5';
  t.dataset.testid = 'lab-t';
  t.setAttribute('aria-label', 't, from M0 at 0 to M1 at 1');
  const value = el('output', 'num', '0.5');
  const row = el('div', 't-row');
  row.append(key('t'), t, value, play);
  return { row, t, value, play };
}

function legend(): HTMLElement {
  const box = el('div', 'legend');
  const names = ['bottom', 'right', 'top', 'left'];
  const edges = el('div', 'edges');
  names.forEach((name, i) => {
    const sw = el('span', 'swatch');
    sw.style.background = EDGE_COLOURS[i];
    edges.append(sw, el('span', '', name));
  });
  box.append(edges);
  box.append(el('p', '', '● corner (1, 1) · dashed: M0 · dotted: M1 · faint lines: where the corners travel for t from 0 to 1'));
  return box;
}

function pane(title: string, formula: string, id: 'linear' | 'polar'): { node: HTMLElement; out: PaneOut } {
  const node = el('section', `pane pane-${id}`);
  const canvas = el('canvas');
  canvas.dataset.testid = `lab-${id}`;
  canvas.setAttribute('role', 'img');
  canvas.setAttribute('aria-label', `${title}: the square under the blended matrix`);
  const matrix = matrixOut(`lab-matrix-${id}`);
  const read = el('div', 'grid4 readout');
  read.append(key('M(t)'), matrix.root);
  read.append(el('span'), el('span'));
  const factors = factorOut(id, read);
  node.append(el('h2', '', title), el('p', 'formula', formula), canvas, read);
  return { node, out: { canvas, matrix, factors } };
}

/** Builds the page into `root` and returns the elements to update. */
export function buildLab(root: HTMLElement): LabView {
  const preset = presetSelect();
  const hint = el('p', 'hint');
  const m0 = poseInput('M0', 'lab-m0');
  const m1 = poseInput('M1', 'lab-m1');
  const error = el('p', 'error');
  error.setAttribute('role', 'alert');
  error.dataset.testid = 'lab-error';
  const time = timeRow();
  const g0 = el('div', 'grid4');
  const g1 = el('div', 'grid4');
  const f0 = factorOut('m0', g0);
  const f1 = factorOut('m1', g1);
  const controls = el('aside', 'controls');
  const presetRow = el('label', 'preset');
  presetRow.append(el('span', 'caption', 'Preset poses'), preset);
  controls.append(presetRow, hint, m0.row, m1.row);
  controls.append(el('p', 'note', 'row-major "a b c d" = [a b; c d]; columns are where x and y go'), error, time.row);
  controls.append(el('h3', '', 'M0 = R·S'), g0, el('h3', '', 'M1 = R·S'), g1, legend());
  const linear = pane('Elementwise', '(1 − t)·M0 + t·M1', 'linear');
  const polar = pane('Polar R·S', 'R(lerp θ0→θ1) · lerp(S0, S1)', 'polar');
  const main = el('main', 'lab');
  main.append(controls, linear.node, polar.node);
  root.append(header(), main);
  return {
    preset, hint, m0: m0.input, m1: m1.input, error, t: time.t, tValue: time.value, play: time.play,
    pose0: f0, pose1: f1, linear: linear.out, polar: polar.out,
  };
}
