// The viewport draws what the engine computes: WebGL pixels read back, and
// example scenes at frame F drawn exactly like the same scenes posed
// statically with the engine's matrices of frame F (evaluated here in Node by
// the same scene and anim code the page runs).
import type { Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { createEngine, parseScene } from '../src/scene';
import {
  canvasShot, decodePng, expect, expectCanvasChange, expectFrame, openScene, pixelDifference, projectToPage, test, testScene, waitReady, type TestCamera,
} from './fixtures';

const scenesDir = join(import.meta.dirname, '..', 'public', 'scenes');

/** The scene file with every object's keys replaced by one key holding its local matrix at `frame`. */
function posedStatically(file: string, frame: number): string {
  const text = readFileSync(join(scenesDir, file), 'utf8');
  const r = parseScene(text, file);
  if (!r.ok) throw new Error(`${file} does not load`);
  const engine = createEngine(r.scene);
  engine.setFrame(frame);
  engine.update();
  const json = JSON.parse(text) as { name: string; objects: { matrix: number[]; keyframes?: unknown[] }[] };
  json.objects.forEach((o, i) => {
    const m = Array.from(engine.local(i));
    o.matrix = m;
    o.keyframes = [{ frame: 0, matrix: m }];
  });
  return JSON.stringify(json);
}

async function pixels(page: Page): Promise<Uint8Array> {
  return decodePng(await canvasShot(page)).data;
}

async function goToFrame(page: Page, frame: number): Promise<void> {
  await page.keyboard.press('Home');
  for (let i = 0; i < frame; i++) await page.keyboard.press(']');
  await expectFrame(page, frame);
}

test('WebGL draws: background, lit objects, read back with readPixels', async ({ page }) => {
  const scene = testScene();
  await openScene(page, scene);
  const camera = (scene.cameras as TestCamera[])[0];
  const box = await projectToPage(page, camera, [-2, 0.5, 0.5]);
  const canvasBox = (await page.locator('canvas#viewport').boundingBox())!;
  const read = (x: number, y: number) => page.evaluate(([px, py]) => {
    const canvas = document.getElementById('viewport') as HTMLCanvasElement;
    const gl = canvas.getContext('webgl2')!;
    const out = new Uint8Array(4);
    gl.readPixels(Math.round(px), canvas.height - 1 - Math.round(py), 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, out);
    return Array.from(out);
  }, [x, y] as const);
  const sky = await read(canvasBox.width - 4, 4);
  expect(sky[3]).toBe(255);
  expect(Math.max(...sky.slice(0, 3))).toBeLessThan(80); // the dark background
  const red = await read(box.x - canvasBox.x, box.y - canvasBox.y);
  expect(red[0]).toBeGreaterThan(red[1] + 40); // the red box, lit
  expect(red[0]).toBeGreaterThan(red[2] + 40);
});

for (const [file, frame] of [['robot.json', 30], ['shear.json', 40], ['mirror.json', 60]] as const) {
  test(`${file} at frame ${frame} is drawn exactly where the engine puts it`, async ({ page }) => {
    await page.goto(`/?scene=scenes/${file}`);
    await waitReady(page);
    await expectFrame(page, 0);
    const start = await pixels(page);
    await goToFrame(page, frame);
    const animated = await pixels(page);
    await openScene(page, posedStatically(file, frame), `static-${file}`);
    await expectFrame(page, 0);
    const posed = await pixels(page);
    const total = posed.length / 4;
    expect(pixelDifference(animated, posed, 8), 'animated vs posed statically').toBeLessThanOrEqual(total * 0.0005);
    expect(pixelDifference(start, posed, 8), 'the check can tell frames apart').toBeGreaterThan(total * 0.002);
  });
}

test('the viewport survives a lost and restored WebGL context', async ({ page }) => {
  await openScene(page, testScene());
  const before = await canvasShot(page);
  await page.evaluate(() => new Promise<void>((done) => {
    const canvas = document.getElementById('viewport') as HTMLCanvasElement;
    const ext = canvas.getContext('webgl2')!.getExtension('WEBGL_lose_context')!;
    canvas.addEventListener('webglcontextlost', () => setTimeout(() => ext.restoreContext(), 50), { once: true });
    canvas.addEventListener('webglcontextrestored', () => done(), { once: true });
    ext.loseContext();
  }));
  await expect.poll(async () => (await canvasShot(page)).equals(before), { message: 'redrawn as before' }).toBe(true);
  await page.keyboard.press(']');
  await expectCanvasChange(page, before);
});
