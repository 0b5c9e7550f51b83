// Seeing interpolation in the studio: the ghosts, motion path, compare and
// speed toggles (buttons and keys), the compare panes, the speed plot's data
// per mode, and golden screenshots of each view, on a small scene served by
// the test: a box turning 90° about y every 10 frames while it moves from
// x = -3 through (0, -2) in z to x = 3, a corner the modes round differently.
import { expectFrame, test, expect } from './fixtures';
import type { Page } from '@playwright/test';

function ry(deg: number, x: number, z = 0): number[] {
  const c = Math.cos((deg * Math.PI) / 180), s = Math.sin((deg * Math.PI) / 180);
  return [c, 0, -s, 0, 0, 1, 0, 0, s, 0, c, 0, x, 0.5, z, 1].map((v) => Math.round(v * 1e12) / 1e12);
}

const SCENE = {
  format: 'inbetween-scene',
  version: 1,
  name: 'Viz test',
  timeline: { fps: 24, start: 0, end: 20, interpolation: 'polar-slerp' },
  objects: [
    { name: 'Floor', parent: null, mesh: 'Plane', matrix: [6, 0, 0, 0, 0, 1, 0, 0, 0, 0, 6, 0, 0, 0, 0, 1] },
    {
      name: 'Box', parent: null, mesh: 'Cube', matrix: ry(0, -3),
      keyframes: [{ frame: 0, matrix: ry(0, -3) }, { frame: 10, matrix: ry(90, 0, -2) }, { frame: 20, matrix: ry(180, 3) }],
    },
  ],
  cameras: [{ name: 'Main', matrix: [1, 0, 0, 0, 0, 0.8, -0.6, 0, 0, 0.6, 0.8, 0, 0, 6, 8, 1], fovY: 45, near: 0.1, far: 100 }],
};

async function open(page: Page): Promise<void> {
  await page.setViewportSize({ width: 1280, height: 800 });
  await page.route('**/viz-test.json', (route) => route.fulfill({ contentType: 'application/json', body: JSON.stringify(SCENE) }));
  await page.goto('/?scene=viz-test.json');
  await expect(page.locator('body[data-ready=true]')).toBeAttached();
  await page.locator('[data-testid=object-item][data-name="Box"]').click();
  await expect(page.locator('[data-testid=object-item][data-name="Box"]')).toHaveAttribute('aria-selected', 'true');
}

const plot = (page: Page) => page.getByTestId('speed-plot');

test('each toggle flips aria-pressed, by button and by key', async ({ page }) => {
  await open(page);
  for (const [id, key] of [['ghosts', 'h'], ['motion-path', 'j'], ['compare', 'c'], ['speed-toggle', 'k']] as const) {
    const b = page.getByTestId(id);
    await expect(b).toHaveAttribute('aria-pressed', 'false');
    await b.click();
    await expect(b).toHaveAttribute('aria-pressed', 'true');
    await page.keyboard.press(key);
    await expect(b).toHaveAttribute('aria-pressed', 'false');
  }
});

test('the help overlay lists the view keys', async ({ page }) => {
  await open(page);
  await page.keyboard.press('?');
  const help = page.getByTestId('help');
  await expect(help).toBeVisible();
  await expect(help).toContainText('ghosts');
  await expect(help).toContainText('motion path');
  await expect(help).toContainText('compare');
  await expect(help).toContainText('speed plot');
});

test('compare view: one labelled pane per mode', async ({ page }) => {
  await open(page);
  await expect(page.getByTestId('compare-pane')).toHaveCount(0);
  await page.getByTestId('compare').click();
  const panes = page.getByTestId('compare-pane');
  await expect(panes).toHaveCount(3);
  await expect.poll(() => panes.evaluateAll((els) => els.map((e) => e.getAttribute('data-mode'))))
    .toEqual(['linear-matrix', 'polar-slerp', 'catmull-rom']);
  await expect(panes.nth(1)).toContainText('polar-slerp');
  await page.getByTestId('compare').click();
  await expect(panes).toHaveCount(0);
});

test('speed plot: 9°/frame under polar-slerp, a hump under linear-matrix, one line per mode in compare', async ({ page }) => {
  await open(page);
  await expect(plot(page)).toBeHidden();
  await page.getByTestId('speed-toggle').click();
  await expect(plot(page)).toBeVisible();
  await expect(plot(page)).toHaveAttribute('data-modes', 'polar-slerp');
  await expect(plot(page)).toHaveAttribute('data-peak-angular', '9');
  // |(3, 0, -2)| = 3.6056 units in 10 frames
  await expect(plot(page)).toHaveAttribute('data-peak-linear', '0.36');
  const before = await plot(page).screenshot();
  await page.getByTestId('interpolation').selectOption('linear-matrix');
  await expect(plot(page)).toHaveAttribute('data-modes', 'linear-matrix');
  await expect(plot(page)).toHaveAttribute('data-peak-angular', '11.31');
  await expect.poll(async () => (await plot(page).screenshot()).equals(before), { message: 'the plot redraws' }).toBe(false);
  await page.getByTestId('compare').click();
  await expect(plot(page)).toHaveAttribute('data-modes', 'linear-matrix polar-slerp catmull-rom');
});

test('posing updates the path and the plot live, as if the pose were keyed', async ({ page }) => {
  await open(page);
  await page.getByTestId('speed-toggle').click();
  await page.getByTestId('motion-path').click();
  for (let i = 0; i < 5; i++) await page.keyboard.press(']');
  await expectFrame(page, 5);
  await expect(plot(page)).toHaveAttribute('data-peak-linear', '0.36');
  const before = await page.locator('canvas#viewport').screenshot();
  // Lift the box from y = 0.5 to 2.5 at frame 5, unkeyed: each half of the first
  // segment becomes |(1.5, ±2, -1)| = 2.6926 units in 5 frames.
  const y = page.getByLabel('Translation y');
  await y.fill('2.5');
  await y.press('Enter');
  await expect(plot(page)).toHaveAttribute('data-peak-linear', '0.54');
  await expect.poll(async () => (await page.locator('canvas#viewport').screenshot()).equals(before), { message: 'the path redraws' })
    .toBe(false);
  // Leaving the frame drops the unkeyed pose: back to the keyed motion.
  await page.getByRole('button', { name: 'Next frame' }).click();
  await expect(page.getByTestId('current-frame')).toHaveText('6');
  await expect(plot(page)).toHaveAttribute('data-peak-linear', '0.36');
});

test('golden: ghosts', async ({ page }) => {
  await open(page);
  await page.getByTestId('ghosts').click();
  for (let i = 0; i < 5; i++) await page.keyboard.press(']');
  await expectFrame(page, 5);
  await expect(page).toHaveScreenshot('studio-ghosts.png');
});

test('golden: motion path and speed plot', async ({ page }) => {
  await open(page);
  await page.getByTestId('motion-path').click();
  await page.getByTestId('speed-toggle').click();
  for (let i = 0; i < 7; i++) await page.keyboard.press(']');
  await expectFrame(page, 7);
  await expect(page).toHaveScreenshot('studio-path.png');
});

test('golden: compare view with paths, ghosts and the plot', async ({ page }) => {
  await open(page);
  await page.getByTestId('compare').click();
  await page.getByTestId('motion-path').click();
  await page.getByTestId('ghosts').click();
  await page.getByTestId('speed-toggle').click();
  for (let i = 0; i < 5; i++) await page.keyboard.press(']');
  await expectFrame(page, 5);
  await expect(page.getByTestId('compare-pane')).toHaveCount(3);
  await expect(page).toHaveScreenshot('studio-compare.png');
});
