// Regression: the selection outline must leave nothing behind when the
// selected object moves. The outline mask is cleared only around the
// selection's screen rectangle; stale mask just outside it once drew a streak
// of the old silhouette. The same frame reached two ways must look the same.
import { expectFrame, test, expect } from './fixtures';
import type { Page } from '@playwright/test';

const SCENE = {
  format: 'inbetween-scene',
  version: 1,
  name: 'Outline test',
  timeline: { fps: 24, start: 0, end: 20 },
  objects: [
    {
      name: 'Box', parent: null, mesh: 'Cube', matrix: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -3, 0.5, 0, 1],
      keyframes: [
        { frame: 0, matrix: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -3, 0.5, 0, 1] },
        { frame: 20, matrix: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 3, 0.5, 0, 1] },
      ],
    },
  ],
  cameras: [{ name: 'Main', matrix: [1, 0, 0, 0, 0, 0.8, -0.6, 0, 0, 0.6, 0.8, 0, 0, 6, 8, 1], fovY: 45, near: 0.1, far: 100 }],
};

async function open(page: Page): Promise<void> {
  await page.route('**/outline-test.json', (route) => route.fulfill({ contentType: 'application/json', body: JSON.stringify(SCENE) }));
  await page.goto('/?scene=outline-test.json');
  await expect(page.locator('body[data-ready=true]')).toBeAttached();
}

async function select(page: Page): Promise<void> {
  const item = page.locator('[data-testid=object-item][data-name="Box"]');
  await item.click();
  await expect(item).toHaveAttribute('aria-selected', 'true');
}

/** Steps with `]` from frame 0 (where the page opens) to `frame`. */
async function stepTo(page: Page, frame: number): Promise<void> {
  await page.locator('canvas#viewport').hover({ position: { x: 5, y: 5 } });
  await expectFrame(page, 0);
  for (let f = 0; f < frame; f++) await page.keyboard.press(']');
  await expectFrame(page, frame);
}

async function canvasImage(page: Page): Promise<Buffer> {
  await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
  return page.locator('canvas#viewport').screenshot();
}

test('moving a selected object leaves no trace of its old outline', async ({ page, browser }) => {
  await open(page);
  await select(page);
  await stepTo(page, 10);
  const afterMoving = await canvasImage(page);

  const fresh = await browser.newPage({ viewport: page.viewportSize() ?? undefined });
  await open(fresh);
  await stepTo(fresh, 10);
  await select(fresh);
  const selectedThere = await canvasImage(fresh);
  await fresh.close();

  expect(afterMoving.equals(selectedThere), 'frame 10 differs depending on where the selection was drawn before').toBe(true);
});
