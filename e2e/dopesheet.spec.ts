// The dope sheet (design.md 3.9) with real pointer and key events in the real
// page: selection gestures, drag move and Ctrl+drag scale (each undone), the
// scale input, Delete and its refusal, copy / paste through the system
// clipboard and a bad clipboard, the play range / loop / speed controls
// (saved in the file as version 2, undone), [ / ] and Home / End inside the
// play range, playback under page.clock, an ease preset for the selected
// keys, and
// a golden screenshot.
import type { Page } from '@playwright/test';
import { expect, openScene, selectObject, test, testScene, translation } from './fixtures';

const scene = testScene({
  objects: [
    { name: 'Box', parent: null, mesh: 'Cube', material: 'Red', matrix: translation(0, 0.5, 0),
      keyframes: [{ frame: 0, matrix: translation(-2, 0.5, 0) }, { frame: 10, matrix: translation(0, 1.5, 0) }, { frame: 20, matrix: translation(2, 0.5, 0) }] },
    { name: 'Ball', parent: 'Box', mesh: 'Sphere', material: 'Blue', matrix: translation(0, 1.2, 0, 0.5) },
    { name: 'Arm', parent: null, mesh: 'Cylinder', material: 'Blue', matrix: translation(1, 0, 0),
      keyframes: [{ frame: 5, matrix: translation(1, 0, 0) }, { frame: 15, matrix: translation(1, 1, 0) }, { frame: 25, matrix: translation(1, 0, 0) }] },
  ],
});

const key = (page: Page, name: string, frame: number) => page.locator(`[data-testid=dopesheet-key][data-name="${name}"][data-frame="${frame}"]`);
const frames = async (page: Page, name: string) =>
  (await page.locator(`[data-testid=dopesheet-key][data-name="${name}"]`).evaluateAll((els) => els.map((e) => Number(e.getAttribute('data-frame'))))).sort((a, b) => a - b);
const selected = async (page: Page) =>
  (await page.locator('[data-testid=dopesheet-key][aria-selected=true]').evaluateAll((els) => els.map((e) => `${e.getAttribute('data-name')}@${e.getAttribute('data-frame')}`))).sort();
async function center(page: Page, name: string, frame: number) {
  // a redraw replaces key elements, so read the box until one is there
  let b: { x: number; y: number; width: number; height: number } | null = null;
  await expect.poll(async () => (b = await key(page, name, frame).boundingBox()) !== null).toBe(true);
  return { x: b!.x + b!.width / 2, y: b!.y + b!.height / 2 };
}
/** Pixels per frame on the dope sheet's axis, from two keys' positions. */
async function pxPerFrame(page: Page) {
  return ((await center(page, 'Box', 20)).x - (await center(page, 'Box', 0)).x) / 20;
}

test.beforeEach(async ({ page }) => {
  await openScene(page, scene);
  await page.keyboard.press('u');
  await expect(page.getByTestId('dopesheet')).toBeVisible();
  await expect(page.getByTestId('dopesheet-toggle')).toHaveAttribute('aria-pressed', 'true');
  await expect(key(page, 'Arm', 25)).toBeVisible();
});

test('rows in outliner order, every key a marker; the toggle and u close it', async ({ page }) => {
  await expect(page.getByTestId('dopesheet-row')).toHaveCount(3);
  await expect.poll(() => page.getByTestId('dopesheet-row').evaluateAll((els) => els.map((e) => e.getAttribute('data-name')))).toEqual(['Box', 'Ball', 'Arm']);
  await expect.poll(() => frames(page, 'Box')).toEqual([0, 10, 20]);
  await expect.poll(() => frames(page, 'Ball')).toEqual([0]);
  await expect.poll(() => frames(page, 'Arm')).toEqual([5, 15, 25]);
  await page.getByTestId('dopesheet-toggle').click();
  await expect(page.getByTestId('dopesheet')).toBeHidden();
  await expect(page.getByTestId('dopesheet-toggle')).toHaveAttribute('aria-pressed', 'false');
  await page.keyboard.press('u');
  await expect(page.getByTestId('dopesheet')).toBeVisible();
});

