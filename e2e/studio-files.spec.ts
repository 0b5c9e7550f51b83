// Files and state: drag-and-drop, the file chooser, saving (compared with the
// canonical text), bad files (error shown, scene kept), autosave across a
// reload, the example menu, ?scene=, and names from files staying text.
import type { JSHandle, Page } from '@playwright/test';
import { formatErrors, parseScene, serializeScene } from '../src/scene';
import { expect, markerFrames, openScene, selectObject, test, testScene, translation, waitReady } from './fixtures';

/** The canonical text of a scene, as loading and re-serialising it gives. */
function canonical(text: string, name = 'test.json'): string {
  const r = parseScene(text, name);
  if (!r.ok) throw new Error(formatErrors(name, r.errors).join('\n'));
  return serializeScene(r.scene);
}

async function fileTransfer(page: Page, text: string, name: string): Promise<JSHandle<DataTransfer>> {
  return page.evaluateHandle(([t, n]) => {
    const dt = new DataTransfer();
    dt.items.add(new File([t], n, { type: 'application/json' }));
    return dt;
  }, [text, name] as const);
}

async function drop(page: Page, text: string, name: string): Promise<void> {
  const dataTransfer = await fileTransfer(page, text, name);
  await page.dispatchEvent('body', 'dragenter', { dataTransfer });
  await expect(page.getByTestId('drop-highlight')).toBeVisible();
  await page.dispatchEvent('body', 'dragover', { dataTransfer });
  await page.dispatchEvent('body', 'drop', { dataTransfer });
  await expect(page.getByTestId('drop-highlight')).toBeHidden();
}

async function download(page: Page, how: () => Promise<void>): Promise<{ name: string; text: string }> {
  const pending = page.waitForEvent('download');
  await how();
  const d = await pending;
  const stream = await d.createReadStream();
  const chunks: Buffer[] = [];
  for await (const chunk of stream) chunks.push(chunk as Buffer);
  return { name: d.suggestedFilename(), text: Buffer.concat(chunks).toString('utf8') };
}

const objectNames = (page: Page) => page.getByTestId('object-item').evaluateAll((els) => els.map((e) => e.getAttribute('data-name')));

test('a dropped file opens, with a highlight while dragging', async ({ page }) => {
  await page.goto('/');
  await waitReady(page);
  await expect(page.getByTestId('scene-name')).toHaveText('Robot walk');
  await drop(page, JSON.stringify(testScene({ name: 'Dropped' })), 'dropped.json');
  await expect(page.getByTestId('scene-name')).toHaveText('Dropped');
  expect(await objectNames(page)).toEqual(['Box', 'Ball']);
  await expect(page.getByTestId('error')).toBeHidden();
});

test('save downloads <name>.json in canonical form, with the edits, identical when saved twice', async ({ page }) => {
  const text = JSON.stringify(testScene());
  await openScene(page, text);
  const first = await download(page, () => page.getByTestId('save').click());
  expect(first.name).toBe('Test.json');
  expect(first.text).toBe(canonical(text));
  const second = await download(page, () => page.keyboard.press('F4'));
  expect(second.text).toBe(first.text);
  await selectObject(page, 'Box');
  for (let i = 0; i < 4; i++) await page.keyboard.press(']');
  await page.keyboard.press('n');
  await page.getByTestId('interpolation').selectOption('catmull-rom');
  const edited = await download(page, () => page.keyboard.press('Control+s'));
  const saved = JSON.parse(edited.text);
  expect(saved.timeline.interpolation).toBe('catmull-rom');
  expect(saved.objects[0].keyframes.map((k: { frame: number }) => k.frame)).toEqual([0, 4, 10, 20]);
  expect(edited.text).toBe(canonical(edited.text, 'Test.json'));
});

