// The studio's start-up (src/main.ts, src/render/gpuwake.ts): a worker wakes
// the GPU process (its first WebGL2 context waits for it, off the page's main
// thread) and the studio is built only once it answers, on the viewport
// canvas whose context the page made then; without that worker (none can
// start, no OffscreenCanvas) the studio starts at once, and a ?scene= start
// scene still opens through the parse worker either way.
import type { Page } from '@playwright/test';
import { expect, openScene, test, testScene, waitReady } from './fixtures';

/** Holds the gpu-wake worker's answer until the test calls window.__wake.release() (the page's handler is kept, the real message dropped). */
const HOLD_WAKE = `
(() => {
  const Real = window.Worker;
  window.__wake = { started: 0, release: () => { throw new Error('no gpu-wake worker'); } };
  window.Worker = class extends Real {
    constructor(url, options) {
      super(url, options);
      if (options?.name !== 'gpu-wake') return;
      window.__wake.started++;
      let handler = null;
      Object.defineProperty(this, 'onmessage', { configurable: true, get: () => handler, set: (f) => { handler = f; } });
      window.__wake.release = () => handler(new MessageEvent('message', { data: true }));
    }
  };
})();`;

/** Makes the gpu-wake worker impossible to start (the constructor throws for it). */
const NO_WAKE_WORKER = `
(() => {
  const Real = window.Worker;
  window.Worker = class extends Real {
    constructor(url, options) {
      if (options?.name === 'gpu-wake') throw new Error('no workers for you');
      super(url, options);
    }
  };
})();`;

const built = (page: Page) => page.getByTestId('outliner').count();

test('the studio is built once the GPU-wake worker answers, on a viewport canvas with a WebGL2 context', async ({ page }) => {
  await page.addInitScript(HOLD_WAKE);
  await page.goto('/');
  await expect.poll(() => page.evaluate(() => (window as unknown as { __wake: { started: number } }).__wake.started)).toBe(1);
  // Held: the page has no studio yet (and nothing else waits on a timer for it).
  await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
  expect(await built(page)).toBe(0);
  await expect(page.locator('canvas#viewport')).toHaveCount(0);
  await page.evaluate(() => (window as unknown as { __wake: { release(): void } }).__wake.release());
  await waitReady(page);
  await expect(page.getByTestId('scene-name')).toHaveText('Robot walk');
  expect(await page.evaluate(() => {
    const canvas = document.querySelector('canvas#viewport') as HTMLCanvasElement;
    const gl = canvas.getContext('webgl2'); // the context the page made: the same object, its attributes kept
    return { webgl2: gl instanceof WebGL2RenderingContext, preserve: gl?.getContextAttributes()?.preserveDrawingBuffer, alpha: gl?.getContextAttributes()?.alpha };
  })).toEqual({ webgl2: true, preserve: true, alpha: false });
});

test('a ?scene= start scene is fetched by the parse worker while the GPU wakes: it opens once the studio is built', async ({ page }) => {
  await page.addInitScript(HOLD_WAKE);
  const scene = testScene({ name: 'While the GPU wakes' });
  await page.route('**/test-scenes/wake.json', (route) => route.fulfill({ status: 200, contentType: 'application/json', body: JSON.stringify(scene) }));
  const fetched = page.waitForRequest('**/test-scenes/wake.json');
  await page.goto('/?scene=test-scenes/wake.json');
  await fetched; // requested before the studio exists
  expect(await built(page)).toBe(0);
  await page.evaluate(() => (window as unknown as { __wake: { release(): void } }).__wake.release());
  await waitReady(page);
  await expect(page.getByTestId('scene-name')).toHaveText('While the GPU wakes');
});

test('without a GPU-wake worker the studio starts at once and opens a ?scene= start scene', async ({ page }) => {
  await page.addInitScript(NO_WAKE_WORKER);
  await openScene(page, testScene({ name: 'No wake worker' }), 'nowake.json');
  await expect(page.getByTestId('scene-name')).toHaveText('No wake worker');
});

test('without OffscreenCanvas the studio starts at once', async ({ page }) => {
  await page.addInitScript('delete window.OffscreenCanvas;');
  await page.goto('/');
  await waitReady(page);
  await expect(page.getByTestId('scene-name')).toHaveText('Robot walk');
});
