// Pictures and video out of the studio (design.md 3.8): a 48-frame scene at
// 24 fps exported as WebM and MP4 and read back with mediabunny in the page
// (frame count, duration, size, codec; decoded frame 24 against the PNG of
// frame 24 and against frames 0 and 47), the encoder's input frame 24 equal
// to the PNG's pixels, identical bytes on a second export, the frames zip,
// Cancel (nothing downloaded, studio as it was, responsive meanwhile), and a
// browser that cannot encode (a clear message, no download).
import type { Download, Page } from '@playwright/test';
import { createHash } from 'node:crypto';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { unzipSync } from 'fflate';
import { canvasShot, decodePng, expect, expectFrame, openScene, rotationY, test, testScene, translation } from './fixtures';

const MEDIABUNNY = readFileSync(resolve(import.meta.dirname, '../node_modules/mediabunny/dist/bundles/mediabunny.min.mjs'), 'utf8');

/** 48 frames (0..47) at 24 fps: a box that crosses the view and turns, keyed at 0, 24 and 47. */
function clipScene(end = 47): Record<string, unknown> {
  return testScene({
    name: 'Clip',
    timeline: { fps: 24, start: 0, end, interpolation: 'polar-slerp' },
    objects: [
      {
        name: 'Box', parent: null, mesh: 'Cube', material: 'Red', matrix: translation(0, 0.5, 0),
        keyframes: [
          { frame: 0, matrix: translation(-2.5, 0.5, 0) },
          { frame: 24, matrix: rotationY(90, 0, 1.5, 0) },
          { frame: 47, matrix: rotationY(180, 2.5, 0.5, 0) },
        ],
      },
      { name: 'Ball', parent: 'Box', mesh: 'Sphere', material: 'Blue', matrix: translation(0, 1.2, 0, 0.5) },
    ],
  });
}

/**
 * A second page of the same origin with mediabunny's browser bundle at
 * /test-lib/mediabunny.mjs, for reading files back (apart from the studio,
 * which holds its own copy of mediabunny once it has exported a video).
 */
async function readerPage(page: Page): Promise<Page> {
  const reader = await page.context().newPage();
  await reader.route('**/test-lib/mediabunny.mjs', (route) => route.fulfill({ status: 200, contentType: 'text/javascript', body: MEDIABUNNY }));
  await reader.route('**/test-lib/reader.html', (route) => route.fulfill({ status: 200, contentType: 'text/html', body: '<!doctype html><title>reader</title>' }));
  await reader.goto('/test-lib/reader.html');
  return reader;
}

/** Records what the page hands to VideoEncoder.encode: every timestamp, and a copy of the frame at 1 s (frame 24). */
async function watchEncoder(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const w = window as unknown as { encoded: number[]; frame24: Uint8Array | null };
    w.encoded = [];
    w.frame24 = null;
    const encode = VideoEncoder.prototype.encode;
    VideoEncoder.prototype.encode = function (frame: VideoFrame, options?: VideoEncoderEncodeOptions) {
      w.encoded.push(frame.timestamp);
      if (frame.timestamp === 1_000_000) {
        const copy = frame.clone();
        const data = new Uint8Array(copy.allocationSize());
        void copy.copyTo(data).then(() => {
          copy.close();
          w.frame24 = data;
        });
      }
      return encode.call(this, frame, options);
    };
  });
}

async function bytesOf(d: Download): Promise<Buffer> {
  const chunks: Buffer[] = [];
  for await (const chunk of await d.createReadStream()) chunks.push(chunk as Buffer);
  return Buffer.concat(chunks);
}

/** Clicks `testid` and returns the download it starts. */
async function exportFile(page: Page, testid: string): Promise<{ name: string; bytes: Buffer }> {
  const pending = page.waitForEvent('download', { timeout: 120_000 });
  await page.getByTestId(testid).click();
  const d = await pending;
  const bytes = await bytesOf(d);
  await expect(page.getByTestId('export-video')).toBeEnabled();
  return { name: d.suggestedFilename(), bytes };
}

interface VideoFacts {
  codec: string | null;
  width: number;
  height: number;
  duration: number;
  frames: number;
  timestamps: number[];
  /** Decoded frames 0, 24, 47 against the PNG: mean absolute RGB difference, and the fraction of pixels off by more than 48 levels. */
  diff: Record<'f0' | 'f24' | 'f47', { mean: number; changed: number }>;
}

