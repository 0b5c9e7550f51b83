// The pure parts of exporting (src/ui/files/exportplan.ts, exportchoices.ts,
// codecs.ts): range, sizes, file names, timestamps, progress, codec strings.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  durationUs, evenFloor, exportRange, exportSize, fileBase, frameCount, framesZipName, pngFileName, timestampUs,
  videoBitrate, videoFileName, zipEntryName,
} from '../../../src/ui/files/exportplan';
import { EXPORT_SIZES, isSizeChoice, progressPercent, progressText } from '../../../src/ui/files/exportchoices';
import { avcLevel, codecCandidates, vp9Level } from '../../../src/ui/files/codecs';

const timeline = (start: number, end: number) => ({ timeline: { fps: 24, start, end, interpolation: 'polar-slerp' as const } });

describe('range', () => {
  it('is the timeline start..end, inclusive', () => {
    expect(exportRange(timeline(0, 47))).toEqual({ from: 0, to: 47 });
    expect(frameCount(exportRange(timeline(0, 47)))).toBe(48);
    expect(frameCount(exportRange(timeline(-5, 5)))).toBe(11);
    expect(frameCount({ from: 7, to: 7 })).toBe(1);
  });

  it('is the play range when the scene has one', () => {
    const t = { timeline: { fps: 24, start: 0, end: 100, interpolation: 'polar-slerp' as const, playRange: [10, 33] as [number, number] } };
    expect(exportRange(t)).toEqual({ from: 10, to: 33 });
    expect(exportRange({ timeline: { ...t.timeline, playRange: null } })).toEqual({ from: 0, to: 100 });
  });
});

describe('sizes', () => {
  it('offers viewport, 1280x720 and 1920x1080, in that order', () => {
    expect(EXPORT_SIZES).toEqual(['viewport', '1280x720', '1920x1080']);
    expect(isSizeChoice('1280x720')).toBe(true);
    expect(isSizeChoice('640x480')).toBe(false);
  });
  it('gives the fixed sizes as they are, whatever the viewport', () => {
    expect(exportSize('1280x720', 801, 599)).toEqual({ width: 1280, height: 720 });
    expect(exportSize('1920x1080', 3, 3)).toEqual({ width: 1920, height: 1080 });
  });
  it('rounds the viewport down to even numbers', () => {
    expect(exportSize('viewport', 1201, 777)).toEqual({ width: 1200, height: 776 });
    expect(exportSize('viewport', 800, 600)).toEqual({ width: 800, height: 600 });
    expect(exportSize('viewport', 1, 0)).toEqual({ width: 2, height: 2 });
  });
  it('evenFloor is the largest even number not above n (at least 2)', () => {
    fc.assert(fc.property(fc.integer({ min: 2, max: 100_000 }), (n) => {
      const e = evenFloor(n);
      return e % 2 === 0 && e <= n && n - e <= 1;
    }));
  });
});

describe('file names', () => {
  it('follow design.md 3.8', () => {
    expect(videoFileName('Robot walk', 'webm')).toBe('Robot walk.webm');
    expect(videoFileName('Robot walk', 'mp4')).toBe('Robot walk.mp4');
    expect(pngFileName('Robot walk', 24)).toBe('Robot walk-24.png');
    expect(pngFileName('Robot walk', 0)).toBe('Robot walk-0.png');
    expect(framesZipName('Robot walk')).toBe('Robot walk-frames.zip');
  });
  it('replace characters file systems reject, as saving does', () => {
    expect(fileBase('a/b:c*?')).toBe('a_b_c__');
    expect(pngFileName('', 3)).toBe('scene-3.png');
    expect(videoFileName('..hidden', 'webm')).toBe('hidden.webm');
  });
  it('pad zip entries to the widest frame number of the range, so they sort', () => {
    const range = { from: 0, to: 47 };
    expect(zipEntryName('Clip', 0, range)).toBe('Clip-00.png');
    expect(zipEntryName('Clip', 47, range)).toBe('Clip-47.png');
    expect(zipEntryName('Clip', 5, { from: 0, to: 240 })).toBe('Clip-005.png');
    expect(zipEntryName('Clip', -3, { from: -10, to: 10 })).toBe('Clip--03.png');
    const names = Array.from({ length: 120 }, (_, i) => zipEntryName('x', i, { from: 0, to: 119 }));
    expect([...names].sort()).toEqual(names);
  });
});

