// The `?scene=` start scene is fetched and parsed by the parse worker itself,
// from the page's first moment (src/ui/files/early.ts, urlwork.ts): the
// scene opens with its timelines, the page's open measure names that path,
// the autosave keeps the file; a failing URL, an HTML page and a bad file
// by URL give the same clear lines as before (URL and status; file, place
// and problem) and the default example opens instead.
import type { Page, Route } from '@playwright/test';
import { expect, openScene, test, testScene, waitReady } from './fixtures';

const WORKER_MEASURE = 'scene-open: worker fetch from the first moment (read while downloading, parse, transfer)';

test('?scene= is fetched and parsed by the worker: the scene opens and the autosave keeps it', async ({ page }) => {
  const scene = testScene({ name: 'Fetched by the worker' });
  await openScene(page, scene, 'worker.json');
  await expect(page.getByTestId('scene-name')).toHaveText('Fetched by the worker');
  await expect.poll(() => page.evaluate((name) => performance.getEntriesByName(name).length, WORKER_MEASURE)).toBe(1);
  await expect(page.getByTestId('autosave-state')).toHaveAttribute('data-state', 'saved');
  // The autosave's base is the file itself: a reload without ?scene= restores it.
  await page.goto('/');
  await waitReady(page);
  await expect(page.getByTestId('scene-name')).toHaveText('Fetched by the worker');
});

/**
 * Opens `/?scene=test-scenes/<file>` answered by `fulfil` and checks the
 * page's error line; the default example must open instead. `exact`: the
 * whole line, else a part of it.
 */
async function openFailing(page: Page, file: string, fulfil: Parameters<Route['fulfill']>[0], error: string, exact: boolean): Promise<void> {
  await page.route(`**/test-scenes/${file}`, (route) => route.fulfill(fulfil));
  await page.goto(`/?scene=test-scenes/${file}`);
  await waitReady(page);
  if (exact) await expect(page.getByTestId('error')).toHaveText(error);
  else await expect(page.getByTestId('error')).toContainText(error);
  await expect(page.getByTestId('scene-name')).toHaveText('Robot walk');
}

test('a ?scene= URL failing with HTTP 500 reports the URL and the status; the default example opens', async ({ page }) => {
  await openFailing(page, 'broken.json', { status: 500, contentType: 'text/plain', body: 'no' },
    'test-scenes/broken.json: could not load (HTTP 500 Internal Server Error)', true);
});

test('a ?scene= URL answering an HTML page says so; the default example opens', async ({ page }) => {
  await openFailing(page, 'page.json', { status: 200, contentType: 'text/html', body: '<!doctype html><title>x</title>' },
    'test-scenes/page.json: could not load (the server sent an HTML page, not a scene file; is the address right?)', false);
});

test('a bad file by ?scene= shows the file, place and problem; the default example opens', async ({ page }) => {
  const scene = testScene({ name: 'Bad' }) as { objects: { name: string }[] };
  scene.objects[1].name = scene.objects[0].name;
  await openFailing(page, 'bad.json', { status: 200, contentType: 'application/json', body: JSON.stringify(scene) },
    `bad.json: objects[1].name: duplicate object name "${scene.objects[0].name}" (also objects[0])`, false);
});
