// Keeping the user's work (design.md 3.11) in the real page and the real
// IndexedDB: big scenes survive an edit and a reload, the undo history comes
// back, each tab keeps its own session, and a failing store raises a warning
// that stays until a write succeeds.
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname } from 'node:path';
import type { Page } from '@playwright/test';
import { expect, markerFrames, openScene, rotationY, selectObject, test, testScene, waitReady } from './fixtures';

/** Waits until the autosave has stored everything (the toolbar says "Saved"). */
async function autosaved(page: Page): Promise<void> {
  await expect(page.getByTestId('autosave-state')).toHaveAttribute('data-state', 'saved');
}

/** A scene of `objects` cubes with `keys` keys each (full-precision rotations, so the text is big). */
function bigScene(objects: number, keys: number): string {
  const objs = [];
  for (let i = 0; i < objects; i++) {
    const keyframes = [];
    for (let k = 0; k < keys; k++) keyframes.push({ frame: 2 * k, matrix: rotationY(k * 7.3 + i, (i % 20) - 10, 0.5 + Math.floor(i / 20) * 0.01, -(k % 9) * 0.37) });
    objs.push({ name: `Cube ${i}`, parent: null, mesh: 'Cube', matrix: keyframes[0].matrix, keyframes });
  }
  return JSON.stringify({ ...testScene({ name: `Big ${objects}x${keys}` }), timeline: { fps: 24, start: 0, end: 2 * keys, interpolation: 'polar-slerp' }, objects: objs });
}

/** Makes every IndexedDB put throw QuotaExceededError while `window.failAutosave` is true. */
async function makeStoreFailable(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const put = IDBObjectStore.prototype.put;
    IDBObjectStore.prototype.put = function (this: IDBObjectStore, ...args: Parameters<IDBObjectStore['put']>) {
      if ((window as unknown as { failAutosave?: boolean }).failAutosave) throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
      return put.apply(this, args);
    };
  });
}

/** What kind of value the stored sessions' base records are ('blob', 'string', or a list when they differ). */
function storedBase(page: Page): Promise<string> {
  return page.evaluate(() => new Promise<string>((done, fail) => {
    const open = indexedDB.open('inbetween');
    open.onerror = () => fail(open.error);
    open.onsuccess = () => {
      const store = open.result.transaction('records').objectStore('records');
      const keys = store.getAllKeys(), values = store.getAll();
      values.onsuccess = () => {
        const kinds = new Set(values.result.filter((_, i) => (keys.result[i] as string[])[1] === 'base').map((v) => (v instanceof Blob ? 'blob' : typeof v)));
        open.result.close();
        done([...kinds].join(','));
      };
    };
  }));
}

async function openBig(page: Page, text: string, path: string): Promise<void> {
  mkdirSync(dirname(path), { recursive: true });
  writeFileSync(path, text);
  await page.getByTestId('open-file').setInputFiles(path);
}

for (const [objects, keys, mb] of [[400, 130, 7], [400, 1100, 60]] as const) {
  test(`a ${mb} MB scene survives an edit and a reload, undo history included`, async ({ page }, info) => {
    test.setTimeout(420_000);
    const text = bigScene(objects, keys);
    expect(text.length).toBeGreaterThan(mb * 1e6);
    await page.goto('/');
    await waitReady(page);
    await openBig(page, text, info.outputPath('big.json'));
    await expect(page.getByTestId('scene-name')).toHaveText(`Big ${objects}x${keys}`, { timeout: 300_000 }); // a hang guard: opening 60 MB took over 60 s at load 39
    await selectObject(page, 'Cube 3');
    await page.keyboard.press(']');
    await expect(page.getByTestId('current-frame')).toHaveText('1');
    await page.keyboard.press('n');
    await expect(page.locator('[data-testid=keyframe-marker][data-frame="1"]')).toBeAttached();
    await autosaved(page);
    expect(await storedBase(page)).toBe('blob'); // a big file's text is stored as a Blob, never copied on the page
    await page.reload();
    await waitReady(page, 120_000);
    await expect(page.getByTestId('scene-name')).toHaveText(`Big ${objects}x${keys}`);
    await expect(page.getByTestId('status')).toContainText('Restored');
    await expect(page.getByTestId('current-frame')).toHaveText('1');
    await expect(page.locator('[data-testid=object-item][data-name="Cube 3"]')).toHaveAttribute('aria-selected', 'true');
    await expect(page.locator('[data-testid=keyframe-marker][data-frame="1"]')).toBeAttached();
    await expect(page.getByTestId('keyframe-marker')).toHaveCount(keys + 1);
    await page.keyboard.press('Control+z');
    await expect(page.locator('[data-testid=keyframe-marker][data-frame="1"]')).toHaveCount(0);
    await autosaved(page);
    await page.reload();
    await waitReady(page, 120_000);
    await expect(page.getByTestId('scene-name')).toHaveText(`Big ${objects}x${keys}`);
    await expect(page.getByTestId('keyframe-marker')).toHaveCount(keys);
    await page.keyboard.press('Control+Shift+z');
    await expect(page.locator('[data-testid=keyframe-marker][data-frame="1"]')).toBeAttached();
  });
}

