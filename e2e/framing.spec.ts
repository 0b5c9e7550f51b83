// Framing in the real page: `.` / the Frame button fit the selection and `,`
// / the All button fit the whole scene into the viewport; the compare view
// frames every pane for its own (tall) aspect, so the selection is inside
// each pane over its whole motion, on the robot and shear examples. To see
// the selected object in the pixels, the test serves the example with that
// one object in a probe colour (pure magenta) no other object has.
import type { Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { canvasShot, decodePng, expect, openScene, selectObject, test } from './fixtures';

/** The example's text with `object` drawn in magenta (same motion, cameras and lights). */
function probeScene(file: string, object: string): string {
  const scene = JSON.parse(readFileSync(join(import.meta.dirname, '../public/scenes', file), 'utf8'));
  scene.materials.push({ name: 'Probe', color: [1, 0, 1], shininess: 1 });
  const o = scene.objects.find((x: { name: string }) => x.name === object);
  o.material = 'Probe';
  return JSON.stringify(scene);
}

interface Rect { x0: number; x1: number; y0: number; y1: number }

/** Bounding rectangles (canvas pixels) of the magenta pixels in each of `panes` equal columns; null for a column without any. */
async function probeRects(page: Page, panes: number): Promise<(Rect & { count: number } | null)[]> {
  const { width, height, data } = decodePng(await canvasShot(page));
  const rects: (Rect & { count: number } | null)[] = Array.from({ length: panes }, () => null);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const i = 4 * (y * width + x), r = data[i], g = data[i + 1], b = data[i + 2];
      if (!(r > 60 && b > 60 && g < 0.45 * Math.min(r, b))) continue;
      const p = Math.min(panes - 1, Math.floor((x * panes) / width));
      const q = rects[p] ??= { x0: x, x1: x, y0: y, y1: y, count: 0 };
      q.x0 = Math.min(q.x0, x); q.x1 = Math.max(q.x1, x); q.y0 = Math.min(q.y0, y); q.y1 = Math.max(q.y1, y);
      q.count++;
    }
  }
  return rects;
}

/** Problems with the probe object in each pane: missing, too small or touching a pane edge (empty: it is well inside every pane). */
async function paneProblems(page: Page, panes: number): Promise<string[]> {
  const { width, height } = decodePng(await canvasShot(page));
  const rects = await probeRects(page, panes);
  const problems: string[] = [];
  rects.forEach((r, p) => {
    const left = Math.round((p * width) / panes), right = Math.round(((p + 1) * width) / panes) - 1;
    if (!r) problems.push(`pane ${p}: not shown`);
    else {
      if (r.count <= 50) problems.push(`pane ${p}: only ${r.count} pixels`);
      if (r.x0 <= left + 1 || r.x1 >= right - 1 || r.y0 <= 1 || r.y1 >= height - 2) {
        problems.push(`pane ${p}: touches an edge (x ${r.x0}..${r.x1} of ${left}..${right}, y ${r.y0}..${r.y1} of 0..${height - 1})`);
      }
    }
  });
  return problems;
}

/** Every pane shows the probe object, clear of the pane's edges. */
async function expectInsidePanes(page: Page, panes: number): Promise<void> {
  expect(await paneProblems(page, panes)).toEqual([]);
}

async function goToFrame(page: Page, frame: number): Promise<void> {
  await page.keyboard.press('Home');
  for (let i = 0; i < frame; i++) await page.keyboard.press(']');
  await expect(page.getByTestId('current-frame')).toHaveText(String(frame));
}

for (const [file, object, frames] of [['robot.json', 'Left arm', [0, 30, 66, 96]], ['shear.json', 'Shear box', [0, 32, 64]], ['shear.json', 'Stretch ball', [40]]] as const) {
  test(`compare view on ${file}: ${object} is inside every pane at frames ${frames.join(', ')}`, async ({ page }) => {
    await openScene(page, probeScene(file, object), `probe-${file}`);
    await selectObject(page, object);
    const opened = await canvasShot(page);
    await page.keyboard.press('c');
    await expect(page.getByTestId('compare-pane')).toHaveCount(3);
    for (const f of frames) {
      await goToFrame(page, f);
      await expectInsidePanes(page, 3);
    }
    // closing the compare view gives the view back as it was
    await page.keyboard.press('c');
    await expect(page.getByTestId('compare-pane')).toHaveCount(0);
    await goToFrame(page, 0);
    await expect.poll(async () => (await canvasShot(page)).equals(opened)).toBe(true);
  });
}

test('frame selected (.) and the Frame button: the selection over its motion fills the view', async ({ page }) => {
  await openScene(page, probeScene('robot.json', 'Head'), 'probe-robot.json');
  await page.keyboard.press('.');
  await expect(page.getByTestId('status')).toContainText('Select an object first');
  await selectObject(page, 'Head');
  await page.keyboard.press('.');
  await expect(page.getByTestId('status')).toHaveText('Framed Head');
  // over its motion (the whole walk), the head stays inside the view and its path spans most of it
  const { width, height } = decodePng(await canvasShot(page));
  const seen = { x0: width, x1: 0, y0: height, y1: 0 };
  for (const f of [0, 48, 96]) {
    await goToFrame(page, f);
    await expectInsidePanes(page, 1);
    const r = (await probeRects(page, 1))[0]!;
    seen.x0 = Math.min(seen.x0, r.x0); seen.x1 = Math.max(seen.x1, r.x1);
    seen.y0 = Math.min(seen.y0, r.y0); seen.y1 = Math.max(seen.y1, r.y1);
  }
  expect(Math.max((seen.x1 - seen.x0) / width, (seen.y1 - seen.y0) / height)).toBeGreaterThan(0.6);
  // zoomed in far, the head leaves the view; the Frame button brings it back
  const box = (await page.locator('canvas#viewport').boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  for (let i = 0; i < 6; i++) await page.mouse.wheel(0, -400);
  await expect.poll(async () => (await paneProblems(page, 1)).length).toBeGreaterThan(0);
  await page.getByTestId('frame-selected').click();
  await expect.poll(async () => paneProblems(page, 1)).toEqual([]);
});

test('frame all (,) and the All button: the whole scene, floor corners included, is inside the view', async ({ page }) => {
  await openScene(page, probeScene('robot.json', 'Floor'), 'probe-robot.json');
  await page.keyboard.press('g'); // no grid lines out to the edges
  const edgesClear = async () => {
    const { width, height } = decodePng(await canvasShot(page));
    const r = (await probeRects(page, 1))[0]!;
    return r.x0 > 1 && r.y0 > 1 && r.x1 < width - 2 && r.y1 < height - 2;
  };
  expect(await edgesClear(), 'the scene camera shows only part of the floor').toBe(false);
  await page.keyboard.press(',');
  await expect(page.getByTestId('status')).toHaveText('Framed the whole scene');
  await expect.poll(edgesClear).toBe(true);
  await page.keyboard.press('=');
  await expect.poll(edgesClear).toBe(false);
  await page.getByTestId('frame-all').click();
  await expect.poll(edgesClear).toBe(true);
});

test('the help overlay lists the framing keys', async ({ page }) => {
  await openScene(page, probeScene('robot.json', 'Head'), 'probe-robot.json');
  await page.keyboard.press('?');
  const help = page.getByTestId('help');
  await expect(help).toContainText('frame the selection');
  await expect(help).toContainText('frame the whole scene');
});
