// The studio page's cost: production JavaScript gzipped (the studio entry and
// every chunk index.html loads), beside a minimal three.js page (WebGLRenderer,
// a Phong material, an AnimationMixer) built the same way in the same run; and
// frame time in headless Chromium (SwiftShader) playing a generated scene of
// 1,000 animated objects.
// Invariants: both pages are built by vite with the same target into
// temporary folders and measured with node:zlib at level 9; the frame-time
// scene is generated here (nothing is read from public/). Never a pass/fail test.
// Cost: two vite builds, one preview server, one Chromium for ~6 s.
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { chromiumPath } from './chromium';
import { build, preview } from 'vite';
import { buildStudio, cssGzip, kib, pageJs } from './firstload';
import { chromium } from '@playwright/test';
import type { BenchReport } from './report';

const root = resolve(import.meta.dirname, '..');
const OBJECTS = 1000;
const PORT = 4191;
/** rAF intervals measured while playing. */
const FRAMES = 240;

const THREE_PAGE = `
import { WebGLRenderer, Scene, PerspectiveCamera, Mesh, BoxGeometry, MeshPhongMaterial, DirectionalLight,
  AmbientLight, AnimationMixer, AnimationClip, VectorKeyframeTrack, QuaternionKeyframeTrack, Clock } from 'three';
const renderer = new WebGLRenderer({ canvas: document.getElementById('viewport') });
const scene = new Scene();
const camera = new PerspectiveCamera(45, innerWidth / innerHeight, 0.1, 100);
camera.position.set(0, 2, 8);
scene.add(new AmbientLight(0x404040), new DirectionalLight(0xffffff, 1));
const box = new Mesh(new BoxGeometry(), new MeshPhongMaterial({ color: 0xcc3333, shininess: 32 }));
scene.add(box);
const clip = new AnimationClip('move', 2, [
  new VectorKeyframeTrack('.position', [0, 1, 2], [0, 0, 0, 2, 1, 0, 0, 0, 0]),
  new QuaternionKeyframeTrack('.quaternion', [0, 2], [0, 0, 0, 1, 0, 1, 0, 0]),
]);
const mixer = new AnimationMixer(box);
mixer.clipAction(clip).play();
const clock = new Clock();
renderer.setAnimationLoop(() => { mixer.update(clock.getDelta()); renderer.render(scene, camera); });
`;

async function buildThree(dir: string): Promise<{ files: number; raw: number; gzip: number }> {
  mkdirSync(dir, { recursive: true });
  writeFileSync(join(dir, 'index.html'), '<!doctype html><canvas id="viewport"></canvas><script type="module" src="./main.js"></script>');
  writeFileSync(join(dir, 'main.js'), THREE_PAGE);
  const outDir = join(dir, 'dist');
  await build({
    root: dir, configFile: false, logLevel: 'silent', base: './',
    resolve: { alias: { three: join(root, 'node_modules/three/build/three.module.js') } },
    build: { outDir, emptyOutDir: true, target: 'es2022' },
  });
  return pageJs(outDir, 'index.html');
}

/** A scene of `n` animated cubes and spheres in a grid, each with three rotating, moving keys. */
export function benchScene(n: number): string {
  const side = Math.ceil(Math.sqrt(n));
  const objects = Array.from({ length: n }, (_, i) => {
    const x = (i % side) - side / 2, z = Math.floor(i / side) - side / 2;
    const key = (frame: number, angle: number, y: number) => {
      const c = Math.cos(angle), s = Math.sin(angle);
      return { frame, matrix: [c * 0.4, 0, -s * 0.4, 0, 0, 0.4, 0, 0, s * 0.4, 0, c * 0.4, 0, x, y, z, 1] };
    };
    return {
      name: `obj${i}`, parent: null, mesh: i % 2 ? 'Sphere' : 'Cube', material: `m${i % 4}`,
      matrix: key(0, 0, 0).matrix,
      keyframes: [key(0, 0, 0), key(30, Math.PI / 2, 1), key(60, Math.PI, 0)],
    };
  });
  return JSON.stringify({
    format: 'inbetween-scene', version: 1, name: `Bench ${n}`,
    timeline: { fps: 60, start: 0, end: 60, interpolation: 'polar-slerp' },
    materials: [0, 1, 2, 3].map((k) => ({ name: `m${k}`, color: [0.3 + 0.15 * k, 0.5, 0.8 - 0.15 * k], shininess: 32 })),
    objects,
    cameras: [{ name: 'Top', matrix: [1, 0, 0, 0, 0, 0.6, 0.8, 0, 0, -0.8, 0.6, 0, 0, 30, 22, 1], fovY: 50, near: 0.1, far: 500 }],
  });
}

