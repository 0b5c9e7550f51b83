// Render layer in the real browser (SwiftShader WebGL2): the demo page
// e2e/pages/render-demo.html draws a fixed scene with every render feature.
// The page is not part of the production build, so this spec serves the repo
// with its own Vite dev server on a free port.
import { test, expect } from './fixtures';
import type { Page } from '@playwright/test';
import { createServer, type ViteDevServer } from 'vite';
import { fileURLToPath } from 'node:url';

let server: ViteDevServer;
let base = '';

test.beforeAll(async () => {
  server = await createServer({
    root: fileURLToPath(new URL('..', import.meta.url)),
    configFile: false,
    logLevel: 'error',
    server: { host: '127.0.0.1', port: 0, hmr: false },
    optimizeDeps: { noDiscovery: true, include: [] },
    cacheDir: 'node_modules/.vite-render-e2e',
  });
  await server.listen();
  base = server.resolvedUrls!.local[0];
});

test.afterAll(async () => {
  await server?.close();
});

async function open(page: Page, query = ''): Promise<void> {
  await page.goto(`${base}e2e/pages/render-demo.html${query}`);
  await expect(page.locator('body[data-ready=true]')).toBeAttached();
}

/** RGBA of the drawing buffer at the CSS position where world point (x, y, z) projects in pane 0. */
function pixelAt(page: Page, x: number, y: number, z: number): Promise<number[]> {
  return page.evaluate(([x, y, z]) => window.demo.pixel(...(window.demo.project(x, y, z) as [number, number])), [x, y, z]);
}

const near = (a: number[], b: number[], tol: number) => a.slice(0, 3).every((v, i) => Math.abs(v - b[i]) <= tol);

test('draws the background, a lit red cube, and mirrored and sheared cubes with correct faces and normals', async ({ page }) => {
  await open(page, '?manip=none');
  const corner = await page.evaluate(() => window.demo.pixel(2, 2));
  expect(near(corner, [28, 31, 38], 1), `corner ${corner}`).toBe(true); // background 0.11, 0.12, 0.15
  const red = await pixelAt(page, 0, 0.5, 0.5); // the red cube's front, facing +Z
  expect(red[0], `red cube ${red}`).toBeGreaterThan(110);
  expect(red[0]).toBeGreaterThan(2.5 * red[1]);
  expect(red[0]).toBeGreaterThan(2.5 * red[2]);
  // The gold twins: the right one is mirrored (det < 0). Its top face must be lit like the left one's.
  const plain = await pixelAt(page, -2.4, 1, 0.2);
  const mirrored = await pixelAt(page, 2.4, 1, 0.2);
  expect(plain[0], `plain ${plain}`).toBeGreaterThan(180);
  expect(near(mirrored, plain, 20), `mirrored ${mirrored} vs plain ${plain}`).toBe(true);
  // The sheared cube (x += 0.8 y) keeps a flat top: with the inverse-transpose normal it shades like the plain top;
  // transforming the normal by the world matrix would tilt it by 39° and change the shade.
  const sheared = await pixelAt(page, 0.6, 0.7, 3.9);
  expect(near(sheared, plain, 8), `sheared ${sheared} vs plain ${plain}`).toBe(true);
});

test('draws the grid axes, the motion path dots and translucent ghosts', async ({ page }) => {
  await open(page, '?manip=none');
  // The X axis line (red) at x = 3: take the reddest pixel across the line.
  const axis = await page.evaluate(() => {
    const [x, y] = window.demo.project(3.5, 0, 0);
    return [-1, 0, 1].map((d) => window.demo.pixel(x, y + d)).sort((a, b) => b[0] - b[1] - (a[0] - a[1]))[0];
  });
  expect(axis[0] - axis[1], `axis ${axis}`).toBeGreaterThan(60);
  // Keyframe dot (yellow, 11 px) at the path's middle key.
  const key = await page.evaluate(() => {
    const p = window.demo.frame.panes[0].dots![1].points;
    return window.demo.pixel(...(window.demo.project(p[3], p[4], p[5]) as [number, number]));
  });
  expect(near(key, [255, 204, 51], 40), `key dot ${key}`).toBe(true);
  // The blue ghost's front face over the dark floor: tinted blue, yet the floor shows through.
  const ghost = await pixelAt(page, -0.9, 0.4, 2.45);
  await page.evaluate(() => {
    window.demo.frame.panes[0].ghosts = [];
    window.demo.draw();
  });
  const floor = await pixelAt(page, -0.9, 0.4, 2.45);
  expect(ghost[2], `ghost ${ghost} over floor ${floor}`).toBeGreaterThan(floor[2] + 30);
  expect(ghost[2]).toBeGreaterThan(ghost[0] + 25);
  expect(ghost[2], 'translucent, not opaque').toBeLessThan(170);
});

test('picks the item under the pointer, per pane', async ({ page }) => {
  await open(page, '?manip=none&panes=2');
  const picks = await page.evaluate(() => {
    const d = window.demo;
    const at = (x: number, y: number, z: number, pane = 0) => d.pick(...(d.project(x, y, z, pane) as [number, number]));
    return [at(0, 0.5, 0.5), at(2.4, 0.5, 0.2), at(0, 0.7, -2.6), at(0, 0.5, 0.5, 1), d.pick(2, 2), d.pick(-5, 5)];
  });
  expect(picks).toEqual([
    { pane: 0, item: 0 },
    { pane: 0, item: 2 },
    { pane: 0, item: 3 },
    { pane: 1, item: 0 },
    { pane: 0, item: -1 },
    { pane: -1, item: -1 },
  ]);
});

