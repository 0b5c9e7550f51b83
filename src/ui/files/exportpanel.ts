// The export controls (design.md 3.8): a toolbar group with the size and
// format choices and the Video, PNG and Frames buttons, and a progress panel
// over the viewport with a progress bar, "done / total frames" and Cancel.
// Invariants: `[data-testid=export-progress]` is role=progressbar with
// aria-valuenow 0..100; the buttons are disabled while a job runs; the
// progress panel is shown only while one runs; file names reach the DOM as text.
// Cost: setters write the DOM only when a value changed.
import { button, el, setOptions } from '../widgets/dom';
import { EXPORT_SIZES, isSizeChoice, progressPercent, progressText, type ExportFormat, type ExportSizeChoice } from './exportchoices';

/** What the export controls report. */
export interface ExportPanelCallbacks {
  onVideo(): void;
  onPng(): void;
  onFrames(): void;
  onCancel(): void;
}

const SIZE_LABELS: Record<ExportSizeChoice, string> = { viewport: 'Viewport', '1280x720': '1280×720', '1920x1080': '1920×1080' };

/** The toolbar group and the progress panel. */
export class ExportPanel {
  /** The toolbar group (size, format, Video, PNG, Frames). */
  readonly controls: HTMLElement;
  /** The progress panel (placed over the viewport). */
  readonly progress: HTMLElement;
  private readonly size: HTMLSelectElement;
  private readonly format: HTMLSelectElement;
  private readonly buttons: HTMLButtonElement[];
  private readonly bar: HTMLElement;
  private readonly fill: HTMLElement;
  private readonly title: HTMLElement;
  private readonly count: HTMLElement;
  private readonly cancel: HTMLButtonElement;

  constructor(callbacks: ExportPanelCallbacks) {
    this.size = el('select', { testid: 'export-size', attrs: { 'aria-label': 'Export size', title: 'Size of exported pictures and video' } });
    setOptions(this.size, EXPORT_SIZES.map((s) => [s, SIZE_LABELS[s]] as const));
    this.format = el('select', { testid: 'export-format', attrs: { 'aria-label': 'Video format', title: 'Video file format' } });
    this.setFormats(['webm']);
    this.buttons = [
      button('Video', 'Export the play range (else the timeline) as a video file', callbacks.onVideo, { testid: 'export-video' }),
      button('PNG', 'Export the current frame as a PNG picture', callbacks.onPng, { testid: 'export-png' }),
      button('Frames', 'Export every frame as PNG pictures in a zip file', callbacks.onFrames, { testid: 'export-frames' }),
    ];
    for (const select of [this.size, this.format]) select.addEventListener('change', () => select.blur());
    this.controls = el('div', { class: 'group export', attrs: { role: 'group', 'aria-label': 'Export' } }, [
      el('span', { class: 'muted', text: 'Export' }), this.size, this.format, ...this.buttons,
    ]);
    this.fill = el('div', { class: 'export-fill' });
    this.bar = el('div', {
      class: 'export-bar', testid: 'export-progress',
      attrs: { role: 'progressbar', 'aria-valuemin': '0', 'aria-valuemax': '100', 'aria-valuenow': '0', 'aria-label': 'Export progress' },
    }, [this.fill]);
    this.title = el('div', { class: 'export-title' });
    this.count = el('div', { class: 'export-count muted' });
    this.cancel = button('Cancel', 'Stop the export (nothing is saved)', callbacks.onCancel, { testid: 'export-cancel' });
    this.progress = el('div', { class: 'export-progress', attrs: { role: 'status', 'aria-label': 'Export' } }, [
      this.title, this.bar, el('div', { class: 'export-row' }, [this.count, this.cancel]),
    ]);
    this.progress.hidden = true;
  }

  /** The chosen size. */
  get sizeChoice(): ExportSizeChoice {
    return isSizeChoice(this.size.value) ? this.size.value : 'viewport';
  }

  /** The chosen video format. */
  get formatChoice(): ExportFormat {
    return this.format.value === 'mp4' ? 'mp4' : 'webm';
  }

  /** Offers these formats (WebM always first). */
  setFormats(formats: readonly ExportFormat[]): void {
    const labels: Record<ExportFormat, string> = { webm: 'WebM', mp4: 'MP4' };
    setOptions(this.format, formats.map((f) => [f, labels[f]] as const));
  }

  /** Shows the progress panel for a job called `title` of `total` frames, buttons disabled. */
  begin(title: string, total: number): void {
    this.title.textContent = title;
    for (const b of this.buttons) b.disabled = true;
    this.cancel.disabled = false;
    this.setProgress(0, total);
    this.progress.hidden = false;
  }

  /** Updates the bar and the count. */
  setProgress(done: number, total: number): void {
    const percent = String(progressPercent(done, total));
    if (this.bar.getAttribute('aria-valuenow') !== percent) {
      this.bar.setAttribute('aria-valuenow', percent);
      this.fill.style.width = `${percent}%`;
    }
    this.count.textContent = progressText(done, total);
  }

  /** Marks the job as stopping (Cancel pressed). */
  stopping(): void {
    this.cancel.disabled = true;
    this.count.textContent = 'Cancelling…';
  }

  /** Hides the panel and enables the buttons again. */
  end(): void {
    this.progress.hidden = true;
    for (const b of this.buttons) b.disabled = false;
  }
}
