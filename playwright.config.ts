// Browser tests: the production build served by `vite preview`, driven in the
// system Chromium (CHROMIUM_PATH, else `chromium` on PATH) with WebGL2 on
// SwiftShader. Fixed viewport and device scale factor so screenshots compare.
import { defineConfig } from '@playwright/test';
import { chromiumPath } from './bench/chromium';

const args = [
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--ignore-gpu-blocklist',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  '--disable-dev-shm-usage',
];
if (process.getuid?.() === 0) args.push('--no-sandbox');

// PW_PORT lets several checkouts or people run the suite at once: each port
// builds into its own folder and serves it, and keeps its own results folder
// (Playwright empties it when a run starts, which would pull a running copy's
// files away).
const port = Number(process.env.PW_PORT ?? 4173);
const outDir = port === 4173 ? 'dist' : `dist-${port}`;
const resultsDir = port === 4173 ? 'test-results' : `test-results-${port}`;

export default defineConfig({
  testDir: 'e2e',
  outputDir: resultsDir,
  snapshotPathTemplate: '{testDir}/screenshots/{testFilePath}/{arg}{ext}',
  // Upper bounds that only end a hung test, never waits: no test waits for time to pass,
  // so on a loaded machine a test is slower, not wrong (docs/testing.md).
  timeout: 180_000,
  expect: { timeout: 30_000, toHaveScreenshot: { maxDiffPixelRatio: 0.01, threshold: 0.2, animations: 'disabled' } },
  fullyParallel: false,
  workers: process.env.CI ? 1 : 2,
  retries: 0,
  reporter: [['list']],
  use: {
    baseURL: `http://127.0.0.1:${port}`,
    viewport: { width: 1280, height: 800 },
    deviceScaleFactor: 1,
    acceptDownloads: true,
    launchOptions: { executablePath: chromiumPath(), args },
  },
  webServer: {
    command: `npx vite build --bypass-lock --outDir ${outDir} --emptyOutDir && npx vite preview --bypass-lock --outDir ${outDir} --host 127.0.0.1 --port ${port} --strictPort`,
    url: `http://127.0.0.1:${port}/`,
    reuseExistingServer: false,
    timeout: 600_000, // a build on a loaded machine, maybe beside another copy's
  },
});
