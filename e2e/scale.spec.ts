// A 10,000-object scene in the studio: it opens (parsed on a worker), the
// virtualized outliner reports every object and shows later rows on scroll,
// a far object can be selected, keyed with `n` and the key undone. Behaviour
// only: nothing here measures speed (bench/scale.bench.ts does).
import { crowdScene, expect, test } from './fixtures';

const COUNT = 10_000;

/** A crowd of COUNT cubes in a grid, two keys each; about 10 MB of JSON (generated here). */
const crowd = () => crowdScene(COUNT, [0, 20]);

test.describe.configure({ timeout: 420_000 });

test('a 10,000-object scene opens; the outliner scrolls, selects a far object, keys it and undoes', async ({ page }) => {
  const body = crowd();
  await page.route('**/test-scenes/crowd.json', (route) => route.fulfill({ status: 200, contentType: 'application/json', body }));
  await page.goto('/?scene=test-scenes/crowd.json');
  await expect(page.getByTestId('scene-name')).toHaveText('Crowd', { timeout: 300_000 });
  await expect(page.locator('body[data-ready=true]')).toBeAttached({ timeout: 300_000 });
  const outliner = page.getByTestId('outliner');
  await expect(outliner).toHaveAttribute('data-count', String(COUNT));
  // Only the rows in view exist.
  expect(await page.getByTestId('object-item').count()).toBeLessThan(200);
  await expect(page.locator('[data-testid=object-item][data-name=obj0]')).toBeVisible();

  // Scrolling to the end shows the last rows.
  const scroller = outliner.locator('.tree-scroll');
  const box = (await scroller.boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  for (let i = 0; i < 10 && !(await page.locator('[data-testid=object-item][data-name=obj9999]').isVisible()); i++) {
    await page.mouse.wheel(0, 400_000);
  }
  const last = page.locator('[data-testid=object-item][data-name=obj9999]');
  await expect(last).toBeVisible();
  await expect(page.locator('[data-testid=object-item][data-name=obj0]')).toHaveCount(0);

  // Selecting a far object.
  const far = page.locator('[data-testid=object-item][data-name=obj9990]');
  await far.locator('.row').click();
  await expect(far).toHaveAttribute('aria-selected', 'true');
  await expect(page.locator('[data-testid=object-item][aria-selected=true]')).toHaveCount(1);
  await expect(page.getByTestId('inspector')).toContainText('obj9990');
  await expect.poll(async () => (await page.getByTestId('keyframe-marker').evaluateAll((els) => els.map((e) => e.getAttribute('data-frame')))).sort()).toEqual(['0', '20']);

  // `n` keys it at frame 5, Ctrl+Z takes the key away again.
  for (let i = 0; i < 5; i++) await page.keyboard.press(']');
  await expect(page.getByTestId('current-frame')).toHaveText('5');
  await page.keyboard.press('n');
  await expect(page.locator('[data-testid=keyframe-marker][data-frame="5"]')).toHaveCount(1);
  await page.keyboard.press('Control+z');
  await expect(page.locator('[data-testid=keyframe-marker][data-frame="5"]')).toHaveCount(0);
  await expect(page.getByTestId('keyframe-marker')).toHaveCount(2);

  // Back to the top: the first rows come back.
  await page.mouse.wheel(0, -400_000);
  await expect(page.locator('[data-testid=object-item][data-name=obj0]')).toBeVisible();
});

test('a broken big file leaves the open scene as it was and names the problem', async ({ page }) => {
  const good = crowd();
  const bad = good.replace('"name":"obj5000","parent":null,"mesh":"Cube","matrix":[', '"name":"obj5000","parent":null,"mesh":"Cube","matrix":[1,');
  await page.route('**/test-scenes/crowd.json', (route) => route.fulfill({ status: 200, contentType: 'application/json', body: good }));
  await page.goto('/?scene=test-scenes/crowd.json');
  await expect(page.getByTestId('outliner')).toHaveAttribute('data-count', String(COUNT), { timeout: 300_000 });
  await page.getByTestId('open-file').setInputFiles({ name: 'broken.json', mimeType: 'application/json', buffer: Buffer.from(bad) });
  await expect(page.getByTestId('error')).toContainText('broken.json: objects[5000].matrix', { timeout: 300_000 });
  await expect(page.getByTestId('scene-name')).toHaveText('Crowd');
  await expect(page.getByTestId('outliner')).toHaveAttribute('data-count', String(COUNT));
});