test('after a reload the undo history, an unkeyed pose and the mode come back', async ({ page }) => {
  await openScene(page, testScene({ name: 'History' }), 'history.json');
  await autosaved(page); // the open's write is stored before the page goes
  await page.goto('/'); // the tab's session now holds the scene; a plain load restores it
  await waitReady(page);
  await expect(page.getByTestId('scene-name')).toHaveText('History');
  await selectObject(page, 'Box');
  await page.getByTestId('interpolation').selectOption('catmull-rom');
  for (let i = 0; i < 5; i++) await page.keyboard.press(']');
  await expect(page.getByTestId('current-frame')).toHaveText('5');
  await page.keyboard.press('n');
  await expect(page.locator('[data-testid=keyframe-marker][data-frame="5"]')).toBeAttached();
  await autosaved(page);
  await page.reload();
  await waitReady(page);
  await expect(page.getByTestId('interpolation')).toHaveValue('catmull-rom');
  await expect(page.getByTestId('undo')).toBeEnabled();
  await page.keyboard.press('Control+z');
  await expect(page.locator('[data-testid=keyframe-marker][data-frame="5"]')).toHaveCount(0);
  await page.keyboard.press('Control+z');
  await expect(page.getByTestId('interpolation')).toHaveValue('polar-slerp');
  await expect(page.getByTestId('undo')).toBeDisabled();
});

test('each tab keeps its own session; a new tab opens the example while both are open', async ({ page, context }) => {
  test.setTimeout(180_000);
  await openScene(page, testScene({ name: 'Scene A' }), 'a.json');
  await autosaved(page);
  const b = await context.newPage();
  await b.goto('/');
  await waitReady(b);
  await expect(b.getByTestId('scene-name')).toHaveText(/^Robot/);
  await b.getByTestId('open-file').setInputFiles({ name: 'b.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(testScene({ name: 'Scene B' }))) });
  await expect(b.getByTestId('scene-name')).toHaveText('Scene B');
  await autosaved(b);
  await page.goto('/');
  await waitReady(page);
  await expect(page.getByTestId('scene-name')).toHaveText('Scene A');
  await b.reload();
  await waitReady(b);
  await expect(b.getByTestId('scene-name')).toHaveText('Scene B');
  const c = await context.newPage();
  await c.goto('/');
  await waitReady(c);
  await expect(c.getByTestId('scene-name')).toHaveText(/^Robot/);
  await autosaved(c);
  await c.close();
  // closing a tab leaves its work for the next new tab: the newest session no open tab holds
  await selectObject(b, 'Box');
  await b.keyboard.press('n');
  await autosaved(b);
  await b.close();
  const d = await context.newPage();
  await d.goto('/');
  await waitReady(d);
  await expect(d.getByTestId('scene-name')).toHaveText('Scene B');
  await expect(d.getByTestId('status')).toContainText('closed tab');
});

test('a failing store shows a warning that stays until a write succeeds', async ({ page }) => {
  await makeStoreFailable(page);
  await openScene(page, testScene({ name: 'Fragile' }), 'fragile.json');
  await autosaved(page);
  const warning = page.getByTestId('autosave-warning');
  await expect(warning).toBeHidden();
  await page.evaluate(() => { (window as unknown as { failAutosave: boolean }).failAutosave = true; });
  await selectObject(page, 'Box');
  await page.keyboard.press(']');
  await page.keyboard.press('n');
  await expect(warning).toBeVisible();
  await expect(warning).toContainText('Autosave failed: The quota has been exceeded.');
  await expect(page.getByTestId('autosave-state')).toHaveAttribute('data-state', 'failed');
  // other messages do not hide it
  await page.keyboard.press(']');
  await page.keyboard.press('n');
  await expect(page.getByTestId('status')).toContainText('Keyed Box at frame 2');
  await expect(warning).toBeVisible();
  // the store works again: the next write succeeds, the warning goes, and nothing was lost
  await page.evaluate(() => { (window as unknown as { failAutosave: boolean }).failAutosave = false; });
  await page.keyboard.press(']');
  await page.keyboard.press('n');
  await autosaved(page);
  await expect(warning).toBeHidden();
  await page.goto('/');
  await waitReady(page);
  await expect(page.getByTestId('scene-name')).toHaveText('Fragile');
  await selectObject(page, 'Box');
  expect(await markerFrames(page)).toEqual([0, 1, 2, 3, 10, 20]);
});

test('a file save also clears the warning; a later failure raises it again', async ({ page }) => {
  await makeStoreFailable(page);
  await openScene(page, testScene({ name: 'Fragile' }), 'fragile.json');
  await autosaved(page);
  await page.evaluate(() => { (window as unknown as { failAutosave: boolean }).failAutosave = true; });
  await selectObject(page, 'Box');
  await page.keyboard.press('n');
  const warning = page.getByTestId('autosave-warning');
  await expect(warning).toBeVisible();
  const download = page.waitForEvent('download');
  await warning.getByRole('button', { name: 'Save file…' }).click();
  expect((await download).suggestedFilename()).toBe('Fragile.json');
  await expect(warning).toBeHidden();
  await page.keyboard.press(']');
  await page.keyboard.press('n');
  await expect(warning).toBeVisible();
});
