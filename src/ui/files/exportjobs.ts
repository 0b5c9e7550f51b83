// The export jobs behind the export buttons, loaded on first use: a video of
// the play range (else the timeline), the current frame as PNG, and every
// frame as PNGs in a zip. Each renders frame by frame through ExportFrames
// and yields to the page between frames.
// Invariants: frames are set one by one (from..to, none dropped or doubled),
// never by a clock; a job checks Cancel before every frame and downloads its
// file only after the last one succeeded; the video and zip code (mediabunny,
// fflate) load with the job that needs it; the user is told the outcome:
// a status line on success or cancel, an error naming the file and problem
// on failure.
// Cost: per frame one offscreen render and read-back, one encode and one
// task-queue round trip (input, the frame loop and Cancel run in between).
import type { Scene } from '../../scene';
import { formatLabel } from './codecs';
import { findEncoderConfig, hasVideoEncoder } from './encoderconfig';
import type { JobContext, JobKind } from './exportjob';
import { exportRange, exportSize, frameCount, framesZipName, pngFileName, videoFileName, zipEntryName } from './exportplan';
import { downloadBlob } from './files';
import { nextTask } from './yield';

/** A problem told to the user as it is, after the file's name. */
class ExportError extends Error {}

/** Thrown inside a job when Cancel was pressed. */
class Cancelled extends Error {}

/** Runs one job to its end and reports the outcome (never throws). */
export async function runJob(kind: JobKind, ctx: JobContext): Promise<void> {
  const name = { current: '' };
  try {
    if (kind === 'video') await video(ctx, name);
    else if (kind === 'png') await png(ctx, name);
    else await zip(ctx, name);
  } catch (e) {
    if (e instanceof Cancelled || ctx.job.cancelled) ctx.host.status(ctx.job.reason);
    else {
      const text = e instanceof ExportError ? e.message : `export failed: ${e instanceof Error ? e.message : String(e)}`;
      ctx.host.error([`${name.current}: ${text}`]);
    }
  }
}

function check(ctx: JobContext): void {
  if (ctx.job.cancelled) throw new Cancelled();
}

/** The scene and the pixel size of the current choices. */
function setup(ctx: JobContext): { scene: Scene; width: number; height: number } {
  const scene = ctx.host.store.session!.scene;
  const vp = ctx.host.viewportSize();
  return { scene, ...exportSize(ctx.panel.sizeChoice, vp.width, vp.height) };
}

async function video(ctx: JobContext, name: { current: string }): Promise<void> {
  const { scene, width, height } = setup(ctx);
  const format = ctx.panel.formatChoice;
  const range = exportRange(scene), total = frameCount(range), fps = scene.timeline.fps;
  name.current = videoFileName(scene.name, format);
  ctx.panel.begin(`Exporting ${name.current} (${width}×${height})`, total);
  if (!hasVideoEncoder()) {
    throw new ExportError('this browser has no WebCodecs video encoder (VideoEncoder needs a recent browser and a secure page: https or localhost); the PNG frames export works without it.');
  }
  const encoder = await findEncoderConfig(format, width, height, fps);
  if (!encoder) {
    const other = format === 'webm' ? 'MP4 or ' : 'WebM or ';
    throw new ExportError(`this browser cannot encode ${formatLabel(format)} video at ${width}×${height}, ${fps} fps (VideoEncoder.isConfigSupported refused every codec); try ${other}the PNG frames.`);
  }
  const { VideoWriter } = await import('./video');
  check(ctx);
  const writer = await VideoWriter.open(format, encoder, fps);
  try {
    await ctx.host.frames.begin(scene, width, height);
    const pixels = new Uint8Array(width * height * 4);
    for (let i = 0; i < total; i++) {
      check(ctx);
      await writer.add(ctx.host.frames.render(range.from + i, pixels), i);
      ctx.panel.setProgress(i + 1, total);
      await nextTask();
    }
    const blob = await writer.finish();
    check(ctx);
    downloadBlob(name.current, blob);
  } catch (e) {
    await writer.cancel();
    throw e;
  }
  ctx.host.status(`Exported ${name.current}: ${total} frames (${range.from}–${range.to}), ${(total / fps).toFixed(2)} s, ${width}×${height}, ${encoder.choice.label}.`);
}

async function png(ctx: JobContext, name: { current: string }): Promise<void> {
  const { scene, width, height } = setup(ctx);
  const frame = Math.round(ctx.host.store.session!.engine.frame);
  name.current = pngFileName(scene.name, frame);
  ctx.panel.begin(`Exporting ${name.current} (${width}×${height})`, 1);
  const { encodePng } = await import('./pictures');
  await ctx.host.frames.begin(scene, width, height);
  const blob = await encodePng(ctx.host.frames.render(frame), width, height);
  ctx.panel.setProgress(1, 1);
  check(ctx);
  downloadBlob(name.current, blob);
  ctx.host.status(`Exported ${name.current} (${width}×${height}).`);
}

async function zip(ctx: JobContext, name: { current: string }): Promise<void> {
  const { scene, width, height } = setup(ctx);
  const range = exportRange(scene), total = frameCount(range);
  name.current = framesZipName(scene.name);
  ctx.panel.begin(`Exporting ${name.current} (${width}×${height})`, total);
  const { encodePng, ZipWriter } = await import('./pictures');
  await ctx.host.frames.begin(scene, width, height);
  const out = new ZipWriter();
  const pixels = new Uint8Array(width * height * 4);
  for (let i = 0; i < total; i++) {
    check(ctx);
    const frame = range.from + i;
    const file = await encodePng(ctx.host.frames.render(frame, pixels), width, height);
    out.add(zipEntryName(scene.name, frame, range), new Uint8Array(await file.arrayBuffer()));
    ctx.panel.setProgress(i + 1, total);
    await nextTask();
  }
  check(ctx);
  downloadBlob(name.current, out.finish());
  ctx.host.status(`Exported ${name.current}: ${total} PNG frames (${range.from}–${range.to}), ${width}×${height}.`);
}
