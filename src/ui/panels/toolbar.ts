// The studio's top toolbar: file (open, save, examples), undo / redo, the
// scene interpolation mode, playback (play / pause, current frame, fps), a
// slot for view toggles (ghosts, motion path, compare: issue 5), the lab link
// and help. Buttons report the same Actions the keys do, so a button and its
// key can never behave differently.
// Invariants: `[data-testid=current-frame]` is a plain element whose text is
// the current integer frame; the play button's aria-pressed mirrors playback;
// selects blur after a pointer-made choice so the keys work again at once.
// Cost: setters write only when the value changed.
import { MODES, type Mode } from '../../anim/mode';
import { button, el, setAttr, setOptions, setPressed, setText } from '../widgets/dom';
import type { Action } from '../input/keys';

/** An example scene the menu offers (files/loader.ts lists them). */
export interface ExampleEntry {
  readonly label: string;
  readonly url: string;
}

/** What the toolbar reports. */
export interface ToolbarCallbacks {
  onAction(action: Action): void;
  /** The chosen files (a scene, or a .gltf / .xml with its .bin, images or OBJ files). */
  onFiles(files: File[]): void;
  onExample(url: string): void;
  onMode(mode: Mode): void;
  onFps(fps: number): void;
}

/** The toolbar widget. */
export class Toolbar {
  readonly element: HTMLElement;
  /** Hidden file input `[data-testid=open-file]`; the Open button and F3 click it. */
  readonly fileInput: HTMLInputElement;
  /** Where view toggles (issue 5: ghosts, motion path, compare) are appended. */
  readonly viewSlot: HTMLElement;
  /** After the file buttons: the autosave indicator, export buttons. */
  readonly fileSlot: HTMLElement;
  private readonly examples: HTMLSelectElement;
  private readonly mode: HTMLSelectElement;
  private readonly play: HTMLButtonElement;
  private readonly frame: HTMLElement;
  private readonly end: HTMLElement;
  private readonly fps: HTMLInputElement;
  private readonly undo: HTMLButtonElement;
  private readonly redo: HTMLButtonElement;

  constructor(private readonly callbacks: ToolbarCallbacks) {
    const act = (a: Action) => () => callbacks.onAction(a);
    this.fileInput = el('input', { testid: 'open-file', class: 'visually-hidden', attrs: { type: 'file', accept: '.json,application/json,.gltf,.glb,.bin,.xml,.obj,image/*', multiple: '', tabindex: '-1', 'aria-label': 'Open a scene file' } });
    this.fileInput.addEventListener('change', () => this.takeFile());
    this.examples = el('select', { testid: 'examples', attrs: { 'aria-label': 'Example scenes', title: 'Open an example scene' } });
    this.examples.addEventListener('change', () => this.takeExample());
    this.mode = el('select', { testid: 'interpolation', attrs: { 'aria-label': 'Interpolation mode', title: 'Scene interpolation mode' } });
    setOptions(this.mode, MODES.map((m) => [m, m] as const));
    this.mode.addEventListener('change', () => callbacks.onMode(this.mode.value as Mode));
    this.undo = button('↶', 'Undo (Ctrl+Z)', act('undo'), { testid: 'undo', attrs: { 'aria-label': 'Undo' } });
    this.redo = button('↷', 'Redo (Ctrl+Shift+Z)', act('redo'), { testid: 'redo', attrs: { 'aria-label': 'Redo' } });
    this.play = button('▶ Play', 'Play / pause (\\)', act('play'), { testid: 'play', class: 'play' });
    setPressed(this.play, false);
    this.frame = el('span', { class: 'frame-number', testid: 'current-frame', text: '0' });
    this.end = el('span', { class: 'frame-end', text: '/ 0' });
    this.fps = el('input', { testid: 'fps', attrs: { type: 'number', min: '1', max: '240', step: '1', 'aria-label': 'Frames per second', title: 'Frames per second' } });
    this.fps.addEventListener('change', () => this.takeFps());
    this.viewSlot = el('div', { class: 'group views', attrs: { 'data-slot': 'views', role: 'group', 'aria-label': 'Views' } });
    this.fileSlot = el('span', { class: 'file-slot', attrs: { 'data-slot': 'file' } });
    for (const select of [this.examples, this.mode]) blurAfterPointerChoice(select);
    this.element = el('header', { class: 'toolbar', attrs: { role: 'toolbar', 'aria-label': 'Studio' } }, [
      el('div', { class: 'group brand' }, [el('strong', { text: 'Inbetween' })]),
      el('div', { class: 'group', attrs: { role: 'group', 'aria-label': 'File' } }, [
        button('Open', 'Open a scene file (F3, Ctrl+O)', act('open'), { testid: 'open' }),
        this.fileInput,
        button('Save', 'Save the scene file (F4, Ctrl+S)', act('save'), { testid: 'save' }),
        this.examples,
        this.fileSlot,
      ]),
      el('div', { class: 'group', attrs: { role: 'group', 'aria-label': 'Edit' } }, [this.undo, this.redo]),
      el('div', { class: 'group', attrs: { role: 'group', 'aria-label': 'Playback' } }, [
        button('|◀', 'First frame (Home)', act('first-frame'), { attrs: { 'aria-label': 'First frame' } }),
        button('◀', 'Previous frame ([)', act('prev-frame'), { attrs: { 'aria-label': 'Previous frame' } }),
        this.play,
        button('▶', 'Next frame (])', act('next-frame'), { attrs: { 'aria-label': 'Next frame' } }),
        button('▶|', 'Last frame (End)', act('last-frame'), { attrs: { 'aria-label': 'Last frame' } }),
        el('span', { class: 'frame', attrs: { title: 'Current frame' } }, [this.frame, this.end]),
        el('label', { class: 'fps' }, [this.fps, el('span', { text: 'fps' })]),
      ]),
      el('label', { class: 'group mode' }, [el('span', { class: 'muted mode-label', text: 'Mode' }), this.mode]),
      this.viewSlot,
      el('div', { class: 'group end' }, [
        el('a', { text: '2D lab', attrs: { href: './lab.html', title: 'The 2D interpolation lab', target: '_blank', rel: 'noopener' } }),
        button('?', 'Key bindings (?)', act('help'), { testid: 'help-button', attrs: { 'aria-label': 'Key bindings' } }),
      ]),
    ]);
  }