/** Reads a video with mediabunny in the page and compares three decoded frames with a PNG. */
async function readVideo(page: Page, video: Buffer, png: Buffer): Promise<VideoFacts> {
  const reader = await readerPage(page);
  return reader.evaluate(async ([videoB64, pngB64]) => {
    const bytes = (b64: string) => Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
    const mb = await import('/test-lib/mediabunny.mjs' as string);
    const input = new mb.Input({ source: new mb.BufferSource(bytes(videoB64)), formats: mb.ALL_FORMATS });
    const track = await input.getPrimaryVideoTrack();
    const width = track.displayWidth as number, height = track.displayHeight as number;
    const pixelsOf = (draw: (ctx: OffscreenCanvasRenderingContext2D) => void) => {
      const ctx = new OffscreenCanvas(width, height).getContext('2d')!;
      draw(ctx);
      return ctx.getImageData(0, 0, width, height).data;
    };
    const bitmap = await createImageBitmap(new Blob([bytes(pngB64)], { type: 'image/png' }));
    const reference = pixelsOf((ctx) => ctx.drawImage(bitmap, 0, 0));
    const compare = (a: Uint8ClampedArray) => {
      let sum = 0, changed = 0;
      for (let i = 0; i < a.length; i += 4) {
        const r = Math.abs(a[i] - reference[i]), g = Math.abs(a[i + 1] - reference[i + 1]), b = Math.abs(a[i + 2] - reference[i + 2]);
        sum += r + g + b;
        if (Math.max(r, g, b) > 48) changed++;
      }
      return { mean: sum / ((a.length / 4) * 3), changed: changed / (a.length / 4) };
    };
    const timestamps: number[] = [];
    const diff: Record<string, { mean: number; changed: number }> = {};
    const sink = new mb.VideoSampleSink(track);
    for await (const sample of sink.samples()) {
      const i = timestamps.length;
      timestamps.push(sample.timestamp);
      if (i === 0 || i === 24 || i === 47) diff[`f${i}`] = compare(pixelsOf((ctx) => sample.draw(ctx, 0, 0)));
      sample.close();
    }
    return {
      codec: track.codec, width, height, duration: await input.computeDuration(), frames: timestamps.length, timestamps,
      diff: diff as VideoFacts['diff'],
    };
  }, [video.toString('base64'), png.toString('base64')] as const);
}

/** SHA-256 of the RGB bytes of RGBA (or RGBX) pixels. */
function rgbHash(rgba: Uint8Array): string {
  const rgb = new Uint8Array((rgba.length / 4) * 3);
  for (let i = 0, j = 0; i < rgba.length; i += 4) {
    rgb[j++] = rgba[i];
    rgb[j++] = rgba[i + 1];
    rgb[j++] = rgba[i + 2];
  }
  return createHash('sha256').update(rgb).digest('hex');
}

/** Steps the studio to `frame` with the ] key (from frame 0). */
async function goToFrame(page: Page, frame: number): Promise<void> {
  for (let i = 0; i < frame; i++) await page.keyboard.press(']');
  await expect(page.getByTestId('current-frame')).toHaveText(String(frame));
}

test.describe.configure({ timeout: 240_000 });

