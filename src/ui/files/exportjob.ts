// What an export job works with: the studio parts the controller is given
// (ExportHost, ExportFrames) and a running job's state. Types only, shared by
// export.ts (the controller) and exportjobs.ts (the jobs, loaded on demand).
// Cost: none at run time.
import type { Scene } from '../../scene';
import type { SessionStore } from '../session/store';
import type { ExportPanel } from './exportpanel';

/** Draws frames of a fixed copy of a scene offscreen (ui/viewport/exportview.ts's ExportView). */
export interface ExportFrames {
  /** Copies the scene and fixes the current view's camera at width / height. */
  begin(scene: Scene, width: number, height: number): Promise<void>;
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
