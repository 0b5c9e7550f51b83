// The 2D lab (lab.html): type poses, pick presets, move t, read the matrices
// and factors, drag a handle, play; golden screenshots at 1024x640.
import { pauseClock, test, expect } from './fixtures';
import type { Page } from '@playwright/test';

async function open(page: Page): Promise<void> {
  await page.setViewportSize({ width: 1024, height: 640 });
  await page.goto('/lab.html');
  await expect(page.locator('body[data-ready=true]')).toBeAttached();
}

async function setT(page: Page, t: number): Promise<void> {
  await page.getByTestId('lab-t').fill(String(t));
}

test('a 90° turn at t = 0.5: elementwise shrinks, polar turns 45°', async ({ page }) => {
  await open(page);
  await page.getByTestId('lab-preset').selectOption('turn90');
  await expect(page.getByTestId('lab-m0')).toHaveValue('1 0 0 1');
  await expect(page.getByTestId('lab-m1')).toHaveValue('0 -1 1 0');
  await setT(page, 0.5);
  await expect(page.getByTestId('lab-matrix-linear')).toHaveText('0.5 -0.5 0.5 0.5');
  await expect(page.getByTestId('lab-matrix-polar')).toHaveText('0.7071 -0.7071 0.7071 0.7071');
  await expect(page.getByTestId('lab-det-linear')).toHaveText('0.5');
  await expect(page.getByTestId('lab-det-polar')).toHaveText('1');
  await expect(page.getByTestId('lab-angle-polar')).toHaveText('45°');
  await expect(page.getByTestId('lab-angle-m1')).toHaveText('90°');
  await expect(page.getByTestId('lab-s-polar')).toHaveText('1 0 0 1');
  // The elementwise result is the 45° turn shrunk by 0.7071 in both axes.
  await expect(page.getByTestId('lab-angle-linear')).toHaveText('45°');
  await expect(page.getByTestId('lab-s-linear')).toHaveText('0.7071 0 0 0.7071');
});

test('typed poses: a 180° turn collapses elementwise, an error keeps the last pose', async ({ page }) => {
  await open(page);
  await page.getByTestId('lab-m1').fill('-1 0 0 -1');
  await expect(page.getByTestId('lab-preset')).toHaveValue('turn180');
  await setT(page, 0.5);
  await expect(page.getByTestId('lab-matrix-linear')).toHaveText('0 0 0 0');
  await expect(page.getByTestId('lab-matrix-polar')).toHaveText('0 -1 1 0');
  await setT(page, 0.25);
  await expect(page.getByTestId('lab-matrix-linear')).toHaveText('0.5 0 0 0.5');
  await expect(page.getByTestId('lab-matrix-polar')).toHaveText('0.7071 -0.7071 0.7071 0.7071');

  await page.getByTestId('lab-m1').fill('1 2 x');
  await expect(page.getByTestId('lab-error')).toHaveText('M1: expected four numbers, got "1 2 x"');
  await expect(page.getByTestId('lab-m1')).toHaveAttribute('aria-invalid', 'true');
  await expect(page.getByTestId('lab-matrix-linear')).toHaveText('0.5 0 0 0.5');

  await page.getByTestId('lab-m1').fill('2, 0, 0, 2');
  await expect(page.getByTestId('lab-error')).toHaveText('');
  await expect(page.getByTestId('lab-preset')).toHaveValue('custom');
  await expect(page.getByTestId('lab-matrix-linear')).toHaveText('1.25 0 0 1.25');
  await expect(page.getByTestId('lab-matrix-polar')).toHaveText('1.25 0 0 1.25');
});

test('stretch vs turned stretch, shear and mirror presets', async ({ page }) => {
  await open(page);
  await page.getByTestId('lab-preset').selectOption('stretch-turned');
  await setT(page, 0.5);
  await expect(page.getByTestId('lab-matrix-linear')).toHaveText('0.75 -0.25 0.75 0.25');
  // R(45°)·diag(1.5, 0.5): columns 1.5·(c, s) and 0.5·(−s, c), c = s = 0.70711.
  await expect(page.getByTestId('lab-matrix-polar')).toHaveText('1.0607 -0.3536 1.0607 0.3536');
  await expect(page.getByTestId('lab-s-polar')).toHaveText('1.5 0 0 0.5');
  await expect(page.getByTestId('lab-det-linear')).toHaveText('0.375');
  await expect(page.getByTestId('lab-det-polar')).toHaveText('0.75');

  await page.getByTestId('lab-preset').selectOption('shear');
  await expect(page.getByTestId('lab-m1')).toHaveValue('1 1 0 1');
  // The shear [1 1; 0 1] = R(−26.5651°)·S with S = [0.8944 0.4472; 0.4472 1.3416].
  await expect(page.getByTestId('lab-angle-m1')).toHaveText('-26.5651°');
  await expect(page.getByTestId('lab-s-m1')).toHaveText('0.8944 0.4472 0.4472 1.3416');
  await setT(page, 1);
  await expect(page.getByTestId('lab-matrix-polar')).toHaveText('1 1 0 1');
  await expect(page.getByTestId('lab-matrix-linear')).toHaveText('1 1 0 1');

  await page.getByTestId('lab-preset').selectOption('mirror');
  await expect(page.getByTestId('lab-det-m1')).toHaveText('-1');
  await setT(page, 0.5);
  await expect(page.getByTestId('lab-det-linear')).toHaveText('0');
  await expect(page.getByTestId('lab-det-polar')).toHaveText('0');
});

