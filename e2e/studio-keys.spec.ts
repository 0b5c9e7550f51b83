// Every key binding of design.md 3.4, pressed as real keys in the real page.
import {
  canvasShot, currentFrame, expect, expectCanvasChange, markerFrames, openScene, projectToPage, selectObject, test,
  testScene, type TestCamera,
} from './fixtures';

const scene = testScene();
const front = (scene.cameras as TestCamera[])[0];
const pressed = (page: import('@playwright/test').Page, id: string) => page.getByTestId(id);

test.beforeEach(async ({ page }) => {
  await openScene(page, scene);
});

test('[ and ] step frames with wrap-around; Home and End jump to the ends', async ({ page }) => {
  await expect(page.getByTestId('current-frame')).toHaveText('0');
  await page.keyboard.press('[');
  await expect(page.getByTestId('current-frame')).toHaveText('30');
  await page.keyboard.press(']');
  await expect(page.getByTestId('current-frame')).toHaveText('0');
  await page.keyboard.press(']');
  await page.keyboard.press(']');
  await expect(page.getByTestId('current-frame')).toHaveText('2');
  await page.keyboard.press('End');
  await expect(page.getByTestId('current-frame')).toHaveText('30');
  await page.keyboard.press('Home');
  await expect(page.getByTestId('current-frame')).toHaveText('0');
});

test('{ and } jump between the selected object\'s keyframes', async ({ page }) => {
  await selectObject(page, 'Box');
  expect(await markerFrames(page)).toEqual([0, 10, 20]);
  await page.keyboard.press('}');
  await expect(page.getByTestId('current-frame')).toHaveText('10');
  await page.keyboard.press('}');
  await expect(page.getByTestId('current-frame')).toHaveText('20');
  await page.keyboard.press('}');
  await expect(page.getByTestId('current-frame')).toHaveText('0');
  await page.keyboard.press('{');
  await expect(page.getByTestId('current-frame')).toHaveText('20');
  await page.keyboard.press(']');
  await page.keyboard.press('{');
  await expect(page.getByTestId('current-frame')).toHaveText('20');
});

test('n keys the pose, m removes the key (the last one stays), Ctrl+Z / Ctrl+Shift+Z undo and redo', async ({ page }) => {
  await selectObject(page, 'Box');
  for (let i = 0; i < 5; i++) await page.keyboard.press(']');
  await page.keyboard.press('n');
  await expect(page.getByTestId('keyframe-marker')).toHaveCount(4);
  expect(await markerFrames(page)).toEqual([0, 5, 10, 20]);
  await page.keyboard.press('Control+z');
  expect(await markerFrames(page)).toEqual([0, 10, 20]);
  await page.keyboard.press('Control+Shift+Z');
  expect(await markerFrames(page)).toEqual([0, 5, 10, 20]);
  await page.keyboard.press('m');
  expect(await markerFrames(page)).toEqual([0, 10, 20]);
  await page.keyboard.press('Control+z');
  expect(await markerFrames(page)).toEqual([0, 5, 10, 20]);
  // The child has a single key (at 0): m leaves it.
  await selectObject(page, 'Ball');
  await page.keyboard.press('Home');
  expect(await markerFrames(page)).toEqual([0]);
  await page.keyboard.press('m');
  await expect(page.getByTestId('status')).toContainText('last key stays');
  expect(await markerFrames(page)).toEqual([0]);
});

test('a pose typed in the inspector is keyed by n and both undo', async ({ page }) => {
  await selectObject(page, 'Box');
  await page.keyboard.press('End');
  const tx = page.getByLabel('Translation x');
  await expect(tx).toHaveValue('2');
  await tx.fill('4.5');
  await tx.press('Enter');
  await tx.press('Escape');
  await expect(page.getByTestId('key-state')).toContainText('unkeyed pose');
  await page.keyboard.press('n');
  expect(await markerFrames(page)).toEqual([0, 10, 20, 30]);
  await expect(tx).toHaveValue('4.5');
  await page.keyboard.press('Control+z'); // the key goes, the pose stays
  expect(await markerFrames(page)).toEqual([0, 10, 20]);
  await expect(tx).toHaveValue('4.5');
  await page.keyboard.press('Control+z'); // the pose goes
  await expect(tx).toHaveValue('2');
  await page.keyboard.press('Control+Shift+Z');
  await expect(tx).toHaveValue('4.5');
});

