// Video files from rendered frames: WebCodecs' VideoEncoder encodes, mediabunny
// muxes into WebM or MP4 in memory. Loaded on demand (dynamic import) with
// mediabunny, so the studio's first load carries neither.
// Invariants: frame i gets timestamp round(i x 10^6 / fps) us and lasts until
// the next one (exact, not from a clock); a key frame every two seconds and
// at frame 0; the file has no creation date (Matroska DateUTC, MP4
// creation_time 0), so the same frames give the same bytes; encoder errors
// surface on the next add or finish; cancel closes the encoder and discards
// the output, leaving nothing behind.
// Cost: one VideoFrame copy of width x height x 4 bytes per frame; at most
// QUEUE frames wait in the encoder; the whole file is held in memory.
import { BufferTarget, EncodedPacket, EncodedVideoPacketSource, Mp4OutputFormat, Output, WebMOutputFormat } from 'mediabunny';
import type { EncoderSetup } from './encoderconfig';
import type { ExportFormat } from './exportchoices';
import { durationUs, timestampUs } from './exportplan';

/** Frames waiting in the encoder before add() waits for it. */
const QUEUE = 4;

/** Writes one video file, frame by frame. */
export class VideoWriter {
  private readonly output: Output;
  private readonly source: EncodedVideoPacketSource;
  private readonly encoder: VideoEncoder;
  private muxing: Promise<void> = Promise.resolve();
  private failure: Error | null = null;
  private wake: (() => void) | null = null;
  private readonly width: number;
  private readonly height: number;
  private readonly fps: number;

  /** Starts the muxer and configures the encoder with `setup` (from findEncoderConfig). */
  static async open(format: ExportFormat, setup: EncoderSetup, fps: number): Promise<VideoWriter> {
    const writer = new VideoWriter(format, setup, fps);
    await writer.output.start();
    return writer;
  }

  private constructor(readonly format: ExportFormat, readonly setup: EncoderSetup, fps: number) {
    this.width = setup.config.width;
    this.height = setup.config.height;
    this.fps = fps;
    this.output = new Output({
      format: format === 'webm' ? new WebMOutputFormat() : new Mp4OutputFormat({ fastStart: 'in-memory' }),
      target: new BufferTarget(),
    });
    this.output.setMetadataTags({ creationTime: null });
    this.source = new EncodedVideoPacketSource(setup.choice.name);
    this.output.addVideoTrack(this.source, { frameRate: fps });
    this.encoder = new VideoEncoder({
      output: (chunk, meta) => {
        const packet = EncodedPacket.fromEncodedChunk(chunk);
        this.muxing = this.muxing.then(() => this.source.add(packet, meta)).catch((e: unknown) => this.fail(e));
      },
      error: (e) => this.fail(e),
    });
    this.encoder.addEventListener('dequeue', () => this.notify());
    this.encoder.configure(setup.config);
  }

  /** Encodes `pixels` (RGBA, top row first, width x height) as frame `index`; waits while the encoder is busy. */
  async add(pixels: Uint8Array, index: number): Promise<void> {
    this.throwIfFailed();
    const frame = new VideoFrame(pixels, {
      format: 'RGBX', codedWidth: this.width, codedHeight: this.height,
      timestamp: timestampUs(index, this.fps), duration: durationUs(index, this.fps),
    });
    try {
      this.encoder.encode(frame, { keyFrame: index % Math.max(1, Math.round(2 * this.fps)) === 0 });
    } finally {
      frame.close();
    }
    while (this.encoder.encodeQueueSize > QUEUE && !this.failure) await new Promise<void>((done) => (this.wake = done));
    this.throwIfFailed();
  }

  /** Flushes the encoder, finishes the file and returns it. */
  async finish(): Promise<Blob> {
    this.throwIfFailed();
    await this.encoder.flush().catch((e: unknown) => this.fail(e));
    await this.muxing;
    this.throwIfFailed();
    this.encoder.close();
    await this.output.finalize();
    const buffer = (this.output.target as BufferTarget).buffer;
    if (!buffer) throw new Error('the muxer produced no file');
    return new Blob([buffer], { type: this.format === 'webm' ? 'video/webm' : 'video/mp4' });
  }

  /** Stops everything and drops the partial file. */
  async cancel(): Promise<void> {
    if (this.encoder.state !== 'closed') this.encoder.close();
    this.notify();
    await this.muxing.catch(() => undefined);
    await this.output.cancel().catch(() => undefined);
  }

  private fail(e: unknown): void {
    this.failure ??= e instanceof Error ? e : new Error(String(e));
    this.notify();
  }

  private notify(): void {
    const wake = this.wake;
    this.wake = null;
    wake?.();
  }

  private throwIfFailed(): void {
    if (this.failure) throw new Error(`the ${this.setup.choice.label} encoder failed: ${this.failure.message}`);
  }
}
