import { test, expect } from './fixtures';
test('webgl2 draws', async ({ page }) => {
  await page.goto('/');
  await expect(page.locator('body[data-ready=true]')).toBeVisible();
  const px = await page.evaluate(() => {
    const c = document.getElementById('viewport') as HTMLCanvasElement;
    const gl = c.getContext('webgl2')!;
    const out = new Uint8Array(4);
    gl.readPixels(1, 1, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, out);
    return [...out];
  });
  expect(px).toEqual([51, 102, 153, 255]);
  await expect(page).toHaveScreenshot('smoke.png');
});