  /** Opens the file chooser (the Open button, F3, Ctrl+O). */
  chooseFile(): void {
    this.fileInput.value = '';
    this.fileInput.click();
  }

  setExamples(examples: readonly ExampleEntry[]): void {
    setOptions(this.examples, [['', 'Examples…'], ...examples.map((e) => [e.url, e.label] as const)]);
    this.examples.value = '';
  }

  setMode(mode: Mode): void {
    if (this.mode.value !== mode) this.mode.value = mode;
  }

  setPlaying(playing: boolean): void {
    setPressed(this.play, playing);
    const text = playing ? '❚❚ Pause' : '▶ Play';
    setText(this.play, text);
  }

  setFrame(frame: number): void {
    setText(this.frame, String(frame));
  }

  setRange(end: number): void {
    setText(this.end, `/ ${end}`);
  }

  setFps(fps: number): void {
    if (document.activeElement !== this.fps) this.fps.value = String(fps);
  }

  setHistory(canUndo: boolean, canRedo: boolean, undoLabel: string | null, redoLabel: string | null): void {
    // Only what changed: writing `disabled` or `title` restyles the button even when the value is the same.
    setAttr(this.undo, 'disabled', canUndo ? null : '');
    setAttr(this.redo, 'disabled', canRedo ? null : '');
    setAttr(this.undo, 'title', undoLabel ? `Undo ${undoLabel} (Ctrl+Z)` : 'Undo (Ctrl+Z)');
    setAttr(this.redo, 'title', redoLabel ? `Redo ${redoLabel} (Ctrl+Shift+Z)` : 'Redo (Ctrl+Shift+Z)');
  }

  private takeFile(): void {
    const files = Array.from(this.fileInput.files ?? []);
    if (files.length > 0) this.callbacks.onFiles(files);
  }

  private takeExample(): void {
    const url = this.examples.value;
    this.examples.value = '';
    if (url) this.callbacks.onExample(url);
  }

  private takeFps(): void {
    const fps = Number(this.fps.value);
    if (Number.isFinite(fps) && fps >= 1 && fps <= 240) {
      this.fps.removeAttribute('aria-invalid');
      this.callbacks.onFps(Math.round(fps));
    } else this.fps.setAttribute('aria-invalid', 'true');
  }
}

/** After a choice made with the pointer, hand the focus back so the key bindings work. */
function blurAfterPointerChoice(select: HTMLSelectElement): void {
  let pointer = false;
  select.addEventListener('pointerdown', () => (pointer = true));
  select.addEventListener('keydown', () => (pointer = false));
  select.addEventListener('change', () => {
    if (pointer) select.blur();
    pointer = false;
  });
}