interface FrameTimes {
  meanMs: number;
  p95Ms: number;
  mainThreadMs: number;
}

async function frameTime(outDir: string): Promise<FrameTimes> {
  writeFileSync(join(outDir, 'bench-1000.json'), benchScene(OBJECTS));
  const server = await preview({ root, configFile: join(root, 'vite.config.ts'), logLevel: 'silent', build: { outDir }, preview: { port: PORT, strictPort: true, host: '127.0.0.1' } });
  const browser = await chromium.launch({
    executablePath: chromiumPath(),
    args: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist', ...(process.getuid?.() === 0 ? ['--no-sandbox'] : [])],
  });
  try {
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
    await page.goto(`http://127.0.0.1:${PORT}/?scene=bench-1000.json`);
    await page.locator('body[data-ready=true]').waitFor({ timeout: 60_000 });
    const name = await page.getByTestId('scene-name').textContent();
    if (name !== `Bench ${OBJECTS}`) throw new Error(`the bench scene did not open (the page shows "${name}")`);
    const cdp = await page.context().newCDPSession(page);
    await cdp.send('Performance.enable');
    const task = async () => ((await cdp.send('Performance.getMetrics')).metrics.find((m) => m.name === 'TaskDuration')?.value ?? 0);
    await page.keyboard.press('\\');
    const t0 = await task();
    // A string, not a function: tsx's name helpers do not exist in the page.
    const times = (await page.evaluate(`new Promise((done) => {
      const out = [];
      const step = (t) => { out.push(t); if (out.length < ${FRAMES + 1}) requestAnimationFrame(step); else done(out); };
      requestAnimationFrame(step);
    })`)) as number[];
    const busy = (await task()) - t0;
    await page.keyboard.press('\\');
    const intervals = times.slice(1).map((t, i) => t - times[i]).sort((a, b) => a - b);
    const mean = intervals.reduce((a, b) => a + b, 0) / intervals.length;
    return {
      meanMs: mean,
      p95Ms: intervals[Math.floor(intervals.length * 0.95)],
      mainThreadMs: (busy * 1000) / intervals.length,
    };
  } finally {
    await browser.close();
    await new Promise<void>((done) => server.httpServer.close(() => done()));
  }
}

/** Runs the page benchmark. */
export async function run(): Promise<BenchReport[]> {
  const tmp = mkdtempSync(join(tmpdir(), 'inbetween-bench-'));
  try {
    const studio = await buildStudio(join(tmp, 'studio'));
    const three = await buildThree(join(tmp, 'three'));
    const frames = await frameTime(join(tmp, 'studio'));
    const kb = kib;
    const cssGz = cssGzip(join(tmp, 'studio'));
    return [
      {
        title: 'Studio page size (production build, gzip -9)',
        rows: [
          { page: 'Inbetween studio (index.html)', 'js files': studio.files, 'raw KB': kb(studio.raw), 'gzip KB': kb(studio.gzip) },
          { page: 'three.js: renderer + Phong + AnimationMixer', 'js files': three.files, 'raw KB': kb(three.raw), 'gzip KB': kb(three.gzip) },
        ],
        notes: [
          `goal: studio < 60 KB gzipped; ratio three.js / studio = ${(three.gzip / studio.gzip).toFixed(2)} (same vite, same run)`,
          `studio CSS: ${kb(cssGz)} KB gzipped (not counted above)`,
        ],
        json: { studioJsGzipBytes: studio.gzip, threeJsGzipBytes: three.gzip },
      },
      {
        title: `Studio frame time, ${OBJECTS} animated objects, headless Chromium + SwiftShader, 1280x800`,
        rows: [
          { measure: 'mean rAF interval while playing (ms)', value: frames.meanMs },
          { measure: 'p95 rAF interval (ms)', value: frames.p95Ms },
          { measure: 'main-thread busy per frame (ms)', value: frames.mainThreadMs },
          { measure: 'frames drawn per second', value: 1000 / frames.meanMs },
        ],
        notes: ['every rAF advances the 60 fps scene, so each interval is one engine update + one draw of all 1,000 objects'],
        json: { frameMeanMs: frames.meanMs, frameP95Ms: frames.p95Ms, frameMainThreadMs: frames.mainThreadMs },
      },
    ];
  } finally {
    rmSync(tmp, { recursive: true, force: true });
  }
}
