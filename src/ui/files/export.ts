// The export controller (design.md 3.8): the export controls, one job at a
// time (video, the current frame as PNG, every frame as PNGs in a zip),
// Cancel, and what the user is told at the end. The jobs themselves
// (exportjobs.ts) load on first use, with mediabunny or fflate behind them.
// Invariants: a cancelled or failed job downloads nothing and leaves the
// session untouched (jobs draw a copy of the scene, see ExportFrames);
// opening another scene cancels a running job; the buttons are disabled
// while a job runs; MP4 is offered only where H.264 can be encoded.
// Cost: nothing until a button is pressed, except one isConfigSupported
// probe at idle once the first scene is in (the MP4 offer; its small module
// loads on demand too).
import { atIdle } from '../session/idle';
import { ExportPanel } from './exportpanel';
import type { ExportHost, Job, JobContext, JobKind } from './exportjob';

export type { ExportFrames, ExportHost } from './exportjob';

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
    let offered = false;
    const offer = () => {
      if (offered) return;
      offered = true;
      // At idle after the first scene is in: the probe (and the encoder check it starts in the
      // GPU process) stays off a big open's critical path, whose parse shares the machine's cores.
      atIdle(() => void this.offerFormats());
    };
    host.store.changed.subscribe((c) => {
      if (c.kind !== 'load') return;
      this.cancel('Export cancelled: another scene was opened.');
      offer();
    });
    if (host.store.session) offer();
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
