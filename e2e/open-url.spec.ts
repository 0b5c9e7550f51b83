// The `?scene=` start scene is fetched and parsed by the parse worker itself,
// from the page's first moment (src/ui/files/early.ts, urlwork.ts): the
// scene opens with its timelines, the page's open measure names that path,
// the autosave keeps the file; a failing URL, an HTML page and a bad file
// by URL give the same clear lines as before (URL and status; file, place
// and problem) and the default example opens instead.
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

test('a ?scene= URL failing with HTTP 500 reports the URL and the status; the default example opens', async ({ page }) => {
  await page.route('**/test-scenes/broken.json', (route) => route.fulfill({ status: 500, contentType: 'text/plain', body: 'no' }));
  await page.goto('/?scene=test-scenes/broken.json');
  await waitReady(page);
  await expect(page.getByTestId('error')).toHaveText('test-scenes/broken.json: could not load (HTTP 500 Internal Server Error)');
  await expect(page.getByTestId('scene-name')).toHaveText('Robot walk');
});

test('a ?scene= URL answering an HTML page says so; the default example opens', async ({ page }) => {
  await page.route('**/test-scenes/page.json', (route) => route.fulfill({ status: 200, contentType: 'text/html', body: '<!doctype html><title>x</title>' }));
  await page.goto('/?scene=test-scenes/page.json');
  await waitReady(page);
  await expect(page.getByTestId('error')).toContainText('test-scenes/page.json: could not load (the server sent an HTML page, not a scene file; is the address right?)');
  await expect(page.getByTestId('scene-name')).toHaveText('Robot walk');
});

test('a bad file by ?scene= shows the file, place and problem; the default example opens', async ({ page }) => {
  const scene = testScene({ name: 'Bad' }) as { objects: { name: string }[] };
  scene.objects[1].name = scene.objects[0].name;
  await page.route('**/test-scenes/bad.json', (route) => route.fulfill({ status: 200, contentType: 'application/json', body: JSON.stringify(scene) }));
  await page.goto('/?scene=test-scenes/bad.json');
  await waitReady(page);
  await expect(page.getByTestId('error')).toContainText(`bad.json: objects[1].name: duplicate object name "${scene.objects[0].name}" (also objects[0])`);
  await expect(page.getByTestId('scene-name')).toHaveText('Robot walk');
});
