// The graph editor (design.md 3.10) in the real page: toggled by its button and
// `b`; a bouncing ball timed with ease-in on the fall and ease-out on the rise
// through the preset select; a handle dragged with real pointer events (live,
// one undoable edit on release); typed numbers checked; undo; the saved file
// carries the eases; the speed plot changes with the ease; a golden picture.
import type { Page } from '@playwright/test';
import { expect, expectFrame, openScene, selectObject, test, translation } from './fixtures';

/** A ball falling from y = 4 to the floor at frame 10 and back up at 20. */
const SCENE = {
  format: 'inbetween-scene',
  version: 1,
  name: 'Bounce',
  timeline: { fps: 24, start: 0, end: 20, interpolation: 'polar-slerp' },
  objects: [
    { name: 'Floor', parent: null, mesh: 'Plane', matrix: [8, 0, 0, 0, 0, 1, 0, 0, 0, 0, 8, 0, 0, 0, 0, 1] },
    {
      name: 'Ball', parent: null, mesh: 'Sphere', matrix: translation(0, 4.5, 0),
      keyframes: [{ frame: 0, matrix: translation(0, 4.5, 0) }, { frame: 10, matrix: translation(0, 0.5, 0) }, { frame: 20, matrix: translation(0, 4.5, 0) }],
    },
  ],
  cameras: [{ name: 'Main', matrix: [1, 0, 0, 0, 0, 0.9578, -0.2873, 0, 0, 0.2873, 0.9578, 0, 0, 3.5, 11, 1], fovY: 45, near: 0.1, far: 100 }],
};

async function download(page: Page, how: () => Promise<void>): Promise<string> {
  const pending = page.waitForEvent('download');
  await how();
  const d = await pending;
  const chunks: Buffer[] = [];
  for await (const chunk of await d.createReadStream()) chunks.push(chunk as Buffer);
  return Buffer.concat(chunks).toString('utf8');
}

/** The eases of the Ball's keys in a saved file (undefined: linear). */
function eases(text: string): unknown[] {
  const scene = JSON.parse(text) as { objects: { name: string; keyframes: { ease?: unknown }[] }[] };
  return scene.objects.find((o) => o.name === 'Ball')!.keyframes.map((k) => k.ease);
}

const handle = (page: Page, frame: number, which: 1 | 2) => page.locator(`[data-testid=ease-handle][data-frame="${frame}"][data-which="${which}"]`);

async function openGraph(page: Page): Promise<void> {
  await openScene(page, SCENE, 'bounce.json');
  await selectObject(page, 'Ball');
  await page.getByTestId('graph-toggle').click();
  await expect(page.getByTestId('graph-toggle')).toHaveAttribute('aria-pressed', 'true');
  await expect(page.getByTestId('graph-editor')).toBeVisible();
  await expect(page.getByTestId('ease-handle')).toHaveCount(4);
}

test.use({ pageClock: true });

test('the toggle and its key show and hide the editor; the help lists the key', async ({ page }) => {
  await openScene(page, SCENE, 'bounce.json');
  const toggle = page.getByTestId('graph-toggle');
  await expect(toggle).toHaveAttribute('aria-pressed', 'false');
  await expect(page.getByTestId('graph-editor')).toHaveCount(0); // not loaded before the first toggle
  await page.keyboard.press('b');
  await expect(toggle).toHaveAttribute('aria-pressed', 'true');
  await expect(page.getByTestId('graph-editor')).toBeVisible();
  await expect(page.getByTestId('ease-preset')).toBeDisabled(); // nothing selected
  await selectObject(page, 'Ball');
  await expect(page.getByTestId('ease-preset')).toBeEnabled();
  await page.keyboard.press('b');
  await expect(toggle).toHaveAttribute('aria-pressed', 'false');
  await expect(page.getByTestId('graph-editor')).toBeHidden();
  await page.keyboard.press('?');
  await expect(page.getByTestId('help')).toContainText('graph editor');
});

