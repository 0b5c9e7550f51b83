// The dope sheet's header controls (design.md 3.9): the play range
// (`range-start`, `range-end`), the loop mode (`loop-mode`), the speed
// (`speed`), the time scale of the selection (`dopesheet-scale`) and an ease
// preset for the selected keys (`dopesheet-ease`, design.md 3.10). Each
// reports a whole new value through a callback; nothing here edits a scene.
// Invariants: a value is applied on Enter or change; a value that is out of
// range marks its input aria-invalid and reports the problem instead; the
// inputs show the scene's values whenever they are not being typed in.
// Cost: O(1) per event.
import { el, setOptions } from '../../widgets/dom';
import { LOOP_MODES, type LoopMode, type PlaybackFields } from '../../session/playfields';
import { SPEED_LIMITS } from '../../session/playcheck';

/** The ease presets the dope sheet offers (design.md 3.6 / 3.10). */
export const EASE_PRESETS = ['linear', 'ease', 'ease-in', 'ease-out', 'ease-in-out', 'hold'] as const;
export type EasePreset = (typeof EASE_PRESETS)[number];

/** What the controls report. */
export interface PlayBarCallbacks {
  /** A new play range (null: the whole timeline). */
  onRange(range: readonly [number, number] | null): void;
  onLoop(loop: LoopMode): void;
  onSpeed(speed: number): void;
  /** Scale the selected keys by this factor about the current frame. */
  onScale(factor: number): void;
  /** Give the selected keys this ease. */
  onEase(ease: EasePreset): void;
  /** A typed value was refused (the message says why). */
  onProblem(message: string): void;
}

/** The header controls. */
export class PlayBar {
  readonly element: HTMLElement;
  private readonly from: HTMLInputElement;
  private readonly to: HTMLInputElement;
  private readonly loop: HTMLSelectElement;
  private readonly speed: HTMLInputElement;
  private readonly scale: HTMLInputElement;
  private readonly ease: HTMLSelectElement;
  private fields: PlaybackFields = { start: 0, end: 1, loop: 'loop', speed: 1, playRange: null };

  constructor(private readonly callbacks: PlayBarCallbacks) {
    const number = (testid: string, label: string, step: string) =>
      el('input', { testid, attrs: { type: 'number', step, 'aria-label': label, title: label } });
    this.from = number('range-start', 'Play range start', '1');
    this.to = number('range-end', 'Play range end', '1');
    this.loop = el('select', { testid: 'loop-mode', attrs: { 'aria-label': 'Loop mode', title: 'At the end of the range' } });
    setOptions(this.loop, LOOP_MODES.map((m) => [m, m] as const));
    this.speed = number('speed', `Playback speed (${SPEED_LIMITS[0]}x to ${SPEED_LIMITS[1]}x; negative plays backwards)`, '0.25');
    this.scale = number('dopesheet-scale', 'Scale the selected keys in time about the current frame (Enter)', '0.1');
    this.scale.value = '1';
    this.ease = el('select', { testid: 'dopesheet-ease', attrs: { 'aria-label': 'Ease of the selected keys', title: 'Ease of the segment leaving each selected key' } });
    setOptions(this.ease, [['', 'set…'], ...EASE_PRESETS.map((e) => [e, e] as const)]);
    this.ease.addEventListener('change', () => {
      const v = this.ease.value as EasePreset | '';
      this.ease.value = '';
      this.ease.blur(); // the keys (Ctrl+Z, Delete, ...) go back to the page
      if (v) callbacks.onEase(v);
    });
    for (const input of [this.from, this.to]) input.addEventListener('change', () => this.takeRange());
    this.loop.addEventListener('change', () => callbacks.onLoop(this.loop.value as LoopMode));
    this.speed.addEventListener('change', () => this.takeSpeed());
    this.scale.addEventListener('keydown', (e) => {
      if (e.key === 'Enter') this.takeScale();
    });
    const label = (text: string, ...nodes: HTMLElement[]) => el('label', { class: 'ds-field' }, [el('span', { text }), ...nodes]);
    this.element = el('div', { class: 'ds-controls', attrs: { role: 'group', 'aria-label': 'Playback and timing' } }, [
      label('Range', this.from, el('span', { text: '–' }), this.to),
      label('Loop', this.loop),
      label('Speed', this.speed, el('span', { text: 'x' })),
      label('Scale', this.scale),
      label('Ease', this.ease),
    ]);
  }

  /** Shows the scene's playback fields (inputs being typed in are left alone). */
  show(fields: PlaybackFields): void {
    this.fields = fields;
    const [from, to] = fields.playRange ?? [fields.start, fields.end];
    for (const [input, v] of [[this.from, from], [this.to, to]] as const) {
      input.min = String(fields.start);
      input.max = String(fields.end);
      if (document.activeElement !== input) {
        input.value = String(v);
        input.removeAttribute('aria-invalid');
      }
    }
    if (this.loop.value !== fields.loop) this.loop.value = fields.loop;
    if (document.activeElement !== this.speed) {
      this.speed.value = String(fields.speed);
      this.speed.removeAttribute('aria-invalid');
    }
  }

  private takeRange(): void {
    const { start, end } = this.fields;
    const from = Number(this.from.value), to = Number(this.to.value);
    const ok = Number.isInteger(from) && Number.isInteger(to) && start <= from && from < to && to <= end;
    for (const input of [this.from, this.to]) invalid(input, !ok);
    if (!ok) {
      this.callbacks.onProblem(`The play range must be whole frames with ${start} <= start < end <= ${end}.`);
      return;
    }
    this.callbacks.onRange(from === start && to === end ? null : [from, to]);
  }

  private takeSpeed(): void {
    const v = Number(this.speed.value);
    const ok = Number.isFinite(v) && Math.abs(v) >= SPEED_LIMITS[0] && Math.abs(v) <= SPEED_LIMITS[1];
    invalid(this.speed, !ok);
    if (ok) this.callbacks.onSpeed(v);
    else this.callbacks.onProblem(`The speed is ${SPEED_LIMITS[0]}x to ${SPEED_LIMITS[1]}x, negative to play backwards.`);
  }

  private takeScale(): void {
    const v = Number(this.scale.value);
    const ok = Number.isFinite(v) && v !== 0;
    invalid(this.scale, !ok);
    if (ok) this.callbacks.onScale(v);
    else this.callbacks.onProblem('The time scale is a non-zero number (negative mirrors the keys about the current frame).');
  }
}

function invalid(input: HTMLInputElement, bad: boolean): void {
  if (bad) input.setAttribute('aria-invalid', 'true');
  else input.removeAttribute('aria-invalid');
}