test('dragging the handle of M1\'s first column edits M1', async ({ page }) => {
  await open(page);
  await page.getByTestId('lab-preset').selectOption('stretch-swap');
  await expect(page.getByTestId('lab-m1')).toHaveValue('0.5 0 0 1.5'); // the preset is in: its reach is set
  const canvas = page.getByTestId('lab-linear');
  const box = (await canvas.boundingBox())!;
  const reach = Number(await canvas.getAttribute('data-reach'));
  const k = Math.min(box.width, box.height) / (2 * reach);
  const at = (x: number, y: number) => [box.x + box.width / 2 + k * x, box.y + box.height / 2 - k * y] as const;
  // M1 = diag(0.5, 1.5): its first column's tip is at (0.5, 0); drag it to (1, 0.5).
  await page.mouse.move(...at(0.5, 0));
  await page.mouse.down();
  await page.mouse.move(...at(0.8, 0.3), { steps: 3 });
  await page.mouse.move(...at(1, 0.5), { steps: 3 });
  await page.mouse.up();
  await expect(page.getByTestId('lab-m1')).toHaveValue('1 0 0.5 1.5');
  await expect(page.getByTestId('lab-preset')).toHaveValue('custom');
  await expect(page.getByTestId('lab-m0')).toHaveValue('1.5 0 0 0.5');
});

test.describe('under the page clock', () => {
  test.use({ pageClock: true });

  test('play sweeps t by the clock (2 s from 0 to 1), turns at 1 and pauses', async ({ page }) => {
    await open(page);
    await pauseClock(page);
    const play = page.getByTestId('lab-play');
    const t = page.getByTestId('lab-t');
    const polar = page.getByTestId('lab-matrix-polar');
    await expect(play).toHaveAttribute('aria-pressed', 'false');
    await expect(t).toHaveValue('0.5');
    await expect(polar).toHaveText('0.7071 -0.7071 0.7071 0.7071'); // the 90° turn at t = 0.5
    await play.click();
    await expect(play).toHaveAttribute('aria-pressed', 'true');
    // Each fastForward runs the one pending animation frame at the new time; the first starts the sweep.
    await page.clock.fastForward(500);
    await expect(t).toHaveValue('0.5');
    await page.clock.fastForward(500); // 0.5 s: t += 0.25
    await expect(t).toHaveValue('0.75');
    await expect(polar).toHaveText('0.3827 -0.9239 0.9239 0.3827'); // turned 67.5°
    await page.clock.fastForward(1000); // would pass 1: held at 1, then back
    await expect(t).toHaveValue('1');
    await expect(polar).toHaveText('0 -1 1 0');
    await page.clock.fastForward(500);
    await expect(t).toHaveValue('0.75');
    await play.click();
    await expect(play).toHaveAttribute('aria-pressed', 'false');
    await expect(play).toHaveText('Play');
    await page.clock.fastForward(1000); // paused: t holds
    await expect(t).toHaveValue('0.75');
  });
});

test('Space plays and pauses unless a field uses it', async ({ page }) => {
  await open(page);
  const play = page.getByTestId('lab-play');
  await expect(play).toHaveAttribute('aria-pressed', 'false');
  await page.getByTestId('lab-t').focus();
  await page.keyboard.press(' ');
  await expect(play).toHaveAttribute('aria-pressed', 'true');
  await page.keyboard.press(' ');
  await expect(play).toHaveAttribute('aria-pressed', 'false');
});

test('links back to the studio', async ({ page }) => {
  await open(page);
  await expect(page.getByTestId('lab-studio-link')).toHaveAttribute('href', './index.html');
});

test('golden screenshots of the lab', async ({ page }) => {
  await open(page);
  await page.getByTestId('lab-preset').selectOption('turn90');
  for (const t of [0, 0.5, 1]) {
    await setT(page, t);
    await expect(page.getByTestId('lab-matrix-linear')).toHaveText(t === 0.5 ? '0.5 -0.5 0.5 0.5' : t === 0 ? '1 0 0 1' : '0 -1 1 0');
    await expect(page).toHaveScreenshot(`lab-turn90-t${t}.png`);
  }
  await page.getByTestId('lab-preset').selectOption('turn180');
  await setT(page, 0.5);
  await expect(page.getByTestId('lab-matrix-linear')).toHaveText('0 0 0 0');
  await expect(page).toHaveScreenshot('lab-turn180-t0.5.png');
});
