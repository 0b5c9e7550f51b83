// The inspector's fields are built and primed at idle (inspector.ts preload,
// fields.ts prime: one show / setMatrix on a sample, then blanked), before
// anything is selected: nothing of the sample may show or stay behind, and
// the first selection fills every field from the object itself.
import { expect, openScene, rotationY, test, testScene, translation } from './fixtures';

test('primed fields are blank and vacant until the first selection, which shows the object\'s own values', async ({ page }) => {
  await openScene(page, testScene({
    objects: [
      { name: 'Box', parent: null, mesh: 'Cube', material: 'Red', matrix: translation(1, 2, 3), keyframes: [{ frame: 0, matrix: translation(1, 2, 3) }] },
      { name: 'Turn', parent: null, mesh: 'Sphere', matrix: rotationY(30, -4, 0, 0) },
    ],
  }));
  const body = page.locator('[data-testid=inspector] .inspector-body');
  await expect(body).toHaveClass(/vacant/); // the fields arrived (at idle) and wait, vacant
  await expect(body).toBeHidden();
  const values = () => body.locator('input').evaluateAll((inputs) => (inputs as HTMLInputElement[]).map((i) => i.value));
  expect(await values()).toEqual(Array(28).fill('')); // the sample's numbers were blanked
  await expect(body.locator('.object-name')).toHaveText('');
  await expect(page.getByTestId('key-state')).toHaveText('');
  // Vacant fields cannot take the focus (content-visibility: hidden skips them, as visibility: hidden did).
  await page.getByLabel('Translation x').evaluate((input) => (input as HTMLInputElement).focus());
  expect(await page.evaluate(() => document.activeElement?.getAttribute('aria-label') ?? null)).toBeNull();

  await page.locator('[data-testid=object-item][data-name=Box] .row').click();
  await expect(body).toBeVisible();
  await expect(body.locator('.object-name')).toHaveText('Box');
  await expect(page.getByLabel('Translation x')).toHaveValue('1');
  await expect(page.getByLabel('Translation y')).toHaveValue('2');
  await expect(page.getByLabel('Translation z')).toHaveValue('3');
  await expect(page.getByLabel('Rotation (XYZ °) y')).toHaveValue('0');
  await expect(page.getByLabel('Scale (stretch diagonal) x')).toHaveValue('1');
  await expect(page.getByTestId('key-state')).toHaveText('key at frame 0 · 1 key');
  await expect(page.getByTestId('object-interpolation')).toHaveValue('');

  await page.locator('[data-testid=object-item][data-name=Turn] .row').click();
  await expect(body.locator('.object-name')).toHaveText('Turn');
  await expect(page.getByLabel('Translation x')).toHaveValue('-4');
  await expect(page.getByLabel('Rotation (XYZ °) y')).toHaveValue('30');
});