test('click, Shift+click, box (Shift adds), Ctrl+A and Escape select keys; the strip shows them', async ({ page }) => {
  await key(page, 'Box', 10).click();
  await expect.poll(() => selected(page)).toEqual(['Box@10']);
  await key(page, 'Arm', 15).click({ modifiers: ['Shift'] });
  await expect.poll(() => selected(page)).toEqual(['Arm@15', 'Box@10']);
  await key(page, 'Box', 10).click({ modifiers: ['Shift'] });
  await expect.poll(() => selected(page)).toEqual(['Arm@15']);
  await key(page, 'Box', 0).click();
  await expect.poll(() => selected(page)).toEqual(['Box@0']);
  // a box from left of Box@10 to right of Arm@15, across the three rows
  const a = await center(page, 'Box', 10), b = await center(page, 'Arm', 15);
  await page.mouse.move(a.x - 12, a.y - 8);
  await page.mouse.down();
  await page.mouse.move(b.x, b.y, { steps: 4 });
  await page.mouse.move(b.x + 12, b.y + 8, { steps: 2 });
  await page.mouse.up();
  await expect.poll(() => selected(page)).toEqual(['Arm@15', 'Box@10']);
  // Shift adds a box around Box@20
  const c = await center(page, 'Box', 20);
  await page.keyboard.down('Shift');
  await page.mouse.move(c.x - 8, c.y - 8);
  await page.mouse.down();
  await page.mouse.move(c.x + 8, c.y + 8, { steps: 3 });
  await page.mouse.up();
  await page.keyboard.up('Shift');
  await expect.poll(() => selected(page)).toEqual(['Arm@15', 'Box@10', 'Box@20']);
  await selectObject(page, 'Box');
  await expect(page.locator('[data-testid=keyframe-marker].selected')).toHaveCount(2);
  await page.keyboard.press('Control+a');
  await expect(page.locator('[data-testid=dopesheet-key][aria-selected=true]')).toHaveCount(7);
  await page.keyboard.press('Escape');
  await expect(page.locator('[data-testid=dopesheet-key][aria-selected=true]')).toHaveCount(0);
});

test('dragging moves every selected key by whole frames live, one undo; landing on a key replaces it', async ({ page }) => {
  await key(page, 'Box', 10).click();
  await key(page, 'Arm', 15).click({ modifiers: ['Shift'] });
  const ppf = await pxPerFrame(page);
  const from = await center(page, 'Box', 10);
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(from.x + 2 * ppf, from.y, { steps: 3 });
  await expect(key(page, 'Box', 12)).toBeVisible(); // live, before release
  await page.mouse.move(from.x + 3 * ppf, from.y, { steps: 2 });
  await page.mouse.up();
  await expect.poll(() => frames(page, 'Box')).toEqual([0, 13, 20]);
  await expect.poll(() => frames(page, 'Arm')).toEqual([5, 18, 25]);
  await expect.poll(() => selected(page)).toEqual(['Arm@18', 'Box@13']);
  await page.keyboard.press('Control+z');
  await expect.poll(() => frames(page, 'Box')).toEqual([0, 10, 20]);
  await expect.poll(() => frames(page, 'Arm')).toEqual([5, 15, 25]);
  // Box@10 onto Box@20: it replaces that key and the status line says so
  await key(page, 'Box', 10).click();
  const p = await center(page, 'Box', 10);
  await page.mouse.move(p.x, p.y);
  await page.mouse.down();
  await page.mouse.move(p.x + 10 * ppf, p.y, { steps: 5 });
  await page.mouse.up();
  await expect.poll(() => frames(page, 'Box')).toEqual([0, 20]);
  await expect(page.getByTestId('status')).toContainText('Replaced 1 key');
  await page.keyboard.press('Control+z');
  await expect.poll(() => frames(page, 'Box')).toEqual([0, 10, 20]);
});

test('Escape during a drag puts the keys back and records nothing', async ({ page }) => {
  await key(page, 'Box', 10).click();
  const ppf = await pxPerFrame(page);
  const p = await center(page, 'Box', 10);
  await page.mouse.move(p.x, p.y);
  await page.mouse.down();
  await page.mouse.move(p.x + 4 * ppf, p.y, { steps: 4 });
  await expect(key(page, 'Box', 14)).toBeVisible();
  await page.keyboard.press('Escape');
  await page.mouse.up();
  await expect.poll(() => frames(page, 'Box')).toEqual([0, 10, 20]);
  await expect(page.getByTestId('undo')).toBeDisabled();
});