test('a bouncing ball: ease-in on the fall, ease-out on the rise, undo, save reads them back; the speed plot follows', async ({ page }) => {
  await openGraph(page);
  await page.getByTestId('speed-toggle').click();
  const plot = page.getByTestId('speed-plot');
  // linear: 4 units in 10 frames
  await expect(plot).toHaveAttribute('data-peak-linear', '0.4');
  const preset = page.getByTestId('ease-preset');
  await expect(preset).toHaveValue('linear');
  await expect(page.getByTestId('ease-target')).toContainText('key 0');
  await preset.selectOption('ease-in');
  await expect(preset).toHaveValue('ease-in');
  // ease-in ends fast: the last frame of the fall covers 4 x (1 - ease-in(0.9)) = 0.6423 units
  await expect(plot).toHaveAttribute('data-peak-linear', '0.64');
  for (let i = 0; i < 10; i++) await page.keyboard.press(']');
  await expectFrame(page, 10);
  await expect(page.getByTestId('ease-target')).toContainText('key 10');
  await expect(preset).toHaveValue('linear');
  await preset.selectOption('ease-out');
  await expect(preset).toHaveValue('ease-out');
  // the rise starts fast as the fall ended: 4 x ease-out(0.1) = 0.6423 units in its first frame
  await expect(plot).toHaveAttribute('data-peak-linear', '0.64');
  let saved = await download(page, () => page.getByTestId('save').click());
  expect(JSON.parse(saved).version).toBe(2);
  expect(eases(saved)).toEqual(['ease-in', 'ease-out', undefined]);
  await page.keyboard.press('Control+z');
  await expect(preset).toHaveValue('linear');
  saved = await download(page, () => page.getByTestId('save').click());
  expect(eases(saved)).toEqual(['ease-in', undefined, undefined]);
  await page.keyboard.press('Control+z');
  await expect(plot).toHaveAttribute('data-peak-linear', '0.4');
  saved = await download(page, () => page.getByTestId('save').click());
  expect(JSON.parse(saved).version).toBe(1);
});

test('dragging a handle: live preview, one edit on release, clamped to x in [0, 1]; undo restores', async ({ page }) => {
  await openGraph(page);
  await page.getByTestId('speed-toggle').click();
  const plot = page.getByTestId('speed-plot');
  await expect(plot).toHaveAttribute('data-peak-linear', '0.4');
  const h = handle(page, 0, 1);
  const box = (await h.boundingBox())!;
  const end = (await handle(page, 0, 2).boundingBox())!;
  const x = box.x + box.width / 2, y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  // toward the segment's start and far below: x clamps to 0, y to the lane's pointer value
  await page.mouse.move(x - 400, y + 8, { steps: 4 });
  await expect(page.getByTestId('ease-preset')).toHaveValue('custom');
  await expect(page.getByTestId('ease-x1')).toHaveValue('0');
  await expect(plot).not.toHaveAttribute('data-peak-linear', '0.4'); // live: the plot follows before release
  await page.mouse.up();
  await expect(page.getByRole('button', { name: 'Undo' })).toHaveAttribute('title', /ease cubic-bezier\(0, -?[\d.]+, 0\.667, 0\.667\) on Ball at 0/);
  const saved = await download(page, () => page.getByTestId('save').click());
  const e = eases(saved)[0] as number[];
  expect(e[0]).toBe(0);
  expect(e[1]).toBeLessThan(1 / 3);
  expect(e.slice(2)).toEqual([0.667, 0.667]);
  // the second handle: dragged right past the segment's end, x clamps to 1
  const h2 = handle(page, 0, 2);
  const b2 = (await h2.boundingBox())!;
  expect(b2.x).toBeCloseTo(end.x, 0);
  await page.mouse.move(b2.x + b2.width / 2, b2.y + b2.height / 2);
  await page.mouse.down();
  await page.mouse.move(b2.x + 2000, b2.y + b2.height / 2, { steps: 3 });
  await page.mouse.up();
  await expect(page.getByTestId('ease-x2')).toHaveValue('1');
  await page.keyboard.press('Control+z');
  await expect(page.getByTestId('ease-x2')).toHaveValue('0.667');
  await page.keyboard.press('Control+z');
  await expect(page.getByTestId('ease-preset')).toHaveValue('linear');
  await expect(plot).toHaveAttribute('data-peak-linear', '0.4');
});

