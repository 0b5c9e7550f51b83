// The dope sheet at 10,000 objects: it holds DOM rows only for the rows in
// view (in outliner order) and, in them, the keys; a wheel scroll to the end
// shows the last objects' rows and drops the first ones; a click on a key
// selects exactly that key and Escape clears it. Behaviour only: nothing here
// measures speed (bench/scale.bench.ts does).
import { crowdScene, expect, test } from './fixtures';

const COUNT = 10_000;

/** A crowd of COUNT cubes in a grid, three keys each (generated here). */
const crowd = () => crowdScene(COUNT, [0, 20, 40]);

test.describe.configure({ timeout: 420_000 });

test('at 10,000 objects the dope sheet holds only the rows in view, scrolls to the last object and selects a key', async ({ page }) => {
  const body = crowd();
  await page.route('**/test-scenes/crowd.json', (route) => route.fulfill({ status: 200, contentType: 'application/json', body }));
  await page.goto('/?scene=test-scenes/crowd.json');
  await expect(page.getByTestId('outliner')).toHaveAttribute('data-count', String(COUNT), { timeout: 300_000 });
  await expect(page.locator('body[data-ready=true]')).toBeAttached({ timeout: 300_000 });

  await page.getByTestId('dopesheet-toggle').click();
  const rows = page.getByTestId('dopesheet-row');
  await expect(rows.first()).toHaveAttribute('data-name', 'obj0');
  await expect(page.locator('[data-testid=dopesheet-key][data-name=obj0]')).toHaveCount(3);
  const names = () => rows.evaluateAll((els) => els.map((e) => e.getAttribute('data-name')));
  // Only the rows in view (the 250 px panel shows about ten), in outliner order, each with its three keys.
  const first = await names();
  expect(first.length).toBeGreaterThan(3);
  expect(first.length).toBeLessThan(40);
  expect(first).toEqual(first.map((_, k) => `obj${k}`));
  expect(await page.getByTestId('dopesheet-key').count()).toBe(3 * first.length);

  // A wheel scroll to the end: the last objects' rows, in order, and no first row.
  const box = (await page.locator('[data-testid=dopesheet] .ds-scroll').boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  const last = page.locator('[data-testid=dopesheet-row][data-name=obj9999]');
  for (let i = 0; i < 10 && !(await last.isVisible()); i++) await page.mouse.wheel(0, 400_000);
  await expect(last).toBeVisible();
  await expect(page.locator('[data-testid=dopesheet-row][data-name=obj0]')).toHaveCount(0);
  await expect.poll(async () => {
    const shown = await names();
    const end = Number(shown[shown.length - 1]?.slice(3));
    return shown.length < 40 && shown.every((n, k) => n === `obj${end - shown.length + 1 + k}`) && end;
  }).toBe(COUNT - 1);
  expect(await page.getByTestId('dopesheet-key').count()).toBeLessThan(120);

  // A click on one of the last object's keys selects that key alone; Escape clears it.
  await page.locator('[data-testid=dopesheet-key][data-name=obj9999][data-frame="20"]').click();
  await expect(page.locator('[data-testid=dopesheet-key][aria-selected=true]')).toHaveCount(1);
  await expect(page.locator('[data-testid=dopesheet-key][data-name=obj9999][data-frame="20"]')).toHaveAttribute('aria-selected', 'true');
  await page.keyboard.press('Escape');
  await expect(page.locator('[data-testid=dopesheet-key][aria-selected=true]')).toHaveCount(0);
});