test('scale about the current frame: the input (Enter) and Ctrl+drag, each undone', async ({ page }) => {
  await page.keyboard.press('Control+a');
  const scale = page.getByTestId('dopesheet-scale');
  await scale.fill('0.5');
  await scale.press('Enter');
  await expect.poll(() => frames(page, 'Box')).toEqual([0, 5, 10]);
  await expect.poll(() => frames(page, 'Arm')).toEqual([3, 8, 13]); // 2.5 -> 3, 7.5 -> 8, 12.5 -> 13
  await page.keyboard.press('Escape'); // leaves the field
  await page.keyboard.press('Control+z');
  await expect.poll(() => frames(page, 'Box')).toEqual([0, 10, 20]);
  // Ctrl+drag Box@20 to 25 with the current frame at 30: every selected key halves its distance to 30
  await page.keyboard.press('End');
  await page.keyboard.press('Control+a');
  const ppf = await pxPerFrame(page);
  const p = await center(page, 'Box', 20);
  await page.keyboard.down('Control');
  await page.mouse.move(p.x, p.y);
  await page.mouse.down();
  await page.mouse.move(p.x + 5 * ppf, p.y, { steps: 5 });
  await page.mouse.up();
  await page.keyboard.up('Control');
  await expect.poll(() => frames(page, 'Box')).toEqual([15, 20, 25]);
  await expect.poll(() => frames(page, 'Arm')).toEqual([18, 23, 28]); // 30 + round(-12.5) = 18, 30 + round(-7.5) = 23, 30 + round(-2.5) = 28
  await expect.poll(() => frames(page, 'Ball')).toEqual([15]);
  await page.keyboard.press('Control+z');
  await expect.poll(() => frames(page, 'Arm')).toEqual([5, 15, 25]);
  await expect.poll(() => frames(page, 'Box')).toEqual([0, 10, 20]);
});

test('Delete removes the selected keys; an object keeps its last key and says so', async ({ page }) => {
  await key(page, 'Box', 10).click();
  await key(page, 'Ball', 0).click({ modifiers: ['Shift'] });
  await page.keyboard.press('Delete');
  await expect.poll(() => frames(page, 'Box')).toEqual([0, 20]);
  await expect.poll(() => frames(page, 'Ball')).toEqual([0]);
  await expect(page.getByTestId('status')).toContainText('Ball kept its last key');
  await page.keyboard.press('Control+z');
  await expect.poll(() => frames(page, 'Box')).toEqual([0, 10, 20]);
});

test('Ctrl+C / Ctrl+V copy keys through the system clipboard and paste at the current frame; bad text changes nothing', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await key(page, 'Box', 10).click();
  await key(page, 'Box', 20).click({ modifiers: ['Shift'] });
  await page.keyboard.press('Control+c');
  await expect(page.getByTestId('status')).toContainText('Copied 2 keys');
  const text = await page.evaluate(() => navigator.clipboard.readText());
  expect(JSON.parse(text)).toMatchObject({ format: 'inbetween-keys', version: 1, keys: [{ object: 'Box', frame: 0 }, { object: 'Box', frame: 10 }] });
  for (let k = 0; k < 5; k++) await page.keyboard.press(']'); // frame 5
  await expect(page.getByTestId('current-frame')).toHaveText('5');
  await page.keyboard.press('Control+v');
  await expect.poll(() => frames(page, 'Box')).toEqual([0, 5, 10, 15, 20]);
  await page.keyboard.press('Control+z');
  await expect.poll(() => frames(page, 'Box')).toEqual([0, 10, 20]);
  // one object's keys go onto the selected object
  await selectObject(page, 'Ball');
  await page.keyboard.press('Control+v');
  await expect.poll(() => frames(page, 'Ball')).toEqual([0, 5, 15]);
  await page.keyboard.press('Control+z');
  await expect.poll(() => frames(page, 'Ball')).toEqual([0]);
  await page.evaluate(() => navigator.clipboard.writeText('hello, not keys'));
  await page.keyboard.press('Control+v');
  await expect(page.getByTestId('status')).toContainText('does not hold Inbetween keys');
  await expect.poll(() => frames(page, 'Ball')).toEqual([0]);
  await expect.poll(() => frames(page, 'Box')).toEqual([0, 10, 20]);
});

