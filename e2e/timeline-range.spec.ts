// The play range on the timeline strip (design.md 3.9 "also draggable on the
// timeline"): its handles drag with real pointer events, each drag is one
// undoable 'playback' edit, clamped to the scene's start..end with from < to;
// Escape during a drag records nothing; Home / End, `]` and playback under
// page.clock stay inside the dragged range; undo and redo bring it back.
import type { Page } from '@playwright/test';
import { expect, openScene, pauseClock, test, testScene } from './fixtures';

test.use({ pageClock: true });

const handle = (page: Page, end: 'from' | 'to') => page.locator(`[data-testid=range-handle][data-end=${end}]`);
const frame = (page: Page) => page.getByTestId('current-frame');

/** Presses a handle, waits for the drag to take it, moves to `x` (client px) and, unless told not to, releases. */
async function dragHandle(page: Page, end: 'from' | 'to', x: number, release = true) {
  const h = handle(page, end);
  await h.hover(); // waits until the strip has stopped moving and the handle takes the pointer
  const b = (await h.boundingBox())!;
  const y = b.y + b.height / 2;
  await page.mouse.move(b.x + b.width / 2, y);
  await page.mouse.down();
  await expect(h).toHaveClass(/dragging/);
  await page.mouse.move(x, y, { steps: 4 });
  if (!release) return;
  await page.mouse.up();
  await expect(h).not.toHaveClass(/dragging/);
}

/** The client x of a frame on the strip (frames 0..30). */
async function xOf(page: Page, f: number) {
  const t = (await page.locator('.tl-track').boundingBox())!;
  return t.x + (f / 30) * t.width;
}

/** Home and End go to the play range's ends (3.6): both, as shown. */
async function expectEnds(page: Page, from: number, to: number) {
  await page.keyboard.press('Home');
  await expect(frame(page)).toHaveText(String(from));
  await page.keyboard.press('End');
  await expect(frame(page)).toHaveText(String(to));
}

test.beforeEach(async ({ page }) => {
  await openScene(page, testScene());
  await page.keyboard.press("'"); // the strip stays shown
  await expect(handle(page, 'to')).toBeVisible();
});

test('dragging both handles sets the play range, one undo step each; playback stays inside it', async ({ page }) => {
  await dragHandle(page, 'to', await xOf(page, 20));
  await expectEnds(page, 0, 20);
  await dragHandle(page, 'from', await xOf(page, 10));
  await expectEnds(page, 10, 20);
  await expect(page.locator('.tl-band')).toHaveClass(/set/);
  await expect(page.locator('.tl-range')).toHaveText('10–20 of 0–30');
  await page.keyboard.press(']'); // at 20: wraps to the range's start
  await expect(frame(page)).toHaveText('10');
  // playback under the paused clock: every frame shown lies in 10..20, and both ends come round
  await pauseClock(page);
  await page.keyboard.press('\\');
  const seen = new Set<number>();
  for (let k = 0; k < 30; k++) {
    await page.clock.runFor(1000 / 24);
    seen.add(Number(await frame(page).textContent()));
  }
  await page.keyboard.press('\\');
  expect([...seen].every((f) => f >= 10 && f <= 20), [...seen].join(' ')).toBe(true);
  expect(seen.has(10) && seen.has(20)).toBe(true);
  await page.clock.resume();
  await page.keyboard.press('Control+z');
  await expectEnds(page, 0, 20);
  await page.keyboard.press('Control+z');
  await expectEnds(page, 0, 30);
  await expect(page.locator('.tl-band')).not.toHaveClass(/set/);
  await expect(page.locator('.tl-range')).toHaveText('0–30');
  await page.keyboard.press('Control+Shift+z');
  await expectEnds(page, 0, 20);
});

test('a dragged end is clamped to start..end and never passes the other end', async ({ page }) => {
  const t = (await page.locator('.tl-track').boundingBox())!;
  await dragHandle(page, 'to', t.x - 80); // far left of the strip: to stays after from (0)
  await expectEnds(page, 0, 1);
  await dragHandle(page, 'from', t.x + t.width + 80); // far right: from stays before to (1)
  await expectEnds(page, 0, 1);
  await dragHandle(page, 'to', t.x + t.width + 80); // to the scene's end
  await expectEnds(page, 0, 30);
  await expect(page.locator('.tl-band')).not.toHaveClass(/set/); // dragged back to the whole timeline: no play range
  await dragHandle(page, 'from', t.x + t.width + 80);
  await expectEnds(page, 29, 30);
  await page.keyboard.press('Control+z');
  await expectEnds(page, 0, 30);
  await page.keyboard.press('Control+z');
  await expectEnds(page, 0, 1);
});

test('Escape during a drag puts the band back and records nothing', async ({ page }) => {
  const band = page.locator('.tl-band');
  const before = (await band.boundingBox())!;
  await dragHandle(page, 'to', await xOf(page, 12), false);
  await expect.poll(async () => Math.round((await band.boundingBox())!.width)).toBeLessThan(Math.round(before.width) - 20);
  await page.keyboard.press('Escape');
  await expect(handle(page, 'to')).not.toHaveClass(/dragging/);
  await page.mouse.up();
  await expect.poll(async () => Math.round((await band.boundingBox())!.width)).toBe(Math.round(before.width));
  await expectEnds(page, 0, 30);
  await page.keyboard.press('Control+z'); // nothing to undo: the range stays the whole timeline
  await expectEnds(page, 0, 30);
});
