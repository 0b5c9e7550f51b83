// The export controller (design.md 3.8): the export controls, one job at a
// time (video, the current frame as PNG, every frame as PNGs in a zip),
// Cancel, and what the user is told at the end. The jobs themselves
// (exportjobs.ts) load on first use, with mediabunny or fflate behind them.
// Invariants: a cancelled or failed job downloads nothing and leaves the
// session untouched (jobs draw a copy of the scene, see ExportFrames);
// opening another scene cancels a running job; the buttons are disabled
// while a job runs; MP4 is offered only where H.264 can be encoded.
// Cost: nothing until a button is pressed, except one isConfigSupported
// probe after start (the MP4 offer; its small module loads on demand too).
import type { Scene } from '../../scene';
import type { SessionStore } from '../session/store';
import { ExportPanel } from './exportpanel';

/** Draws frames of a fixed copy of a scene offscreen (ui/viewport/exportview.ts's ExportView). */
export interface ExportFrames {
  /** Copies the scene and fixes the current view's camera at width / height. */
  begin(scene: Scene, width: number, height: number): void;
  /** RGBA pixels of `frame`, top row first, written into `out` when given. */
  render(frame: number, out?: Uint8Array): Uint8Array;
  end(): void;
}

/** What the controller needs from the studio. */
export interface ExportHost {
  readonly store: SessionStore;
  readonly frames: ExportFrames;
  /** The viewport's drawing-buffer size in device pixels. */
  viewportSize(): { width: number; height: number };
  error(lines: string[]): void;
  status(message: string): void;
}

/** A running job's cancel flag and the message to show when it stops. */
export interface Job {
  cancelled: boolean;
  reason: string;
}

/** What a job may use. */
export interface JobContext {
  readonly host: ExportHost;
  readonly panel: ExportPanel;
  readonly job: Job;
}

/** The kinds of job, one per button. */
export type JobKind = 'video' | 'png' | 'frames';

/** The export controls and the jobs behind them. */
export class ExportController {
  readonly panel: ExportPanel;
  private job: Job | null = null;

  constructor(private readonly host: ExportHost) {
    this.panel = new ExportPanel({
      onVideo: () => this.run('video'),
      onPng: () => this.run('png'),
      onFrames: () => this.run('frames'),
      onCancel: () => this.cancel('Export cancelled; nothing was saved.'),
    });
    host.store.changed.subscribe((c) => {
      if (c.kind === 'load') this.cancel('Export cancelled: another scene was opened.');
    });
    void this.offerFormats();
  }

  /** True while a job runs. */
  get busy(): boolean {
    return this.job !== null;
  }

  /** Stops the running job, if any, before its next frame; it downloads nothing. */
  cancel(reason: string): void {
    if (!this.job || this.job.cancelled) return;
    this.job.cancelled = true;
    this.job.reason = reason;
    this.panel.stopping();
  }

  /** Lists MP4 where this browser can encode H.264 (probed at 1280x720, 24 fps; the export's own size is checked again). */
  private async offerFormats(): Promise<void> {
    const { findEncoderConfig } = await import('./encoderconfig');
    const mp4 = await findEncoderConfig('mp4', 1280, 720, 24);
    this.panel.setFormats(mp4 ? ['webm', 'mp4'] : ['webm']);
  }

  private run(kind: JobKind): void {
    if (this.job || !this.host.store.session) return;
    const job: Job = { cancelled: false, reason: '' };
    this.job = job;
    this.panel.begin('Preparing the export…', 0);
    const ctx: JobContext = { host: this.host, panel: this.panel, job };
    void import('./exportjobs')
      .then((jobs) => jobs.runJob(kind, ctx))
      .catch((e: unknown) => this.host.error([`Export failed: ${e instanceof Error ? e.message : String(e)}`]))
      .finally(() => {
        this.host.frames.end();
        this.job = null;
        this.panel.end();
      });
  }
}