test('play range, loop mode and speed: undoable, saved as version 2, played under page.clock', async ({ page }) => {
  await page.clock.install({ time: new Date('2026-01-01T00:00:00Z') });
  await openScene(page, scene);
  await page.clock.pauseAt(new Date('2026-01-01T01:00:00Z')); // from here time moves only by runFor
  await page.keyboard.press('u');
  await expect(page.getByTestId('dopesheet')).toBeVisible();
  const start = page.getByTestId('range-start'), end = page.getByTestId('range-end');
  await expect.poll(async () => {
    await page.clock.runFor(50); // the panel draws on an animation frame
    return end.inputValue();
  }).toBe('30');
  await start.fill('10');
  await start.press('Enter');
  await end.fill('14');
  await end.press('Enter');
  await page.getByTestId('loop-mode').selectOption('ping-pong');
  const speed = page.getByTestId('speed');
  await speed.fill('0.5');
  await speed.press('Enter');
  await speed.press('Escape');
  const download = page.waitForEvent('download');
  await page.getByTestId('save').click();
  const saved = JSON.parse(await (await (await download).createReadStream()).toArray().then((c) => Buffer.concat(c).toString('utf8')));
  expect(saved.version).toBe(2);
  expect(saved.timeline).toMatchObject({ loop: 'ping-pong', speed: 0.5, playRange: [10, 14] });
  // End / Home go to the range's ends, ] and [ wrap inside it
  await page.keyboard.press('End');
  await page.clock.runFor(50);
  await expect(page.getByTestId('current-frame')).toHaveText('14');
  await page.keyboard.press(']');
  await page.clock.runFor(50);
  await expect(page.getByTestId('current-frame')).toHaveText('10');
  await page.keyboard.press('[');
  await page.clock.runFor(50);
  await expect(page.getByTestId('current-frame')).toHaveText('14');
  // at 0.5x of 24 fps a frame lasts 1000/12 ms: read each in its middle
  await page.keyboard.press('Home');
  await page.clock.runFor(50);
  await expect(page.getByTestId('current-frame')).toHaveText('10');
  await page.keyboard.press('\\');
  await page.clock.runFor(1000 / 24);
  const seen: string[] = [];
  for (let k = 0; k < 9; k++) {
    seen.push((await page.getByTestId('current-frame').textContent())!);
    await page.clock.runFor(1000 / 12);
  }
  expect(seen).toEqual(['10', '11', '12', '13', '14', '13', '12', '11', '10']);
  await page.keyboard.press('\\');
  // undo speed, loop, end, start
  for (let k = 0; k < 4; k++) await page.keyboard.press('Control+z');
  await page.clock.runFor(100); // the panel redraws on the next animation frame
  await expect(speed).toHaveValue('1');
  await expect(page.getByTestId('loop-mode')).toHaveValue('loop');
  await expect(start).toHaveValue('0');
  await expect(end).toHaveValue('30');
  // a bad range is refused
  await start.fill('20');
  await end.fill('5');
  await end.press('Enter');
  await expect(page.getByTestId('status')).toContainText('play range');
  await expect(end).toHaveAttribute('aria-invalid', 'true');
});

test('an ease preset applies to the selected keys as one undoable edit, saved in the file', async ({ page }) => {
  const savedKeys = async () => {
    const download = page.waitForEvent('download');
    await page.getByTestId('save').click();
    const text = await (await (await download).createReadStream()).toArray().then((c) => Buffer.concat(c).toString('utf8'));
    return (JSON.parse(text).objects as { name: string; keyframes: { frame: number; ease?: unknown }[] }[])
      .flatMap((o) => o.keyframes.map((k) => `${o.name}@${k.frame}:${String(k.ease ?? 'linear')}`));
  };
  await key(page, 'Box', 0).click();
  await key(page, 'Arm', 15).click({ modifiers: ['Shift'] });
  await page.getByTestId('dopesheet-ease').selectOption('ease-in-out');
  await expect(page.getByTestId('status')).toContainText('Ease 2 keys ease-in-out');
  expect(await savedKeys()).toEqual(['Box@0:ease-in-out', 'Box@10:linear', 'Box@20:linear', 'Ball@0:linear', 'Arm@5:linear', 'Arm@15:ease-in-out', 'Arm@25:linear']);
  await page.getByTestId('dopesheet-ease').selectOption('hold');
  await page.keyboard.press('Control+z');
  expect(await savedKeys()).toContain('Arm@15:ease-in-out');
  await page.keyboard.press('Control+z');
  expect(await savedKeys()).toEqual(['Box@0:linear', 'Box@10:linear', 'Box@20:linear', 'Ball@0:linear', 'Arm@5:linear', 'Arm@15:linear', 'Arm@25:linear']);
});

test('changing fps offers to keep every key\'s time in seconds (one undo)', async ({ page }) => {
  const fps = page.getByTestId('fps');
  await fps.fill('12');
  await fps.press('Enter');
  await fps.press('Escape');
  await page.getByTestId('fps-keep-seconds').click();
  await expect.poll(() => frames(page, 'Box')).toEqual([0, 5, 10]);
  await expect.poll(() => frames(page, 'Arm')).toEqual([3, 8, 13]);
  await expect(page.getByTestId('range-end')).toHaveValue('15');
  await page.keyboard.press('Control+z');
  await expect.poll(() => frames(page, 'Box')).toEqual([0, 10, 20]);
  await expect(fps).toHaveValue('24');
  await expect(page.getByTestId('range-end')).toHaveValue('30');
});

test('golden: the dope sheet', async ({ page }) => {
  await key(page, 'Box', 10).click();
  await key(page, 'Arm', 15).click({ modifiers: ['Shift'] });
  await expect(page.getByTestId('dopesheet')).toHaveScreenshot('dopesheet.png');
});
