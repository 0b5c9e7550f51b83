// Every key binding of design.md 3.4, pressed as real keys in the real page.
// Playback and the timed keys (Shift's fly delay) run under Playwright's
// paused fake clock, so they assert exact frames whatever the machine's speed.
import type { Page } from '@playwright/test';
import {
  canvasNow, canvasShot, expect, expectCanvasChange, expectFrame, expectMarkers, openScene, pauseClock, projectToPage,
  selectObject, test, testScene, type TestCamera,
} from './fixtures';

const scene = testScene();
const front = (scene.cameras as TestCamera[])[0];
const pressed = (page: Page, id: string) => page.getByTestId(id);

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
  await expectFrame(page, 2); // the read-out and the frame the viewport drew
  await page.keyboard.press('End');
  await expectFrame(page, 30);
  await page.keyboard.press('Home');
  await expect(page.getByTestId('current-frame')).toHaveText('0');
});

test('{ and } jump between the selected object\'s keyframes', async ({ page }) => {
  await selectObject(page, 'Box');
  await expectMarkers(page, [0, 10, 20]);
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
  await expectMarkers(page, [0, 5, 10, 20]);
  await page.keyboard.press('Control+z');
  await expectMarkers(page, [0, 10, 20]);
  await page.keyboard.press('Control+Shift+Z');
  await expectMarkers(page, [0, 5, 10, 20]);
  await page.keyboard.press('m');
  await expectMarkers(page, [0, 10, 20]);
  await page.keyboard.press('Control+z');
  await expectMarkers(page, [0, 5, 10, 20]);
  // The child has a single key (at 0): m leaves it.
  await selectObject(page, 'Ball');
  await page.keyboard.press('Home');
  await expectMarkers(page, [0]);
  await page.keyboard.press('m');
  await expect(page.getByTestId('status')).toContainText('last key stays');
  await expectMarkers(page, [0]);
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
  await expectMarkers(page, [0, 10, 20, 30]);
  await expect(tx).toHaveValue('4.5');
  await page.keyboard.press('Control+z'); // the key goes, the pose stays
  await expectMarkers(page, [0, 10, 20]);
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

test('keying a new frame adds one marker and undo removes it; the other markers stay the same elements', async ({ page }) => {
  await selectObject(page, 'Box');
  await expectMarkers(page, [0, 10, 20]);
  // Tag the shown markers (a page-side property, not an attribute), then key frame 5 and undo.
  await page.getByTestId('keyframe-marker').evaluateAll((els) => els.forEach((e, k) => { (e as HTMLElement & { tag?: number }).tag = k; }));
  const tags = () => page.getByTestId('keyframe-marker').evaluateAll((els) => els.map((e) => [e.getAttribute('data-frame'), (e as HTMLElement & { tag?: number }).tag ?? null]));
  for (let i = 0; i < 5; i++) await page.keyboard.press(']');
  await page.keyboard.press('n');
  await expect.poll(tags).toEqual([['0', 0], ['5', null], ['10', 1], ['20', 2]]); // in frame order, one new element
  await page.keyboard.press('Control+z');
  await expect.poll(tags).toEqual([['0', 0], ['10', 1], ['20', 2]]);
  // Another object's keys at other frames: the elements are rewritten in place, in frame order.
  await selectObject(page, 'Ball');
  await expect.poll(tags).toEqual([['0', 0]]);
  await selectObject(page, 'Box');
  await expect.poll(tags).toEqual([['0', 0], ['10', null], ['20', null]]);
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

test.describe('under the page clock', () => {
  test.use({ pageClock: true });

  test('\\ plays at the scene fps by the clock, wraps at the end and pauses', async ({ page }) => {
    await openScene(page, testScene({ timeline: { fps: 24, start: 0, end: 200, interpolation: 'polar-slerp' } }), 'long.json');
    await pauseClock(page);
    const play = page.getByTestId('play');
    const shown = async () => Number(await page.getByTestId('current-frame').textContent());
    await page.keyboard.press('\\'); // anchored at frame 0 at this instant of the paused clock
    await expect(play).toHaveAttribute('aria-pressed', 'true');
    // fastForward fires the pending animation frame once, exactly at the new time.
    await page.clock.fastForward(1000);
    await expectFrame(page, 24); // 1 s at 24 fps
    await page.clock.fastForward(500);
    await expectFrame(page, 36); // 1.5 s
    // runFor plays every animation frame (16 ms apart): 300 ms more shows 42 or 43, never less, never ahead.
    await page.clock.runFor(300);
    await expect.poll(shown).toBeGreaterThanOrEqual(42);
    await expect.poll(shown).toBeLessThanOrEqual(43);
    await page.clock.fastForward(200); // 2 s after the press
    await expectFrame(page, 48);
    await page.keyboard.press('\\');
    await expect(play).toHaveAttribute('aria-pressed', 'false');
    await page.clock.fastForward(3000); // paused: time passes, the frame holds
    await expectFrame(page, 48);
    await page.keyboard.press('\\'); // re-anchored at 48
    await page.clock.fastForward(1000);
    await expectFrame(page, 72);
    // 7 s after re-anchoring: 48 + 168 = 216 wraps in 0..200 (201 frames) to 15.
    await page.clock.fastForward(6000);
    await expectFrame(page, 15);
  });

  test('Shift flies down only when held alone for its delay, not as part of a chord', async ({ page }) => {
    await page.keyboard.press('f');
    await page.mouse.move(640, 300);
    await pauseClock(page);
    await page.clock.runFor(100);
    const still = await canvasNow(page);
    // Shift held 100 ms (under the 150 ms delay), then ? typed with it: a chord, no flight.
    await page.keyboard.down('Shift');
    await page.clock.runFor(100);
    expect((await canvasNow(page)).equals(still), 'no flight before the delay').toBe(true);
    await page.keyboard.press('?');
    await expect(page.getByTestId('help')).toBeVisible();
    await page.clock.runFor(500);
    expect((await canvasNow(page)).equals(still), 'a chord never flies').toBe(true);
    await page.keyboard.press('?');
    await expect(page.getByTestId('help')).toBeHidden();
    await page.keyboard.up('Shift');
    await page.clock.runFor(100);
    expect((await canvasNow(page)).equals(still)).toBe(true);
    // Shift alone: still after 100 ms, flying once held past 150 ms.
    await page.keyboard.down('Shift');
    await page.clock.runFor(100);
    expect((await canvasNow(page)).equals(still), 'held 100 ms').toBe(true);
    await page.clock.runFor(100);
    expect((await canvasNow(page)).equals(still), 'held 200 ms: flies down').toBe(false);
    await page.keyboard.up('Shift');
  });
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
  await expectMarkers(page, [0, 10, 20]);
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
