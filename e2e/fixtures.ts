// Shared Playwright fixture: every spec fails on a console error or an
// uncaught page error. Import `test` and `expect` from here, not from
// @playwright/test. Tests wait for the page, never for the wall clock
// (docs/testing.md): `test.use({ pageClock: true })` installs Playwright's fake
// clock before the test's first navigation; `pauseClock` then freezes it so the
// test alone moves time (`page.clock.fastForward` / `runFor`).
import { test as base, expect, type Page } from '@playwright/test';
import { inflateSync } from 'node:zlib';

export const test = base.extend<{ failOnConsoleErrors: void; pageClock: boolean; installPageClock: void }>({
  failOnConsoleErrors: [
    async ({ page, context }, use) => {
      const problems: string[] = [];
      const watch = (p: Page) => {
        p.on('console', (msg) => {
          if (msg.type() === 'error') problems.push(`console.error: ${msg.text()}`);
        });
        p.on('pageerror', (err) => problems.push(`page error: ${err.message}`));
      };
      watch(page);
      context.on('page', watch); // tabs a test opens itself
      await use();
      expect(problems, 'the page logged errors').toEqual([]);
    },
    { auto: true },
  ],
  /** Whether the page runs on Playwright's fake clock (Date, timers, requestAnimationFrame, performance). */
  pageClock: [false, { option: true }],
  installPageClock: [
    async ({ page, pageClock }, use) => {
      // Installed before any navigation (beforeEach hooks run after auto fixtures); the clock
      // runs at the real rate until pauseClock, so the page loads and draws as usual.
      if (pageClock) await page.clock.install({ time: CLOCK_START });
      await use();
    },
    { auto: true },
  ],
});

export { expect };

/** Where the fake clock starts (`pageClock`): a fixed date, so the page's Date is the same in every run. */
export const CLOCK_START = Date.UTC(2026, 0, 1);

/**
 * Freezes the page's fake clock (installed by `pageClock`): from here on no timer
 * and no animation frame runs until the test moves time. It pauses at CLOCK_START
 * plus an hour, always ahead of the running fake clock (a test times out long
 * before), so every pending timer, and the one pending animation frame, fires once
 * as the clock jumps there. After it, performance.now() in the page is a whole
 * number of milliseconds and stands still.
 */
export async function pauseClock(page: Page): Promise<void> {
  await page.clock.pauseAt(CLOCK_START + 3_600_000);
}

/** A PNG of the viewport canvas as last drawn, read at once (for a paused clock; the buffer is preserved). */
export async function canvasNow(page: Page): Promise<Buffer> {
  const url = await page.evaluate(() => (document.getElementById('viewport') as HTMLCanvasElement).toDataURL('image/png'));
  return Buffer.from(url.slice(url.indexOf(',') + 1), 'base64');
}

// ---- studio helpers (e2e/studio-*.spec.ts) ----

/** A column-major 4x4 translation, optionally with a uniform scale. */
export function translation(x: number, y: number, z: number, s = 1): number[] {
  return [s, 0, 0, 0, 0, s, 0, 0, 0, 0, s, 0, x, y, z, 1];
}

/** A column-major 4x4 rotation about Y by `deg` degrees, at (x, y, z). */
export function rotationY(deg: number, x = 0, y = 0, z = 0): number[] {
  const a = (deg * Math.PI) / 180, c = Math.cos(a), s = Math.sin(a);
  return [c, 0, -s, 0, 0, 1, 0, 0, s, 0, c, 0, x, y, z, 1];
}

/** A small valid scene for tests: a parent cube with keys at 0, 10, 20 and a child sphere. */
export function testScene(overrides: Record<string, unknown> = {}): Record<string, unknown> {
  return {
    format: 'inbetween-scene',
    version: 1,
    name: 'Test',
    timeline: { fps: 24, start: 0, end: 30, interpolation: 'polar-slerp' },
    background: [0.1, 0.1, 0.12],
    materials: [{ name: 'Red', color: [0.8, 0.15, 0.1], shininess: 32 }, { name: 'Blue', color: [0.15, 0.3, 0.85], shininess: 64 }],
    objects: [
      {
        name: 'Box', parent: null, mesh: 'Cube', material: 'Red', matrix: translation(0, 0.5, 0),
        keyframes: [
          { frame: 0, matrix: translation(-2, 0.5, 0) },
          { frame: 10, matrix: rotationY(90, 0, 1.5, 0) },
          { frame: 20, matrix: rotationY(180, 2, 0.5, 0) },
        ],
      },
      { name: 'Ball', parent: 'Box', mesh: 'Sphere', material: 'Blue', matrix: translation(0, 1.2, 0, 0.5) },
    ],
    cameras: [
      { name: 'Front', matrix: [1, 0, 0, 0, 0, 0.9578, -0.2873, 0, 0, 0.2873, 0.9578, 0, 0, 3.5, 9, 1], fovY: 45, near: 0.1, far: 100 },
      { name: 'Top', matrix: [1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 10, 0, 1], fovY: 45, near: 0.1, far: 100 },
    ],
    ...overrides,
  };
}

