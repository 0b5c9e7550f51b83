// A selection change redraws without repacking the scene's instances (the
// renderer keeps the pack and re-sends only the changed selection flags,
// instances.ts packItems): whatever path led to a selection, the viewport must
// show exactly what a fresh page with that selection shows, the pick must
// still find the object under the pointer, and a moved object must be drawn
// where it now is.
import type { Page } from '@playwright/test';
import { canvasShot, expect, expectFrame, openScene, projectToPage, selectObject, test, testScene, translation } from './fixtures';

const CAMERA = { name: 'Front', matrix: [1, 0, 0, 0, 0, 0.9578, -0.2873, 0, 0, 0.2873, 0.9578, 0, 0, 3.5, 9, 1], fovY: 45, near: 0.1, far: 100 };
const SCENE = testScene({
  objects: ['A', 'B', 'C', 'D'].map((name, i) => ({
    name, parent: null, mesh: i % 2 ? 'Sphere' : 'Cube', material: i % 2 ? 'Blue' : 'Red', matrix: translation(3 * i - 4.5, 0.5, 0),
    keyframes: [{ frame: 0, matrix: translation(3 * i - 4.5, 0.5, 0) }, { frame: 10, matrix: translation(3 * i - 4.5, 2, -1) }],
  })),
  cameras: [CAMERA],
});

async function fresh(page: Page): Promise<Page> {
  const other = await page.context().browser()!.newPage({ viewport: page.viewportSize() ?? undefined });
  await openScene(other, SCENE);
  return other;
}

/** Steps with `]` from frame 0 to `frame` (the pointer over the viewport's corner, away from the timeline strip). */
async function stepTo(page: Page, frame: number): Promise<void> {
  await page.locator('canvas#viewport').hover({ position: { x: 5, y: 5 } });
  for (let f = 0; f < frame; f++) await page.keyboard.press(']');
  await expectFrame(page, frame);
}

test('after several selection changes the viewport shows what a fresh page with that selection shows', async ({ page }) => {
  await openScene(page, SCENE);
  const unselected = await canvasShot(page);
  for (const name of ['A', 'D', 'B', 'C']) await selectObject(page, name);
  const afterClicks = await canvasShot(page);
  expect(afterClicks.equals(unselected), 'the selection shows').toBe(false);

  // The reference is a full repack: C selected, then a step away and back (every world moves twice).
  const other = await fresh(page);
  await selectObject(other, 'C');
  await stepTo(other, 1);
  await other.keyboard.press('[');
  await expectFrame(other, 0);
  const repacked = await canvasShot(other);
  await other.close();
  expect(afterClicks.equals(repacked), 'C selected after A, D, B looks like C selected and fully redrawn').toBe(true);
});

test('a pick after selection changes finds the object under the pointer; moved objects draw where they are', async ({ page }) => {
  await openScene(page, SCENE);
  await selectObject(page, 'A');
  await selectObject(page, 'B');
  await stepTo(page, 10); // every world moves, the selection stays
  const at = await projectToPage(page, CAMERA, [3 * 3 - 4.5, 2, -1]);
  await page.mouse.click(at.x, at.y, { button: 'right' });
  await expect(page.locator('[data-testid=object-item][data-name="D"]')).toHaveAttribute('aria-selected', 'true');
  await expect(page.locator('[data-testid=object-item][data-name="B"]')).toHaveAttribute('aria-selected', 'false');
  const picked = await canvasShot(page);

  const other = await fresh(page);
  await stepTo(other, 10);
  await selectObject(other, 'D');
  const direct = await canvasShot(other);
  await other.close();
  expect(picked.equals(direct), 'frame 10 with D picked looks like D selected there at once').toBe(true);
});

test('an object posed in the inspector (its instance alone re-sent) draws as a fresh page with it keyed there', async ({ page }) => {
  await openScene(page, SCENE);
  await selectObject(page, 'B');
  const tx = page.getByLabel('Translation x');
  await tx.fill('0.25');
  await tx.press('Enter');
  await expect(page.getByTestId('key-state')).toContainText(/unkeyed|pose/i);
  await page.locator('canvas#viewport').hover({ position: { x: 5, y: 5 } });
  const posed = await canvasShot(page); // two frames after the pose's redraw was asked for

  // The reference: B keyed at x = 0.25 on frame 0 in the file, drawn by a fresh page's full pack.
  const keyed = structuredClone(SCENE);
  const b = (keyed.objects as { matrix: number[]; keyframes: { matrix: number[] }[] }[])[1];
  b.matrix = b.keyframes[0].matrix = translation(0.25, 0.5, 0);
  const other = await page.context().browser()!.newPage({ viewport: page.viewportSize() ?? undefined });
  await openScene(other, keyed);
  await selectObject(other, 'B');
  await other.locator('canvas#viewport').hover({ position: { x: 5, y: 5 } });
  const direct = await canvasShot(other);
  await other.close();
  expect(posed.equals(direct), 'B posed at x = 0.25 looks like B keyed there').toBe(true);
});
