// Finds a video encoder configuration the browser can use, by asking
// WebCodecs' `VideoEncoder.isConfigSupported` about each candidate codec of
// the container (codecs.ts), software encoders first.
// Invariants: software encoding is preferred since it gives the same bytes
// for the same frames on every run (hardware encoders need not); a
// configuration is only returned when the browser said `supported: true`.
// Cost: one isConfigSupported call per candidate until one fits (each a few ms).
import { codecCandidates, type CodecChoice } from './codecs';
import type { ExportFormat } from './exportchoices';
import { videoBitrate } from './exportplan';

/** A codec and the exact configuration the browser accepted for it. */
export interface EncoderSetup {
  readonly choice: CodecChoice;
  readonly config: VideoEncoderConfig;
}

/** Whether this page has WebCodecs' VideoEncoder at all (it needs a secure context: https or localhost). */
export function hasVideoEncoder(): boolean {
  return typeof VideoEncoder === 'function' && typeof VideoFrame === 'function';
}

/** The first configuration of `format`'s codecs the browser can encode at this size, or null. */
export async function findEncoderConfig(format: ExportFormat, width: number, height: number, fps: number): Promise<EncoderSetup | null> {
  if (!hasVideoEncoder()) return null;
  for (const choice of codecCandidates(format, width, height, fps)) {
    for (const hardwareAcceleration of ['prefer-software', 'no-preference'] as const) {
      const config: VideoEncoderConfig = {
        codec: choice.codec, width, height, framerate: fps, bitrate: videoBitrate(width, height, fps),
        hardwareAcceleration, latencyMode: 'quality', ...(choice.name === 'avc' ? { avc: { format: 'avc' } } : {}),
      };
      try {
        const answer = await VideoEncoder.isConfigSupported(config);
        if (answer.supported) return { choice, config };
      } catch {
        // a TypeError means the browser cannot parse this configuration: try the next one
      }
    }
  }
  return null;
}