/**
 * A crowd of `count` cubes in a square grid as scene text, each keyed at
 * `frames` (rising one unit per 20 frames), seen by a "Top" camera: the
 * 10,000-object specs' scene, generated here.
 */
export function crowdScene(count: number, frames: readonly number[]): string {
  const side = Math.ceil(Math.sqrt(count));
  const objects = Array.from({ length: count }, (_, i) => {
    const x = (i % side) - side / 2, z = Math.floor(i / side) - side / 2;
    return {
      name: `obj${i}`, parent: null, mesh: 'Cube', matrix: translation(x, 0, z, 0.4),
      keyframes: frames.map((frame) => ({ frame, matrix: translation(x, frame / 20, z, 0.4) })),
    };
  });
  return JSON.stringify({
    format: 'inbetween-scene', version: 1, name: 'Crowd',
    timeline: { fps: 24, start: 0, end: 40, interpolation: 'polar-slerp' },
    objects,
    cameras: [{ name: 'Top', matrix: [1, 0, 0, 0, 0, 0.6, 0.8, 0, 0, -0.8, 0.6, 0, 0, 90, 70, 1], fovY: 50, near: 0.1, far: 400 }],
  });
}

/** Serves `scene` (an object or text) at test-scenes/NAME and opens the studio on it with ?scene=. */
export async function openScene(page: Page, scene: Record<string, unknown> | string, name = 'test.json'): Promise<void> {
  const body = typeof scene === 'string' ? scene : JSON.stringify(scene);
  await page.route(`**/test-scenes/${name}`, (route) => route.fulfill({ status: 200, contentType: 'application/json', body }));
  await page.goto(`/?scene=test-scenes/${name}`);
  await waitReady(page);
}

/** Waits until the studio has drawn its first frame (`timeout` for pages that open big scenes). */
export async function waitReady(page: Page, timeout?: number): Promise<void> {
  await expect(page.locator('body[data-ready=true]')).toBeAttached({ timeout });
}

/** Waits until the page shows `frame`: the current-frame read-out and the frame the viewport last drew. */
export async function expectFrame(page: Page, frame: number): Promise<void> {
  await expect(page.getByTestId('current-frame')).toHaveText(String(frame));
  await expect(page.locator('canvas#viewport')).toHaveAttribute('data-frame', String(frame));
}

/** The frames of the visible keyframe markers (selected object), sorted. */
export async function markerFrames(page: Page): Promise<number[]> {
  const frames = await page.getByTestId('keyframe-marker').evaluateAll((els) => els.map((e) => Number(e.getAttribute('data-frame'))));
  return frames.sort((a, b) => a - b);
}

/** Waits until the keyframe markers (selected object) sit at exactly `frames`. */
export async function expectMarkers(page: Page, frames: number[]): Promise<void> {
  await expect.poll(() => markerFrames(page), { message: 'keyframe markers' }).toEqual([...frames].sort((a, b) => a - b));
}

/**
 * Runs `action` and waits until the viewport has drawn after it (the action must ask for a
 * redraw). The count is taken two animation frames after earlier input, so a redraw that
 * input asked for is not mistaken for the action's. Needs a running clock.
 */
export async function drawnAfter(page: Page, action: () => Promise<void>): Promise<void> {
  const canvas = page.locator('canvas#viewport');
  const before = await page.evaluate(() => new Promise<number>((done) => {
    requestAnimationFrame(() => requestAnimationFrame(() => done(Number(document.getElementById('viewport')!.dataset.draws))));
  }));
  await action();
  await expect.poll(async () => Number(await canvas.getAttribute('data-draws')), { message: 'the viewport should redraw' })
    .toBeGreaterThan(before);
}

/** Selects an object through the outliner. */
export async function selectObject(page: Page, name: string): Promise<void> {
  await page.locator(`[data-testid=object-item][data-name="${name}"] > .row`).click();
  await expect(page.locator(`[data-testid=object-item][data-name="${name}"]`)).toHaveAttribute('aria-selected', 'true');
}