test('a manipulator drag is one undoable edit; t r y pick the manipulator', async ({ page }) => {
  await selectObject(page, 'Box');
  await expect(pressed(page, 'tool-translate')).toHaveAttribute('aria-pressed', 'true');
  const origin = await projectToPage(page, front, [-2, 0.5, 0]);
  const along = await projectToPage(page, front, [-1.9, 0.5, 0]);
  const ux = along.x - origin.x, uy = along.y - origin.y, len = Math.hypot(ux, uy);
  const grab = { x: origin.x + (ux / len) * 60, y: origin.y + (uy / len) * 60 };
  await page.mouse.move(grab.x, grab.y);
  await page.mouse.down();
  await page.mouse.move(grab.x + 40, grab.y, { steps: 4 });
  await page.mouse.move(grab.x + 80, grab.y, { steps: 4 });
  await page.mouse.up();
  const tx = page.getByLabel('Translation x');
  await expect.poll(async () => Number(await tx.inputValue())).toBeGreaterThan(-1.5);
  await expect(page.getByTestId('undo')).toHaveAttribute('title', /drag Box/);
  await page.keyboard.press('Control+z');
  await expect(tx).toHaveValue('-2');

  let shot = await canvasShot(page);
  for (const [key, id] of [['r', 'tool-rotate'], ['y', 'tool-scale'], ['t', 'tool-translate']] as const) {
    await page.keyboard.press(key);
    await expect(pressed(page, id)).toHaveAttribute('aria-pressed', 'true');
    await expect(page.locator('.viewbar [aria-pressed=true]').filter({ hasText: /Move|Rotate|Scale/ })).toHaveCount(1);
    shot = await expectCanvasChange(page, shot);
  }
});

test('p toggles parent-space manipulation; the handles follow the parent', async ({ page }) => {
  await page.keyboard.press('}'); // no selection: a hint, no jump
  await expect(page.getByTestId('status')).toContainText('Select an object');
  await selectObject(page, 'Ball');
  for (let i = 0; i < 10; i++) await page.keyboard.press(']'); // the parent turned 90 degrees
  const before = await canvasShot(page);
  await page.keyboard.press('p');
  await expect(pressed(page, 'parent-space')).toHaveAttribute('aria-pressed', 'true');
  await expect(pressed(page, 'parent-space')).toHaveText('Parent');
  await expectCanvasChange(page, before);
  await page.keyboard.press('p');
  await expect(pressed(page, 'parent-space')).toHaveAttribute('aria-pressed', 'false');
});

test('g toggles the grid, = and - cycle scene cameras, o and f pick the navigation', async ({ page }) => {
  let shot = await canvasShot(page);
  await page.keyboard.press('g');
  await expect(pressed(page, 'grid')).toHaveAttribute('aria-pressed', 'false');
  shot = await expectCanvasChange(page, shot);
  await page.keyboard.press('g');
  await expect(pressed(page, 'grid')).toHaveAttribute('aria-pressed', 'true');
  shot = await expectCanvasChange(page, shot);

  await expect(page.getByTestId('camera-name')).toHaveText('Front');
  await page.keyboard.press('=');
  await expect(page.getByTestId('camera-name')).toHaveText('Top');
  shot = await expectCanvasChange(page, shot);
  await page.keyboard.press('=');
  await expect(page.getByTestId('camera-name')).toHaveText('Front');
  await page.keyboard.press('-');
  await expect(page.getByTestId('camera-name')).toHaveText('Top');

  await page.keyboard.press('f');
  await expect(pressed(page, 'nav-fly')).toHaveAttribute('aria-pressed', 'true');
  await expect(pressed(page, 'nav-orbit')).toHaveAttribute('aria-pressed', 'false');
  await page.keyboard.press('o');
  await expect(pressed(page, 'nav-orbit')).toHaveAttribute('aria-pressed', 'true');
});

test('w a s d, Space / Shift, q / e and the arrows fly the camera', async ({ page }) => {
  await page.keyboard.press('f');
  let shot = await canvasShot(page);
  for (const key of ['w', 'a', 's', 'd', 'Space', 'Shift', 'q', 'e', 'ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown']) {
    await page.keyboard.down(key);
    shot = await expectCanvasChange(page, shot);
    await page.keyboard.up(key);
  }
  // Shift as part of a chord ({) does not fly.
  await page.keyboard.press('Home');
  await page.keyboard.press('=');
  await page.keyboard.press('-');
  const still = await canvasShot(page);
  await page.keyboard.down('Shift');
  await page.keyboard.press('?');
  await expect(page.getByTestId('help')).toBeVisible();
  await page.keyboard.press('?');
  await page.keyboard.up('Shift');
  expect((await canvasShot(page)).equals(still)).toBe(true);
});

