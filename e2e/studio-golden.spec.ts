// Golden screenshots of example scenes at a fixed 1280x800 viewport: three
// scenes at two frames each (the whole page), and each scene under every
// other interpolation mode (the viewport).
import type { Page } from '@playwright/test';
import { drawnAfter, expect, expectFrame, test, waitReady } from './fixtures';

const SCENES = [
  { file: 'robot.json', frames: [10, 40] },
  { file: 'shear.json', frames: [16, 40] },
  { file: 'mirror.json', frames: [24, 60] },
] as const;
const MODES = ['step', 'linear-matrix', 'polar-slerp', 'catmull-rom'] as const;

async function open(page: Page, file: string): Promise<void> {
  await page.goto(`/?scene=scenes/${file}`);
  await waitReady(page);
  await page.mouse.move(640, 300); // away from the timeline's reveal zone
}

/** Steps with `]` from frame `from` to frame `to`. */
async function step(page: Page, from: number, to: number): Promise<void> {
  for (let i = from; i < to; i++) await page.keyboard.press(']');
  await expectFrame(page, to);
}

for (const { file, frames } of SCENES) {
  const stem = file.replace('.json', '');
  test(`${file}: the page at frames ${frames.join(' and ')}`, async ({ page }) => {
    await open(page, file);
    await step(page, 0, frames[0]);
    await expect(page).toHaveScreenshot(`${stem}-${frames[0]}.png`);
    await step(page, frames[0], frames[1]);
    await expect(page).toHaveScreenshot(`${stem}-${frames[1]}.png`);
  });

  test(`${file}: the viewport at frame ${frames[0]} under each interpolation mode`, async ({ page }) => {
    await open(page, file);
    await step(page, 0, frames[0]);
    const select = page.getByTestId('interpolation');
    const initial = await select.inputValue();
    for (const mode of MODES.filter((m) => m !== initial)) {
      await drawnAfter(page, async () => {
        await select.selectOption(mode);
        await page.keyboard.press('Escape');
      });
      await expect(page.locator('canvas#viewport')).toHaveScreenshot(`${stem}-${frames[0]}-${mode}.png`);
    }
  });
}