/** Decoded RGBA pixels of a PNG (8-bit, non-interlaced, colour type 2 or 6, as Chromium writes them). */
export function decodePng(png: Buffer): { width: number; height: number; data: Uint8Array } {
  let pos = 8;
  let width = 0, height = 0, type = 6;
  const idat: Buffer[] = [];
  while (pos < png.length) {
    const len = png.readUInt32BE(pos);
    const kind = png.toString('ascii', pos + 4, pos + 8);
    const body = png.subarray(pos + 8, pos + 8 + len);
    if (kind === 'IHDR') {
      width = body.readUInt32BE(0);
      height = body.readUInt32BE(4);
      type = body[9];
      if (body[8] !== 8 || body[12] !== 0 || (type !== 2 && type !== 6)) throw new Error('unsupported PNG');
    } else if (kind === 'IDAT') idat.push(body);
    pos += 12 + len;
  }
  const bpp = type === 6 ? 4 : 3;
  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * bpp;
  const out = new Uint8Array(width * height * 4);
  const prev = new Uint8Array(stride), line = new Uint8Array(stride);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)];
    for (let i = 0; i < stride; i++) {
      const x = raw[y * (stride + 1) + 1 + i];
      const a = i >= bpp ? line[i - bpp] : 0, b = prev[i], c = i >= bpp ? prev[i - bpp] : 0;
      const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
      const pred = filter === 0 ? 0 : filter === 1 ? a : filter === 2 ? b : filter === 3 ? (a + b) >> 1 : pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      line[i] = (x + pred) & 255;
    }
    for (let xPix = 0; xPix < width; xPix++) {
      for (let k = 0; k < 4; k++) out[(y * width + xPix) * 4 + k] = k < bpp ? line[xPix * bpp + k] : 255;
    }
    prev.set(line);
  }
  return { width, height, data: out };
}

/** How many pixels differ by more than `tolerance` in any channel. */
export function pixelDifference(a: Uint8Array, b: Uint8Array, tolerance = 2): number {
  let count = 0;
  for (let i = 0; i < a.length; i += 4) {
    for (let k = 0; k < 3; k++) {
      if (Math.abs(a[i + k] - b[i + k]) > tolerance) {
        count++;
        break;
      }
    }
  }
  return count;
}

/** A scene camera as testScene() writes it. */
export interface TestCamera {
  matrix: number[];
  fovY: number;
}

/** Page coordinates of world point `p` seen by `camera` (rigid camera-to-world) in canvas#viewport. */
export async function projectToPage(page: Page, camera: TestCamera, p: readonly number[]): Promise<{ x: number; y: number }> {
  const box = (await page.locator('canvas#viewport').boundingBox())!;
  const m = camera.matrix;
  const d = [p[0] - m[12], p[1] - m[13], p[2] - m[14]];
  // camera space = R^T (p - t): dot with the camera's axes (columns 0, 1, 2)
  const cx = d[0] * m[0] + d[1] * m[1] + d[2] * m[2];
  const cy = d[0] * m[4] + d[1] * m[5] + d[2] * m[6];
  const cz = d[0] * m[8] + d[1] * m[9] + d[2] * m[10];
  const f = 1 / Math.tan((camera.fovY * Math.PI) / 360);
  const aspect = box.width / box.height;
  const ndcX = (f / aspect) * (cx / -cz);
  const ndcY = f * (cy / -cz);
  return { x: box.x + ((ndcX + 1) / 2) * box.width, y: box.y + ((1 - ndcY) / 2) * box.height };
}

/** A PNG of the viewport canvas's drawing buffer (read back from WebGL; overlays are not in it). */
export async function canvasShot(page: Page): Promise<Buffer> {
  const url = await page.evaluate(() => new Promise<string>((done) => {
    // two frames later, so a redraw asked for by the last input has happened
    requestAnimationFrame(() => requestAnimationFrame(() => done((document.getElementById('viewport') as HTMLCanvasElement).toDataURL('image/png'))));
  }));
  return Buffer.from(url.slice(url.indexOf(',') + 1), 'base64');
}

/** Resolves once the viewport shows something other than `before`. */
export async function expectCanvasChange(page: Page, before: Buffer): Promise<Buffer> {
  let after = before;
  await expect.poll(async () => {
    after = await canvasShot(page);
    return after.equals(before);
  }, { message: 'the viewport should change' }).toBe(false);
  return after;
}