describe('timestamps', () => {
  it('put frame i at round(i x 10^6 / fps) microseconds', () => {
    expect(timestampUs(0, 24)).toBe(0);
    expect(timestampUs(1, 24)).toBe(41667);
    expect(timestampUs(24, 24)).toBe(1_000_000);
    expect(timestampUs(48, 24)).toBe(2_000_000);
    expect(timestampUs(1, 30)).toBe(33333);
  });
  it('durations tile the timeline exactly: they sum to the next timestamp', () => {
    fc.assert(fc.property(fc.integer({ min: 1, max: 240 }), fc.integer({ min: 1, max: 2000 }), (fps, n) => {
      let sum = 0;
      for (let i = 0; i < n; i++) sum += durationUs(i, fps);
      return sum === timestampUs(n, fps);
    }), { numRuns: 50 });
  });
});

describe('progress', () => {
  it('is whole percent, 100 only when done', () => {
    expect(progressPercent(0, 48)).toBe(0);
    expect(progressPercent(24, 48)).toBe(50);
    expect(progressPercent(47, 48)).toBe(97);
    expect(progressPercent(48, 48)).toBe(100);
    expect(progressPercent(2999, 3000)).toBe(99);
    expect(progressPercent(0, 0)).toBe(0);
    expect(progressPercent(5, 4)).toBe(100);
  });
  it('never goes down as frames finish', () => {
    fc.assert(fc.property(fc.integer({ min: 1, max: 5000 }), (total) => {
      for (let d = 1; d <= total; d++) if (progressPercent(d, total) < progressPercent(d - 1, total)) return false;
      return true;
    }), { numRuns: 30 });
  });
  it('reads "done / total frames"', () => {
    expect(progressText(12, 48)).toBe('12 / 48 frames');
    expect(progressText(0, 1)).toBe('0 / 1 frame');
  });
});

describe('codecs', () => {
  it('pick the smallest H.264 level that holds the size and rate', () => {
    expect(avcLevel(1280, 720, 24)).toBe(0x1f); // 3.1: 3600 macroblocks, 86400 per second
    expect(avcLevel(1280, 720, 60)).toBe(0x20); // 3.2
    expect(avcLevel(1920, 1080, 24)).toBe(0x28); // 4.0: 8160 macroblocks
    expect(avcLevel(1920, 1080, 60)).toBe(0x2a); // 4.2
    expect(avcLevel(3840, 2160, 30)).toBe(0x33); // 5.1
  });
  it('pick the smallest VP9 level that holds the size and rate', () => {
    expect(vp9Level(1280, 720, 24)).toBe(31);
    expect(vp9Level(1920, 1080, 24)).toBe(40);
    expect(vp9Level(1920, 1080, 60)).toBe(41);
  });
  it('try VP9 then VP8 for WebM, H.264 High, Main, Baseline for MP4', () => {
    expect(codecCandidates('webm', 1280, 720, 24).map((c) => c.codec)).toEqual(['vp09.00.31.08', 'vp8']);
    expect(codecCandidates('mp4', 1920, 1080, 24).map((c) => c.codec)).toEqual(['avc1.640028', 'avc1.4d0028', 'avc1.420028']);
  });
  it('ask a bitrate of 0.2 bit per pixel, at least 1 Mbit/s', () => {
    expect(videoBitrate(1280, 720, 24)).toBe(4_423_680);
    expect(videoBitrate(64, 64, 24)).toBe(1_000_000);
  });
});