test('Escape during a drag puts the ease back and records nothing', async ({ page }) => {
  await openGraph(page);
  const b = (await handle(page, 10, 2).boundingBox())!;
  await page.mouse.move(b.x + b.width / 2, b.y + b.height / 2);
  await page.mouse.down();
  await page.mouse.move(b.x - 30, b.y + 30, { steps: 2 });
  await page.keyboard.press('Escape');
  await page.mouse.up();
  const saved = await download(page, () => page.getByTestId('save').click());
  expect(eases(saved)).toEqual([undefined, undefined, undefined]);
  await expect(page.getByRole('button', { name: 'Undo' })).toBeDisabled();
});

test('typed numbers: a curve with overshoot applies; x outside [0, 1] is refused with a message', async ({ page }) => {
  await openGraph(page);
  const x1 = page.getByTestId('ease-x1');
  await x1.fill('1.5');
  await x1.press('Enter');
  await expect(x1).toHaveAttribute('aria-invalid', 'true');
  await expect(page.getByTestId('ease-message')).toContainText('x1 must be between 0 and 1, got 1.5');
  await expect(page.getByTestId('ease-preset')).toHaveValue('linear');
  await x1.fill('0.3');
  const y1 = page.getByTestId('ease-y1');
  await y1.fill('-0.4');
  const y2 = page.getByTestId('ease-y2');
  await y2.fill('1.5');
  await y2.press('Enter');
  await expect(page.getByTestId('ease-message')).toHaveText('');
  await expect(page.getByTestId('ease-preset')).toHaveValue('custom');
  const saved = await download(page, () => page.getByTestId('save').click());
  expect(eases(saved)[0]).toEqual([0.3, -0.4, 0.667, 1.5]);
});

test('zoom and pan in time move the handles; Fit brings them back', async ({ page }) => {
  await openGraph(page);
  const h = handle(page, 10, 1);
  const before = (await h.boundingBox())!;
  await page.getByTestId('graph-zoom-in').click();
  await expect.poll(async () => (await h.boundingBox())!.x).not.toBeCloseTo(before.x, 0);
  const canvas = page.getByTestId('graph-canvas');
  const c = (await canvas.boundingBox())!;
  await page.mouse.move(c.x + c.width / 2, c.y + 30);
  await page.mouse.wheel(0, 300); // zoom out about the pointer
  await page.getByTestId('graph-fit').click();
  await expect.poll(async () => (await h.boundingBox())!.x).toBeCloseTo(before.x, 0);
  // a click on the canvas goes to that frame
  const k0 = (await handle(page, 10, 1).boundingBox())!;
  await page.mouse.click(c.x + c.width - 12, c.y + 30);
  await expect(page.getByTestId('current-frame')).toHaveText('20');
  expect(k0.x).toBeGreaterThan(c.x);
});

test('golden: the graph editor of the bouncing ball, eased in and out', async ({ page }) => {
  await openGraph(page);
  await page.getByTestId('ease-preset').selectOption('ease-in');
  for (let i = 0; i < 10; i++) await page.keyboard.press(']');
  await expectFrame(page, 10);
  await page.getByTestId('ease-preset').selectOption('ease-out');
  await expect(page.getByTestId('ease-preset')).toHaveValue('ease-out');
  await expect(page.getByTestId('graph-editor')).toHaveScreenshot('graph-editor.png');
});