test('right-click and Ctrl+click pick; the outliner selects', async ({ page }) => {
  const ball = await projectToPage(page, front, [-2, 1.7, 0]);
  await page.mouse.click(ball.x, ball.y, { button: 'right' });
  await expect(page.locator('[data-testid=object-item][data-name=Ball]')).toHaveAttribute('aria-selected', 'true');
  await expect(page.getByTestId('inspector')).toContainText('Ball');
  const box = await projectToPage(page, front, [-2, 0.2, 0.4]);
  await page.keyboard.down('Control');
  await page.mouse.click(box.x, box.y);
  await page.keyboard.up('Control');
  await expect(page.locator('[data-testid=object-item][data-name=Box]')).toHaveAttribute('aria-selected', 'true');
  await expect(page.locator('[data-testid=object-item][data-name=Ball]')).toHaveAttribute('aria-selected', 'false');
  await page.mouse.click(box.x + 400, box.y - 250, { button: 'right' }); // empty space: nothing
  await expect(page.locator('[data-testid=object-item][aria-selected=true]')).toHaveCount(0);
  await selectObject(page, 'Ball');
  await expect(page.getByTestId('keyframe-marker')).toHaveCount(1);
});

test('\\ plays at the scene fps by the clock and pauses', async ({ page }) => {
  await openScene(page, testScene({ timeline: { fps: 24, start: 0, end: 200, interpolation: 'polar-slerp' } }), 'long.json');
  await page.evaluate(() => {
    const w = window as unknown as { playTimes: number[] };
    w.playTimes = [];
    window.addEventListener('keydown', (e) => { if (e.key === '\\') w.playTimes.push(performance.now()); }, { capture: true });
  });
  await page.keyboard.press('\\');
  await expect(page.getByTestId('play')).toHaveAttribute('aria-pressed', 'true');
  await expect.poll(() => currentFrame(page), { timeout: 10_000 }).toBeGreaterThanOrEqual(24);
  await page.keyboard.press('\\');
  await expect(page.getByTestId('play')).toHaveAttribute('aria-pressed', 'false');
  const [t0, t1] = await page.evaluate(() => (window as unknown as { playTimes: number[] }).playTimes);
  const expected = Math.floor(((t1 - t0) / 1000) * 24);
  const shown = await currentFrame(page);
  expect(shown).toBeLessThanOrEqual(expected);
  expect(shown).toBeGreaterThanOrEqual(expected - 3);
  await page.waitForFunction(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => r(true)))));
  expect(await currentFrame(page)).toBe(shown);
});

test("' toggles the timeline's reveal-on-hover", async ({ page }) => {
  const timeline = page.getByTestId('timeline');
  await page.mouse.move(640, 300);
  await expect(timeline).toBeHidden();
  await page.mouse.move(640, 795);
  await expect(timeline).toBeVisible();
  await page.mouse.move(640, 300);
  await expect(timeline).toBeHidden();
  await page.keyboard.press("'");
  await expect(timeline).toBeVisible();
  await page.keyboard.press("'");
  await expect(timeline).toBeHidden();
});

test('? shows the bindings; F3 / Ctrl+O open the file chooser; F4 / Ctrl+S download', async ({ page }) => {
  // Listen from the start, so the chooser interception is on before the keys are pressed.
  let choosers = 0;
  page.on('filechooser', () => choosers++);
  await page.keyboard.press('?');
  const help = page.getByTestId('help');
  await expect(help).toBeVisible();
  await expect(help).toContainText('Ctrl+Shift+Z');
  await page.keyboard.press('Escape');
  await expect(help).toBeHidden();
  for (const [i, key] of ['F3', 'Control+o'].entries()) {
    await page.keyboard.press(key);
    await expect.poll(() => choosers).toBe(i + 1);
  }
  for (const key of ['F4', 'Control+s']) {
    const download = page.waitForEvent('download');
    await page.keyboard.press(key);
    expect((await download).suggestedFilename()).toBe('Test.json');
  }
});

test('no binding fires while typing in a field', async ({ page }) => {
  await selectObject(page, 'Box');
  const tx = page.getByLabel('Translation x');
  await tx.click();
  await page.keyboard.type(']]n g');
  await expect(tx).toHaveValue(/\]\]n g/);
  await expect(page.getByTestId('current-frame')).toHaveText('0');
  expect(await markerFrames(page)).toEqual([0, 10, 20]);
  await expect(pressed(page, 'grid')).toHaveAttribute('aria-pressed', 'true');
  await page.getByTestId('interpolation').focus();
  await page.keyboard.press('\\');
  await expect(page.getByTestId('play')).toHaveAttribute('aria-pressed', 'false');
  await page.keyboard.press('Escape');
  await page.keyboard.press(']');
  await expect(page.getByTestId('current-frame')).toHaveText('1');
});

test('the interpolation select switches modes live and undoes', async ({ page }) => {
  for (let i = 0; i < 5; i++) await page.keyboard.press(']'); // between the keys at 0 and 10
  const before = await canvasShot(page);
  await page.getByTestId('interpolation').selectOption('step');
  await page.keyboard.press('Escape');
  await expectCanvasChange(page, before);
  await page.keyboard.press('Control+z');
  await expect(page.getByTestId('interpolation')).toHaveValue('polar-slerp');
});
