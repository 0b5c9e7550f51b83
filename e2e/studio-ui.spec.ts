// The studio's widgets with the pointer and fields: timeline scrubbing, the
// inspector's rotation / matrix / invalid fields, per-object mode and fps
// edits (undoable), the outliner tree, focus after clicks, the 1024x640 layout.
import { canvasShot, expect, expectCanvasChange, expectFrame, expectMarkers, openScene, pauseClock, selectObject, test, testScene } from './fixtures';

test.beforeEach(async ({ page }) => {
  await openScene(page, testScene());
});

test('the timeline scrubs by click and drag; markers show the selection\'s keys', async ({ page }) => {
  await page.keyboard.press("'");
  const track = page.locator('.tl-track');
  const box = (await track.boundingBox())!;
  await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2); // frames 0..30: the middle is 15
  await expect(page.getByTestId('current-frame')).toHaveText('15');
  await page.mouse.move(box.x + box.width * 0.2, box.y + 10);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.6, box.y + 10, { steps: 5 });
  await expect(page.getByTestId('current-frame')).toHaveText('18');
  await page.mouse.move(box.x + box.width + 50, box.y + 10, { steps: 2 });
  await expect(page.getByTestId('current-frame')).toHaveText('30');
  await page.mouse.up();
  await expect(page.getByTestId('keyframe-marker')).toHaveCount(0);
  await selectObject(page, 'Box');
  await expectMarkers(page, [0, 10, 20]);
  await expect(page.getByTestId('timeline').getByText('10', { exact: true })).toBeVisible();
});

test('the inspector edits rotation, stretch and raw matrix fields; bad text is refused', async ({ page }) => {
  await selectObject(page, 'Box');
  const ry = page.getByLabel('Rotation (XYZ °) y');
  await ry.fill('90');
  await ry.press('Enter');
  await page.keyboard.press('Escape');
  await expect(page.getByLabel('matrix row 1 column 1')).toHaveValue('0');
  await expect(page.getByLabel('matrix row 1 column 3')).toHaveValue('1');
  await expect(page.getByLabel('matrix row 3 column 1')).toHaveValue('-1');
  await expect(page.getByLabel('Translation x')).toHaveValue('-2');
  const m14 = page.getByLabel('matrix row 1 column 4');
  await m14.fill('3');
  await m14.press('Enter');
  await page.keyboard.press('Escape');
  await expect(page.getByLabel('Translation x')).toHaveValue('3');
  await expect(ry).toHaveValue('90');
  const sy = page.getByLabel('Scale (stretch diagonal) y');
  await sy.fill('2');
  await sy.press('Enter');
  await page.keyboard.press('Escape');
  await expect(page.getByLabel('matrix row 2 column 2')).toHaveValue('2');
  const tz = page.getByLabel('Translation z');
  await tz.fill('abc');
  await tz.press('Enter');
  await expect(tz).toHaveAttribute('aria-invalid', 'true');
  await page.keyboard.press('Escape');
  await expect(tz).toHaveValue('0');
  await expect(tz).not.toHaveAttribute('aria-invalid', 'true');
  for (let i = 0; i < 3; i++) await page.keyboard.press('Control+z');
  await expect(page.getByLabel('matrix row 1 column 1')).toHaveValue('1');
  await expect(page.getByLabel('Translation x')).toHaveValue('-2');
});

test('the object\'s own interpolation mode and the fps are undoable edits', async ({ page }) => {
  await selectObject(page, 'Box');
  for (let i = 0; i < 5; i++) await page.keyboard.press(']');
  await expectFrame(page, 5);
  const before = await canvasShot(page);
  const own = page.getByTestId('object-interpolation');
  await own.selectOption('step');
  await page.keyboard.press('Escape');
  await expectCanvasChange(page, before);
  await expect(page.getByLabel('Translation x')).toHaveValue('-2'); // step holds the key at 0
  const fps = page.getByTestId('fps');
  await fps.fill('12');
  await fps.press('Enter');
  await page.keyboard.press('Escape');
  await page.keyboard.press('Control+z');
  await expect(fps).toHaveValue('24');
  await page.keyboard.press('Control+z');
  await expect(own).toHaveValue('');
  await expect(page.getByLabel('Translation x')).not.toHaveValue('-2');
  await page.keyboard.press('Control+Shift+Z');
  await expect(own).toHaveValue('step');
});

test('the outliner nests children under parents (one level deeper, right after the parent)', async ({ page }) => {
  const box = page.locator('[data-testid=object-item][data-name=Box]');
  const ball = page.locator('[data-testid=object-item][data-name=Ball]');
  await expect(box).toHaveAttribute('aria-expanded', 'true');
  await expect(box).toHaveAttribute('aria-level', '1');
  await expect(ball).toHaveAttribute('aria-level', '2');
  await expect(page.locator('[data-testid=object-item][data-name=Box] + [data-testid=object-item]')).toHaveAttribute('data-name', 'Ball');
});

test('clicking a button leaves the keys to the page (Space flies, it does not press Play again)', async ({ page }) => {
  await page.getByTestId('play').click();
  await expect(page.getByTestId('play')).toHaveAttribute('aria-pressed', 'true');
  await page.getByTestId('play').click();
  await expect(page.getByTestId('play')).toHaveAttribute('aria-pressed', 'false');
  await page.keyboard.press('Home');
  const before = await canvasShot(page);
  await page.keyboard.down('Space');
  await expectCanvasChange(page, before);
  await page.keyboard.up('Space');
  await expect(page.getByTestId('play')).toHaveAttribute('aria-pressed', 'false');
});

test.describe('under the page clock', () => {
  test.use({ pageClock: true });

  test('the page at 1024x640, once the status message has faded', async ({ page }) => {
    await page.setViewportSize({ width: 1024, height: 640 });
    await selectObject(page, 'Box');
    await page.keyboard.press("'");
    await page.mouse.move(500, 300);
    await pauseClock(page);
    await page.clock.fastForward(5000); // past the 4 s of "Opened test.json"; the pending animation frame draws once
    await expect(page.getByTestId('status')).toBeHidden();
    await expect(page.locator('canvas#viewport')).toHaveAttribute('data-frame', '0');
    await expect(page).toHaveScreenshot('studio-1024x640.png');
  });
});

test('pressing the viewport or the timeline takes the focus out of a field', async ({ page }) => {
  await selectObject(page, 'Box');
  const tz = page.getByLabel('Translation z');
  await tz.fill('1');
  const canvas = (await page.locator('canvas#viewport').boundingBox())!;
  await page.mouse.click(canvas.x + canvas.width - 30, canvas.y + canvas.height / 2);
  await expect(tz).not.toBeFocused();
  await expect(tz).toHaveValue('1'); // committed on blur
  await page.keyboard.press(']');
  await expect(page.getByTestId('current-frame')).toHaveText('1');
  await tz.click();
  await page.keyboard.press("'"); // typed into the field: the timeline stays unpinned
  await expect(page.getByTestId('timeline')).toBeHidden();
  await page.mouse.move(canvas.x + 100, canvas.y + canvas.height - 10);
  const track = (await page.locator('.tl-track').boundingBox())!;
  await page.mouse.click(track.x + track.width / 2, track.y + track.height / 2);
  await expect(page.getByTestId('current-frame')).toHaveText('15');
  await expect(tz).not.toBeFocused();
});
