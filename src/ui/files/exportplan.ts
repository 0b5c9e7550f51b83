// The pure parts of an export job (design.md 3.8): which frames, what size,
// what the files are called, when each frame is shown, what bitrate. No DOM,
// no WebGL, no codecs: unit-tested in Node. Loads with the jobs; the choices
// and progress arithmetic the controls need at first load are in exportchoices.ts.
// Invariants: export sizes are even and at least 2 x 2 (4:2:0 video needs
// even sizes); frame i of a video is shown at exactly round(i x 10^6 / fps)
// microseconds, so two exports of one scene carry the same timestamps.
// Cost: O(1) per call.
import type { Scene } from '../../scene';
import { sceneFileName } from '../widgets/format';
import type { ExportFormat, ExportSizeChoice } from './exportchoices';

/** An inclusive range of integer frames. */
export interface FrameRange {
  readonly from: number;
  readonly to: number;
}

/**
 * The frames an export covers: the timeline's start..end. When the scene
 * model gains a play range (design.md 3.6 `playRange`), this is the one place
 * that reads it: the play range when set, else the timeline.
 */
export function exportRange(scene: Pick<Scene, 'timeline'>): FrameRange {
  const t = scene.timeline;
  return t.playRange ? { from: t.playRange[0], to: t.playRange[1] } : { from: t.start, to: t.end };
}

/** How many frames a range holds. */
export function frameCount(range: FrameRange): number {
  return range.to - range.from + 1;
}

/** `n` rounded down to an even number, at least 2. */
export function evenFloor(n: number): number {
  return Math.max(2, 2 * Math.floor(n / 2));
}

/** The pixel size for a choice; `viewport` is the viewport's drawing-buffer size rounded down to even numbers. */
export function exportSize(choice: ExportSizeChoice, viewportWidth: number, viewportHeight: number): { width: number; height: number } {
  if (choice === 'viewport') return { width: evenFloor(viewportWidth), height: evenFloor(viewportHeight) };
  const [w, h] = choice.split('x').map(Number);
  return { width: w, height: h };
}

/** A scene name made safe as a file name's base (the rule `<name>.json` saving uses). */
export function fileBase(sceneName: string): string {
  return sceneFileName(sceneName).slice(0, -'.json'.length);
}

/** `<scene name>.webm` or `<scene name>.mp4`. */
export function videoFileName(sceneName: string, format: ExportFormat): string {
  return `${fileBase(sceneName)}.${format}`;
}

/** `<scene name>-<frame>.png` (design.md 3.8), the frame as an integer, unpadded. */
export function pngFileName(sceneName: string, frame: number): string {
  return `${fileBase(sceneName)}-${Math.round(frame)}.png`;
}

/** `<scene name>-frames.zip`. */
export function framesZipName(sceneName: string): string {
  return `${fileBase(sceneName)}-frames.zip`;
}

/**
 * A PNG's name inside the frames zip: `<scene name>-<frame>.png` with the
 * frame zero-padded to the width of the range's widest frame number, so the
 * files sort in frame order (and `name-%02d.png` patterns find them).
 */
export function zipEntryName(sceneName: string, frame: number, range: FrameRange): string {
  const width = Math.max(String(Math.abs(range.from)).length, String(Math.abs(range.to)).length);
  const digits = String(Math.abs(frame)).padStart(width, '0');
  return `${fileBase(sceneName)}-${frame < 0 ? '-' : ''}${digits}.png`;
}

/** The presentation time of the i-th video frame in microseconds: round(i x 10^6 / fps). */
export function timestampUs(i: number, fps: number): number {
  return Math.round((i * 1e6) / fps);
}

/** How long the i-th frame shows, in microseconds (the next frame's timestamp minus this one's). */
export function durationUs(i: number, fps: number): number {
  return timestampUs(i + 1, fps) - timestampUs(i, fps);
}

/**
 * The bitrate asked of the encoder: 0.2 bits per pixel per frame (clear
 * edges on flat-shaded scenes), at least 1 Mbit/s.
 */
export function videoBitrate(width: number, height: number, fps: number): number {
  return Math.max(1_000_000, Math.round(0.2 * width * height * fps));
}