test('manipulator handles are drawn where hit testing finds them, hovered in yellow', async ({ page }) => {
  await open(page, '?manip=translate&hover=1');
  const result = await page.evaluate(() => {
    const d = window.demo;
    const m = d.frame.panes[0].manipulator!;
    // Sample along each handle's shaft in screen space, halfway out.
    const o = d.project(0, 0.5, 0);
    const tips = [d.project(1, 0.5, 0), d.project(0, 1.5, 0), d.project(0, 0.5, 1)];
    return tips.map((t, axis) => {
      const len = Math.hypot(t[0] - o[0], t[1] - o[1]);
      const s = (m.size * 0.5) / len;
      const x = o[0] + (t[0] - o[0]) * s, y = o[1] + (t[1] - o[1]) * s;
      return { axis, hit: d.hit(x, y), pixel: d.pixel(x, y) };
    });
  });
  expect(result.map((r) => r.hit)).toEqual([0, 1, 2]);
  const [x, y, z] = result.map((r) => r.pixel);
  expect(x[0], `x handle ${x}`).toBeGreaterThan(x[1] + 60); // red
  expect(near(y, [255, 219, 51], 50), `hovered y handle ${y}`).toBe(true); // yellow
  expect(z[2], `z handle ${z}`).toBeGreaterThan(z[0] + 60); // blue
});

test('survives losing and restoring the WebGL context', async ({ page }) => {
  await open(page, '?manip=none');
  const before = await pixelAt(page, 0, 0.5, 0.5);
  await page.evaluate(() => window.demo.lose());
  await expect.poll(() => page.evaluate(() => window.demo.renderer.contextLost)).toBe(true);
  await page.evaluate(() => window.demo.restore());
  await expect.poll(() => page.evaluate(() => window.demo.renderer.contextLost)).toBe(false);
  // onContextRestored redrew the frame from the retained meshes.
  await expect.poll(() => pixelAt(page, 0, 0.5, 0.5)).toEqual(before);
});

test('a shader that fails to compile throws with the info log', async ({ page }) => {
  await open(page, '?manip=none');
  const message = await page.evaluate(() => window.demo.shaderError());
  expect(message).toMatch(/vertex shader failed to compile/);
  expect(message).toMatch(/undefinedThing/);
});

test('a program started ahead (prepareProgram) fails as one made at once: the stage that did not compile, else the link', async ({ page }) => {
  await open(page, '?manip=none');
  const vs = '#version 300 es\nout vec3 v;\nvoid main() { v = vec3(1.0); gl_Position = vec4(0.0); }';
  const badFs = '#version 300 es\nprecision mediump float;\nout vec4 o;\nvoid main() { o = vec4(missingThing); }';
  const mismatchedFs = '#version 300 es\nprecision mediump float;\nin vec4 v;\nout vec4 o;\nvoid main() { o = v; }';
  for (const prepared of [false, true]) {
    const vertex = await page.evaluate((p) => window.demo.shaderError(undefined, undefined, p), prepared);
    expect(vertex).toMatch(/^WebGL: vertex shader failed to compile:\n.*undefinedThing/s);
    const fragment = await page.evaluate(([v, f, p]) => window.demo.shaderError(v, f, p), [vs, badFs, prepared] as const);
    expect(fragment).toMatch(/^WebGL: fragment shader failed to compile:\n.*missingThing/s);
    const link = await page.evaluate(([v, f, p]) => window.demo.shaderError(v, f, p), [vs, mismatchedFs, prepared] as const);
    expect(link).toMatch(/^WebGL: program failed to link:\n/);
  }
});

test('a program started ahead (prepareProgram) links with the same active uniforms as one made at once', async ({ page }) => {
  await open(page, '?manip=none');
  expect(await page.evaluate(() => window.demo.preparedUniforms())).toEqual({ direct: ['uA', 'uColor', 'uM'], prepared: ['uA', 'uColor', 'uM'], distinct: true });
});

test.describe('at device scale factor 2', () => {
  test.use({ deviceScaleFactor: 2 });
  test('sizes the drawing buffer from clientWidth x devicePixelRatio', async ({ page }) => {
    await open(page, '?manip=none');
    const size = await page.evaluate(() => [window.demo.renderer.canvas.width, window.demo.renderer.canvas.height]);
    expect(size).toEqual([1600, 1000]);
    expect(await page.evaluate(() => window.demo.pick(...(window.demo.project(0, 0.5, 0.5) as [number, number])))).toEqual({ pane: 0, item: 0 });
  });
});

test('golden: the demo scene with the translate manipulator', async ({ page }) => {
  await open(page);
  await expect(page.locator('canvas')).toHaveScreenshot('render-demo.png', { maxDiffPixelRatio: 0.005 });
});

test('golden: two panes with the rotate manipulator, Z ring hovered', async ({ page }) => {
  await open(page, '?manip=rotate&hover=2&panes=2');
  await expect(page.locator('canvas')).toHaveScreenshot('render-panes-rotate.png', { maxDiffPixelRatio: 0.005 });
});

test('1,000 objects: instanced into a few draw calls; frame time reported', async ({ page }) => {
  await open(page, '?scene=bench&n=1000');
  const r = await page.evaluate(() => ({ bench: window.demo.bench(10), stats: { ...window.demo.renderer.stats } }));
  expect(r.stats.instances).toBe(1000);
  expect(r.stats.culled).toBe(0);
  expect(r.stats.drawCalls).toBeLessThanOrEqual(12);
  const note = `1000 objects, 800x500 CSS px, MSAA: ${r.bench.frameMs.toFixed(1)} ms/frame until pixels are ready, ` +
    `${r.bench.cpuMs.toFixed(2)} ms CPU in render(), ${r.stats.drawCalls} draw calls, ${r.stats.triangles} triangles`;
  test.info().annotations.push({ type: 'performance', description: note });
  console.log(note);
});