test('WebM at 1280x720: 48 frames, 2.0 s, frame 24 is the PNG of frame 24, same bytes twice', async ({ page }) => {
  await watchEncoder(page);
  await openScene(page, clipScene());
  await page.getByTestId('export-size').selectOption('1280x720');
  await expect(page.getByTestId('export-format')).toHaveValue('webm');

  const first = await exportFile(page, 'export-video');
  expect(first.name).toBe('Clip.webm');
  await expect(page.getByTestId('status')).toContainText('Exported Clip.webm: 48 frames');
  const encoded = await page.evaluate(() => (window as unknown as { encoded: number[] }).encoded);
  expect(encoded).toEqual(Array.from({ length: 48 }, (_, i) => Math.round((i * 1e6) / 24)));

  await goToFrame(page, 24);
  const png = await exportFile(page, 'export-png');
  expect(png.name).toBe('Clip-24.png');
  const picture = decodePng(png.bytes);
  expect([picture.width, picture.height]).toEqual([1280, 720]);
  // the PNG holds exactly the pixels the encoder was given for frame 24
  await expect.poll(() => page.evaluate(() => (window as unknown as { frame24: Uint8Array | null }).frame24 !== null)).toBe(true);
  const source = Buffer.from(await page.evaluate(() => {
    const f = (window as unknown as { frame24: Uint8Array }).frame24;
    let s = '';
    for (let i = 0; i < f.length; i += 0x8000) s += String.fromCharCode(...f.subarray(i, i + 0x8000));
    return btoa(s);
  }), 'base64');
  expect(source.length).toBe(1280 * 720 * 4);
  expect(rgbHash(new Uint8Array(source))).toBe(rgbHash(picture.data));

  const facts = await readVideo(page, first.bytes, png.bytes);
  expect(facts.codec).toBe('vp9');
  expect([facts.width, facts.height]).toEqual([1280, 720]);
  expect(facts.frames).toBe(48);
  expect(facts.duration).toBeCloseTo(2.0, 3);
  facts.timestamps.forEach((t, i) => expect(t).toBeCloseTo(i / 24, 3));
  // VP9 at 0.2 bit per pixel changes flat-shaded pixels by about 1 level on
  // average (colour conversion to 4:2:0 and back plus quantisation); the box
  // moves by over a quarter of the picture between frames 0, 24 and 47, which
  // changes the mean by more than 3 levels.
  // VP9 at 0.2 bit per pixel moves flat-shaded pixels by about 1 level on
  // average (4:2:0 chroma and the colour conversion there and back, plus
  // quantisation), and hardly any pixel by more than 48 levels (a few at
  // edges); the box crosses a quarter of the picture between frames 0, 24 and
  // 47, so there some 3% of the pixels change by more than 48 levels.
  expect(facts.diff.f24.mean).toBeLessThan(2);
  expect(facts.diff.f24.changed).toBeLessThan(0.001);
  expect(facts.diff.f0.changed).toBeGreaterThan(0.01);
  expect(facts.diff.f47.changed).toBeGreaterThan(0.01);

  const second = await exportFile(page, 'export-video');
  expect(second.bytes.equals(first.bytes)).toBe(true);
});

// Chromium's H.264 encoder (OpenH264) does not give the same bytes twice for
// the same frames (measured: sizes differ by a few bytes), so MP4 is checked
// for frames, timing and pixels, and byte identity is WebM's promise.
test('MP4 (H.264) at the viewport size, rounded down to even numbers: 48 frames, 2.0 s', async ({ page }) => {
  await openScene(page, clipScene());
  // an odd canvas size shows the rounding: the stage is sized by the window
  await page.setViewportSize({ width: 1201, height: 777 });
  const canvas = await page.evaluate(() => {
    const c = document.getElementById('viewport') as HTMLCanvasElement;
    return new Promise<[number, number]>((done) => requestAnimationFrame(() => requestAnimationFrame(() => done([c.width, c.height]))));
  });
  const expected = [canvas[0] - (canvas[0] % 2), canvas[1] - (canvas[1] % 2)];
  await expect(page.getByTestId('export-format').locator('option[value=mp4]')).toBeAttached();
  await page.getByTestId('export-format').selectOption('mp4');
  const first = await exportFile(page, 'export-video');
  expect(first.name).toBe('Clip.mp4');
  await goToFrame(page, 24);
  const png = await exportFile(page, 'export-png');
  expect([decodePng(png.bytes).width, decodePng(png.bytes).height]).toEqual(expected);
  const facts = await readVideo(page, first.bytes, png.bytes);
  expect(facts.codec).toBe('avc');
  expect([facts.width, facts.height]).toEqual(expected);
  expect(facts.frames).toBe(48);
  expect(facts.duration).toBeCloseTo(2.0, 3);
  facts.timestamps.forEach((t, i) => expect(t).toBeCloseTo(i / 24, 3));
  // the same tolerances as WebM (see above): H.264 at the same bitrate
  expect(facts.diff.f24.mean).toBeLessThan(2);
  expect(facts.diff.f24.changed).toBeLessThan(0.001);
  expect(facts.diff.f0.changed).toBeGreaterThan(0.01);
  expect(facts.diff.f47.changed).toBeGreaterThan(0.01);
});

