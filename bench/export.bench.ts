// Export speed: frames per second of the studio's exports at 1280x720 in
// headless Chromium (SwiftShader WebGL, Chromium's own WebCodecs encoders):
// WebM (VP9), MP4 (H.264) and the PNG frames zip, each timed from the click
// to the download, over a generated scene of 100 animated objects and 120
// frames; plus how long the page's main thread stayed free meanwhile (the
// longest gap between two animation frames while the export ran).
// Invariants: the scene is generated here (nothing read from public/); the
// studio is the production build; never a pass/fail test.
// Cost: one vite build, one preview server, one Chromium for ~1-3 minutes.
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { chromiumPath } from './chromium';
import { build, preview } from 'vite';
import { chromium, type Page } from '@playwright/test';
import type { BenchReport } from './report';
import { benchScene } from './page.bench';

const root = resolve(import.meta.dirname, '..');
const PORT = 4192;
const OBJECTS = 100;

interface Timing {
  seconds: number;
  frames: number;
  bytes: number;
  longestGapMs: number;
}

/** Clicks `testid` with the current choices and times it until the download arrives. */
async function timeExport(page: Page, testid: string, frames: number): Promise<Timing> {
  // A string, not a function: tsx's name helpers do not exist in the page.
  await page.evaluate(`(() => {
    window.benchGap = 0;
    let last = performance.now();
    const step = (t) => { window.benchGap = Math.max(window.benchGap, t - last); last = t; window.benchRaf = requestAnimationFrame(step); };
    window.benchRaf = requestAnimationFrame(step);
  })()`);
  const pending = page.waitForEvent('download', { timeout: 600_000 });
  const t0 = performance.now();
  await page.getByTestId(testid).click();
  const download = await pending;
  const seconds = (performance.now() - t0) / 1000;
  const longestGapMs = (await page.evaluate('(cancelAnimationFrame(window.benchRaf), window.benchGap)')) as number;
  const stream = await download.createReadStream();
  let bytes = 0;
  for await (const chunk of stream) bytes += (chunk as Buffer).length;
  await page.getByTestId('export-video').waitFor({ state: 'visible' });
  await page.waitForFunction('!document.querySelector("[data-testid=export-video]").disabled');
  return { seconds, frames, bytes, longestGapMs };
}

/** Runs the export benchmark. */
export async function run(): Promise<BenchReport> {
  const tmp = mkdtempSync(join(tmpdir(), 'inbetween-export-bench-'));
  const outDir = join(tmp, 'dist');
  await build({ root, configFile: join(root, 'vite.config.ts'), logLevel: 'silent', build: { outDir, emptyOutDir: true } });
  const scene = JSON.parse(benchScene(OBJECTS));
  scene.timeline = { ...scene.timeline, fps: 24, start: 0, end: 119 };
  writeFileSync(join(outDir, 'bench-export.json'), JSON.stringify(scene));
  const server = await preview({ root, configFile: join(root, 'vite.config.ts'), logLevel: 'silent', build: { outDir }, preview: { port: PORT, strictPort: true, host: '127.0.0.1' } });
  const browser = await chromium.launch({
    executablePath: chromiumPath(),
    args: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist', ...(process.getuid?.() === 0 ? ['--no-sandbox'] : [])],
  });
  try {
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1, acceptDownloads: true });
    await page.goto(`http://127.0.0.1:${PORT}/?scene=bench-export.json`);
    await page.locator('body[data-ready=true]').waitFor({ timeout: 60_000 });
    await page.getByTestId('export-size').selectOption('1280x720');
    const frames = 120;
    const rows: Record<string, string | number>[] = [];
    const add = (what: string, t: Timing) => rows.push({
      export: what, frames: t.frames, seconds: t.seconds, 'frames / s': t.frames / t.seconds,
      'file KB': Math.round(t.bytes / 1024), 'longest main-thread gap (ms)': t.longestGapMs,
    });
    add('WebM (VP9)', await timeExport(page, 'export-video', frames));
    const formats = await page.getByTestId('export-format').locator('option').evaluateAll((os) => os.map((o) => (o as HTMLOptionElement).value));
    if (formats.includes('mp4')) {
      await page.getByTestId('export-format').selectOption('mp4');
      add('MP4 (H.264)', await timeExport(page, 'export-video', frames));
    }
    add('PNG frames zip', await timeExport(page, 'export-frames', frames));
    add('PNG, one frame', await timeExport(page, 'export-png', 1));
    return {
      title: `Export speed at 1280x720, ${OBJECTS} animated objects, ${frames} frames at 24 fps, headless Chromium + SwiftShader`,
      rows,
      notes: [
        'timed from the click to the download (render offscreen with 4x MSAA, read back, encode, mux); frame-exact, so a slow frame makes the export slower, never shorter',
        'longest main-thread gap: the longest interval between two animation frames during the export (the studio stays usable when it is short)',
        'peer: a MediaRecorder canvas recorder runs at wall-clock speed (1x real time = 24 frames / s here) but drops or doubles frames whenever a frame takes longer than 1/24 s',
      ],
      json: { exportFps: Object.fromEntries(rows.map((r) => [r.export, r['frames / s']])) },
    };
  } finally {
    await browser.close();
    await new Promise<void>((done) => server.httpServer.close(() => done()));
    rmSync(tmp, { recursive: true, force: true });
  }
}