test('the file chooser (Open, F3) opens a file', async ({ page }) => {
  await page.goto('/');
  await waitReady(page);
  const chooser = page.waitForEvent('filechooser');
  await page.getByTestId('open').click();
  await (await chooser).setFiles({ name: 'chosen.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(testScene({ name: 'Chosen' }))) });
  await expect(page.getByTestId('scene-name')).toHaveText('Chosen');
});

test('a bad file shows the validator\'s messages and leaves the scene untouched', async ({ page }) => {
  await openScene(page, testScene());
  await selectObject(page, 'Box');
  await page.keyboard.press(']');
  const bad = testScene({ name: 'Bad' }) as { objects: { matrix: number[] }[] };
  bad.objects[0].matrix = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0];
  const badText = JSON.stringify(bad);
  await drop(page, badText, 'bad.json');
  const r = parseScene(badText, 'bad.json');
  expect(r.ok).toBe(false);
  const lines = formatErrors('bad.json', r.ok ? [] : r.errors);
  const error = page.getByTestId('error');
  await expect(error).toBeVisible();
  await expect(error).toHaveAttribute('role', 'alert');
  for (const line of lines) await expect(error).toContainText(line);
  await expect(error).toContainText('bad.json: objects[0].matrix:');
  await expect(page.getByTestId('scene-name')).toHaveText('Test');
  await expect(page.getByTestId('current-frame')).toHaveText('1');
  await expect(page.locator('[data-testid=object-item][data-name=Box]')).toHaveAttribute('aria-selected', 'true');
  expect(await markerFrames(page)).toEqual([0, 10, 20]);

  await drop(page, '{ "format": "inbetween-scene", oops', 'broken.json');
  await expect(error).toContainText('broken.json: (root): not valid JSON');
  await expect(page.getByTestId('scene-name')).toHaveText('Test');
  await page.getByRole('button', { name: 'Dismiss the error' }).click();
  await expect(error).toBeHidden();
});

test('a reload restores the autosave (scene, frame, selection); the examples menu goes back to an example', async ({ page }) => {
  await page.goto('/');
  await waitReady(page);
  await drop(page, JSON.stringify(testScene({ name: 'Session' })), 'session.json');
  await selectObject(page, 'Box');
  for (let i = 0; i < 7; i++) await page.keyboard.press(']');
  await page.keyboard.press('n');
  await expect(page.locator('[data-testid=keyframe-marker][data-frame="7"]')).toBeAttached();
  await expect(page.getByTestId('autosave-state')).toHaveAttribute('data-state', 'saved');
  await page.reload();
  await waitReady(page);
  await expect(page.getByTestId('scene-name')).toHaveText('Session');
  await expect(page.getByTestId('current-frame')).toHaveText('7');
  await expect(page.locator('[data-testid=object-item][data-name=Box]')).toHaveAttribute('aria-selected', 'true');
  expect(await markerFrames(page)).toEqual([0, 7, 10, 20]);
  await expect(page.getByTestId('status')).toContainText('Restored');

  const examples = page.getByTestId('examples');
  await expect(examples.locator('option')).toHaveCount(7);
  await examples.selectOption({ label: 'Solar system' });
  await expect(page.getByTestId('scene-name')).toHaveText('Solar system');
  await expect(page.getByTestId('autosave-state')).toHaveAttribute('data-state', 'saved');
  await page.reload();
  await waitReady(page);
  await expect(page.getByTestId('scene-name')).toHaveText('Solar system');
  await expect(page.getByTestId('current-frame')).toHaveText('0');
});

test('?scene= opens that scene; a missing one reports and falls back to the default example', async ({ page }) => {
  await page.goto('/?scene=scenes/shear.json');
  await waitReady(page);
  await expect(page.getByTestId('scene-name')).toHaveText('Shear and stretch');
  await page.goto('/?scene=scenes/nope.json');
  await waitReady(page);
  await expect(page.getByTestId('error')).toContainText('scenes/nope.json: could not load');
  await expect(page.getByTestId('scene-name')).toHaveText('Robot walk');
});

test('a hostile object name stays text', async ({ page }) => {
  const hostile = '<img src=x onerror=alert(1)>';
  page.on('dialog', (d) => {
    void d.dismiss();
    throw new Error(`a dialog opened: ${d.message()}`);
  });
  const scene = testScene({ name: `<b>${hostile}</b>` }) as { objects: { name: string; parent: string | null; matrix: number[] }[] };
  scene.objects[0].name = hostile;
  scene.objects[1].parent = hostile;
  scene.objects[1].matrix = translation(0, 1, 0);
  await openScene(page, scene);
  const item = page.locator('[data-testid=object-item]').first();
  await expect(item).toHaveAttribute('data-name', hostile);
  await expect(item.locator('> .row .name')).toHaveText(hostile);
  await item.locator('> .row').click();
  await expect(page.getByTestId('inspector').locator('.object-name')).toHaveText(hostile);
  await expect(page.getByTestId('scene-name')).toHaveText(`<b>${hostile}</b>`);
  expect(await page.locator('img, b').count()).toBe(0);
  await expect(page).toHaveTitle(`<b>${hostile}</b> — Inbetween`);
});