test('the frames zip holds 48 PNGs named by frame; frame 24 is the PNG export of frame 24', async ({ page }) => {
  await openScene(page, clipScene());
  await expect(page.getByTestId('export-size')).toHaveValue('viewport');
  const zip = await exportFile(page, 'export-frames');
  expect(zip.name).toBe('Clip-frames.zip');
  const files = unzipSync(new Uint8Array(zip.bytes));
  const names = Object.keys(files).sort();
  expect(names).toEqual(Array.from({ length: 48 }, (_, i) => `Clip-${String(i).padStart(2, '0')}.png`));
  await goToFrame(page, 24);
  const png = await exportFile(page, 'export-png');
  expect(png.name).toBe('Clip-24.png');
  const entry = decodePng(Buffer.from(files['Clip-24.png']));
  const single = decodePng(png.bytes);
  expect([entry.width, entry.height]).toEqual([single.width, single.height]);
  expect(rgbHash(entry.data)).toBe(rgbHash(single.data));
  expect(rgbHash(decodePng(Buffer.from(files['Clip-23.png'])).data)).not.toBe(rgbHash(single.data));
  expect(rgbHash(decodePng(Buffer.from(files['Clip-25.png'])).data)).not.toBe(rgbHash(single.data));
});

test('Cancel stops an export: no download, the studio as it was, usable meanwhile', async ({ page }) => {
  // a long timeline at 1920x1080, so the export is still running when Cancel lands
  await openScene(page, clipScene(2999));
  await goToFrame(page, 3);
  const downloads: string[] = [];
  page.on('download', (d) => downloads.push(d.suggestedFilename()));
  const before = await canvasShot(page);
  await page.getByTestId('export-size').selectOption('1920x1080');
  await page.getByTestId('export-video').click();
  const progress = page.getByTestId('export-progress');
  await expect(progress).toBeVisible();
  await expect(progress).toHaveAttribute('role', 'progressbar');
  await expect(page.locator('.export-count')).toHaveText(/^[1-9]\d* \/ 3000 frames$/);
  await expect(page.getByTestId('export-video')).toBeDisabled();
  // the studio answers keys while the export runs
  await page.keyboard.press(']');
  await expect(page.getByTestId('current-frame')).toHaveText('4');
  await page.keyboard.press('[');
  await expect(page.getByTestId('current-frame')).toHaveText('3');
  await page.getByTestId('export-cancel').click();
  await expect(progress).toBeHidden();
  await expect(page.getByTestId('status')).toHaveText('Export cancelled; nothing was saved.');
  await expect(page.getByTestId('export-video')).toBeEnabled();
  await expect(page.getByTestId('error')).toBeHidden();
  await expectFrame(page, 3);
  expect((await canvasShot(page)).equals(before)).toBe(true);
  // the next export works and is the only download
  await page.getByTestId('export-size').selectOption('viewport');
  const png = await exportFile(page, 'export-png');
  expect(png.name).toBe('Clip-3.png');
  expect(downloads).toEqual(['Clip-3.png']);
});

test('a browser that cannot encode gets a clear message, no MP4 offer and no download', async ({ page }) => {
  await page.addInitScript(() => {
    VideoEncoder.isConfigSupported = async (config: VideoEncoderConfig) => ({ supported: false, config });
  });
  await openScene(page, clipScene());
  const downloads: string[] = [];
  page.on('download', (d) => downloads.push(d.suggestedFilename()));
  await page.getByTestId('export-size').selectOption('1280x720');
  await expect(page.getByTestId('export-format').locator('option')).toHaveCount(1);
  await page.getByTestId('export-video').click();
  await expect(page.getByTestId('error')).toContainText('Clip.webm: this browser cannot encode WebM (VP9 or VP8) video at 1280×720, 24 fps');
  await expect(page.getByTestId('error')).toContainText('the PNG frames');
  await expect(page.getByTestId('export-progress')).toBeHidden();
  await expect(page.getByTestId('export-video')).toBeEnabled();
  // pictures need no video encoder
  const png = await exportFile(page, 'export-png');
  expect(png.name).toBe('Clip-0.png');
  expect(downloads).toEqual(['Clip-0.png']);
});
