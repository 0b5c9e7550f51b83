// Scale: the studio with a generated crowd of 10,000 objects x 20 keys
// (about 24 MB of JSON), beside a three.js page (a Mesh per object, one
// AnimationMixer with a clip per object) built from the same file in the same
// run. Measures, in headless Chromium (SwiftShader):
// - open: navigation start -> first frame drawn with the scene, the longest
//   long task (PerformanceObserver 'longtask') during the open and the 2 s
//   after it (autosave included), and the JS heap after a GC (CDP);
// - playback: main-thread ms per frame as the thread CPU time (Chromium trace
//   events' tdur, so a loaded machine descheduling the page does not count)
//   of the page's animation-frame callbacks (the frame loop's own work:
//   engine, draw list, culling, instance upload, UI sync; GPU work runs in the
//   GPU process and is not waited for) and of all main-thread tasks (style,
//   layout, paint included), beside wall-clock figures; interleaved rounds,
//   GC before each, one page playing at a time;
// - interactions: `n`, Ctrl+Z, a click in the outliner, a wheel scroll of the
//   outliner: main-thread CPU from the input to two frames later and its
//   longest task; of it, the input handlers' own CPU (EventDispatch), the
//   costliest frame callback and style + layout + paint, apart; and wall time
//   (handler plus next frame callback, longest long task);
// - the dope sheet at the same scale (opened by its toggle): a click on a
//   row's key and a wheel scroll of its rows, split the same way; beside the
//   sums above, style + layout + paint counted once (the trace nests Paint
//   in Paint, and a forced layout inside a handler or frame callback is
//   already theirs), so handler + frame + that is the interaction's whole CPU;
// - an inspector edit: Enter in the selected object's translation field.
// Invariants: the scene is generated here (no file is read from public/ or
// outside the repository); both pages load the same file, served gzipped once
// (precompressed, as a static host would); never a pass/fail test.
// Cost: two vite builds, one preview server, ~2-4 minutes of Chromium.
import { cpSync, mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { chromiumPath } from './chromium';
import { type Plugin, build, preview } from 'vite';
import { gzipSync } from 'node:zlib';
import { chromium, type Browser, type CDPSession, type Page } from '@playwright/test';
import type { BenchReport } from './report';

const root = resolve(import.meta.dirname, '..');
const OBJECTS = Number(process.env.SCALE_OBJECTS ?? 10_000);
const KEYS = 20;
/** The preview server's port: BENCH_PORT, else 4193 (two benches at once need two ports). */
const PORT = Number(process.env.BENCH_PORT ?? 4193);
/** Frames measured per playback round, and rounds per page (interleaved). */
const FRAMES = 60;
const ROUNDS = 3;
const SCENE_FILE = 'bench-scale.json';

/** Column-major T * R(axis y then x) * S, as a 16-number array. */
function trs(t: number[], yaw: number, pitch: number, s: number[]): number[] {
  const cy = Math.cos(yaw), sy = Math.sin(yaw), cp = Math.cos(pitch), sp = Math.sin(pitch);
  // R = Ry * Rx, columns
  const r = [cy, 0, -sy, sy * sp, cp, cy * sp, sy * cp, -sp, cy * cp];
  return [
    r[0] * s[0], r[1] * s[0], r[2] * s[0], 0,
    r[3] * s[1], r[4] * s[1], r[5] * s[1], 0,
    r[6] * s[2], r[7] * s[2], r[8] * s[2], 0,
    t[0], t[1], t[2], 1,
  ];
}

const round = (v: number) => Math.round(v * 1e6) / 1e6;

/** A crowd of `n` objects in a grid, each with `keys` keys (every 10 frames) of turning, bobbing, stretching cubes and spheres. */
export function scaleScene(n: number, keys: number): string {
  const side = Math.ceil(Math.sqrt(n));
  const objects = Array.from({ length: n }, (_, i) => {
    const x = (i % side) - side / 2, z = Math.floor(i / side) - side / 2;
    const keyframes = Array.from({ length: keys }, (_, k) => {
      const phase = k * 0.7 + i * 0.013;
      const m = trs([x, 0.3 * Math.sin(phase), z], k * 0.6 + i * 0.01, 0.3 * Math.sin(phase * 1.3), [0.3 + 0.1 * Math.sin(phase), 0.35, 0.3]);
      return { frame: 10 * k, matrix: m.map(round) };
    });
    return {
      name: `obj${i}`, parent: null, mesh: i % 2 ? 'Sphere' : 'Cube', material: `m${i % 4}`,
      matrix: keyframes[0].matrix, keyframes,
    };
  });
  const h = side * 0.9;
  return JSON.stringify({
    format: 'inbetween-scene', version: 1, name: `Crowd ${n}`,
    timeline: { fps: 60, start: 0, end: 10 * (keys - 1), interpolation: 'polar-slerp' },
    materials: [0, 1, 2, 3].map((k) => ({ name: `m${k}`, color: [0.3 + 0.15 * k, 0.5, 0.8 - 0.15 * k], shininess: 32 })),
    objects,
    // NB: this camera's -z axis is (0, 0.8, -0.6): it looks up, away from the grid, so both pages cull
    // every object and the playback rows measure evaluation and culling, not drawing or instance upload.
    // Looking down instead ([1,0,0,0, 0,0.6,-0.8,0, 0,0.8,0.6,0, ...]) makes SwiftShader's rasterizing
    // of 10,000 meshes on the CPU the whole frame (studio rAF ~244 ms, three.js ~2.2 s), on which these
    // trace measures do not hold (three.js read 0.2 ms per frame): a drawn-crowd measure is still to build.
    cameras: [{ name: 'Top', matrix: [1, 0, 0, 0, 0, 0.6, 0.8, 0, 0, -0.8, 0.6, 0, 0, h, h * 0.75, 1], fovY: 50, near: 0.1, far: 4 * h }],
  });
}

// The three.js peer: reads the same scene file; a Mesh per object (shared
// geometry and material), one AnimationMixer, one clip per object with
// position, quaternion and scale tracks from each key's decomposed matrix.
const THREE_PAGE = `
import { WebGLRenderer, Scene, PerspectiveCamera, Mesh, BoxGeometry, SphereGeometry, MeshPhongMaterial, Color,
  AmbientLight, DirectionalLight, AnimationMixer, AnimationClip, VectorKeyframeTrack, QuaternionKeyframeTrack,
  Matrix4, Vector3, Quaternion, Clock } from 'three';
const data = await (await fetch('../${SCENE_FILE}')).json();
const renderer = new WebGLRenderer({ canvas: document.getElementById('viewport'), antialias: true });
renderer.setSize(innerWidth, innerHeight, false);
const scene = new Scene();
const cam = data.cameras[0];
const camera = new PerspectiveCamera(cam.fovY, innerWidth / innerHeight, cam.near, cam.far);
new Matrix4().fromArray(cam.matrix).decompose(camera.position, camera.quaternion, camera.scale);
scene.add(new AmbientLight(0x404040), new DirectionalLight(0xffffff, 1));
const geometries = { Cube: new BoxGeometry(), Sphere: new SphereGeometry(0.5, 32, 16) };
const materials = new Map(data.materials.map((m) => [m.name, new MeshPhongMaterial({ color: new Color(...m.color), shininess: m.shininess })]));
const mixer = new AnimationMixer(scene);
const m4 = new Matrix4(), p = new Vector3(), q = new Quaternion(), s = new Vector3();
for (const o of data.objects) {
  const mesh = new Mesh(geometries[o.mesh], materials.get(o.material));
  mesh.name = o.name;
  scene.add(mesh);
  const times = [], pos = [], quat = [], scl = [];
  for (const k of o.keyframes) {
    m4.fromArray(k.matrix).decompose(p, q, s);
    times.push(k.frame / data.timeline.fps); pos.push(p.x, p.y, p.z); quat.push(q.x, q.y, q.z, q.w); scl.push(s.x, s.y, s.z);
  }
  const clip = new AnimationClip(o.name, -1, [
    new VectorKeyframeTrack('.position', times, pos),
    new QuaternionKeyframeTrack('.quaternion', times, quat),
    new VectorKeyframeTrack('.scale', times, scl),
  ]);
  mixer.clipAction(clip, mesh).play();
}
const clock = new Clock();
const loop = () => { mixer.update(Math.min(0.1, clock.getDelta())); renderer.render(scene, camera); document.body.dataset.ready = 'true'; };
window.__play = (on) => { clock.getDelta(); renderer.setAnimationLoop(on ? loop : null); };
renderer.setAnimationLoop(loop);
`;

async function buildThree(dir: string, outDir: string): Promise<void> {
  mkdirSync(dir, { recursive: true });
  writeFileSync(join(dir, 'index.html'), '<!doctype html><style>html,body{margin:0;height:100%}canvas{width:100%;height:100%;display:block}</style><canvas id="viewport"></canvas><script type="module" src="./main.js"></script>');
  writeFileSync(join(dir, 'main.js'), THREE_PAGE);
  await build({
    root: dir, configFile: false, logLevel: 'silent', base: './',
    resolve: { alias: { three: join(root, 'node_modules/three/build/three.module.js') } },
    build: { outDir, emptyOutDir: true, target: 'es2022' },
  });
}

// Installed before any page script: wraps requestAnimationFrame to time each
// callback, observes long tasks, and notes when body[data-ready] first appears.
const PROBE = `
window.__bench = { on: false, frames: [], longtasks: [], readyAt: 0 };
{
  const raf = window.requestAnimationFrame.bind(window);
  window.requestAnimationFrame = (cb) => raf((t) => {
    const a = performance.now();
    try { cb(t); } finally { const b = performance.now(); window.__bench.frames.push([a, b - a]); }
  });
  new PerformanceObserver((list) => {
    for (const e of list.getEntries()) window.__bench.longtasks.push([e.startTime, e.duration]);
  }).observe({ type: 'longtask', buffered: true });
  const watch = () => new MutationObserver(() => {
    if (!window.__bench.readyAt && document.body.dataset.ready === 'true') window.__bench.readyAt = performance.now();
  }).observe(document.body, { attributes: true, attributeFilter: ['data-ready'] });
  if (document.body) watch(); else document.addEventListener('DOMContentLoaded', watch);
}
`;

interface Opened {
  page: Page;
  cdp: CDPSession;
  openMs: number;
  longestTaskMs: number;
  heapMB: number;
  /** Main-thread CPU (thread time) of every task from navigation to 2 s after the first frame, and the longest task's. */
  openCpuMs: number;
  longestTaskCpuMs: number;
}

async function taskSeconds(cdp: CDPSession): Promise<number> {
  return (await cdp.send('Performance.getMetrics')).metrics.find((m) => m.name === 'TaskDuration')?.value ?? 0;
}

async function gc(cdp: CDPSession): Promise<void> {
  await cdp.send('HeapProfiler.collectGarbage');
}

async function open(browser: Browser, url: string): Promise<Opened> {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
  page.on('pageerror', (e) => console.error(`page error: ${e.message}`));
  await page.addInitScript(PROBE);
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Performance.enable');
  await cdp.send('HeapProfiler.enable');
  await browser.startTracing(page, { categories: TRACE_CATEGORIES });
  await page.goto(url);
  await page.locator('body[data-ready=true]').waitFor({ timeout: 180_000 });
  const openMs = (await page.evaluate('window.__bench.readyAt')) as number;
  // Let what follows the open (the autosave's first write) run, then read the long tasks.
  await page.evaluate('new Promise((done) => setTimeout(done, 2000))');
  const tasks = (await page.evaluate('window.__bench.longtasks')) as [number, number][];
  // Where the studio's open went (parser.ts performance measures; none on the three.js page).
  const parts = await page.evaluate(`performance.getEntriesByType('measure').filter((m) => m.name.startsWith('scene-open')).map((m) => [m.name, Math.round(m.startTime), Math.round(m.duration), m.detail])`);
  if ((parts as unknown[]).length) console.error(`scale: open parts [name, start, ms, worker] ${JSON.stringify(parts)}`);
  const longestTaskMs = Math.max(0, ...tasks.filter(([t]) => t < openMs + 2000).map(([, d]) => d));
  const trace = traceCpu((await browser.stopTracing()).toString('utf8'));
  await gc(cdp);
  const heap = await cdp.send('Runtime.getHeapUsage');
  return {
    page, cdp, openMs, longestTaskMs, heapMB: heap.usedSize / 2 ** 20,
    openCpuMs: trace.taskUs / 1000, longestTaskCpuMs: trace.longestTaskUs / 1000,
  };
}

interface FrameCost {
  /** Mean wall-clock ms of the rAF callbacks per frame (timed in the page). */
  mainMs: number;
  /** Mean thread CPU ms of the rAF callbacks per frame (trace events' thread time: immune to the OS descheduling the page). */
  mainCpuMs: number;
  /** CDP TaskDuration per frame (all main-thread work, wall clock). */
  taskMs: number;
  /** Thread CPU ms of every main-thread task per frame (style, layout, paint included). */
  taskCpuMs: number;
  /** Mean rAF interval. */
  intervalMs: number;
}

interface TraceEvent {
  name: string;
  ph: string;
  pid: number;
  tid: number;
  dur?: number;
  tdur?: number;
}

interface TraceFile {
  traceEvents: (TraceEvent & { args?: { name?: string } })[];
}

/** What a trace says about the page's main thread (the renderer main thread with the most task CPU time). */
interface TraceCpu {
  /** FireAnimationFrame events and their thread time, µs. */
  frames: number;
  frameUs: number;
  /** Every top-level task's thread time, µs, and the longest one. */
  taskUs: number;
  longestTaskUs: number;
  /** Input event dispatch (EventDispatch: the handlers' own work), µs, and the longest FireAnimationFrame, µs. */
  inputUs: number;
  longestFrameUs: number;
  /** Style, layout and paint (UpdateLayoutTree, Layout, PrePaint, Paint, Layerize), µs. */
  renderUs: number;
  /** Style, layout and paint not nested in another counted event (render, EventDispatch, FireAnimationFrame), µs. */
  renderOuterUs: number;
}

const RENDER_EVENTS = new Set(['UpdateLayoutTree', 'Layout', 'PrePaint', 'Paint', 'Layerize']);

function traceCpu(json: string): TraceCpu {
  const all = (JSON.parse(json) as TraceFile).traceEvents;
  const mains = new Set(all.filter((e) => e.ph === 'M' && e.name === 'thread_name' && e.args?.name === 'CrRendererMain').map((e) => `${e.pid}:${e.tid}`));
  const isTask = (e: TraceEvent) => e.name === 'RunTask' || e.name === 'ThreadControllerImpl::RunTask';
  const cpu = (e: TraceEvent) => e.tdur ?? e.dur ?? 0;
  const perThread = new Map<string, number>();
  for (const e of all) {
    const key = `${e.pid}:${e.tid}`;
    if (e.ph === 'X' && isTask(e) && mains.has(key)) perThread.set(key, (perThread.get(key) ?? 0) + cpu(e));
  }
  const thread = [...perThread].sort((a, b) => b[1] - a[1])[0]?.[0] ?? '';
  const out: TraceCpu = { frames: 0, frameUs: 0, taskUs: 0, longestTaskUs: 0, inputUs: 0, longestFrameUs: 0, renderUs: 0, renderOuterUs: 0 };
  out.renderOuterUs = outerRenderUs(all.filter((e) => e.ph === 'X' && `${e.pid}:${e.tid}` === thread) as TimedEvent[], cpu);
  for (const e of all) {
    if (e.ph !== 'X' || `${e.pid}:${e.tid}` !== thread) continue;
    if (e.name === 'FireAnimationFrame') {
      out.frames++;
      out.frameUs += cpu(e);
      out.longestFrameUs = Math.max(out.longestFrameUs, cpu(e));
    } else if (e.name === 'EventDispatch') out.inputUs += cpu(e);
    else if (RENDER_EVENTS.has(e.name)) out.renderUs += cpu(e);
    else if (isTask(e)) {
      out.taskUs += cpu(e);
      out.longestTaskUs = Math.max(out.longestTaskUs, cpu(e));
    }
  }
  return out;
}

interface TimedEvent extends TraceEvent {
  ts: number;
}

/** Thread time of the render events that no other render, input-dispatch or frame-callback event encloses (nesting by wall-clock span). */
function outerRenderUs(events: TimedEvent[], cpu: (e: TraceEvent) => number): number {
  const counted = events.filter((e) => RENDER_EVENTS.has(e.name) || e.name === 'EventDispatch' || e.name === 'FireAnimationFrame')
    .sort((a, b) => a.ts - b.ts || (b.dur ?? 0) - (a.dur ?? 0));
  let openUntil = -Infinity, us = 0;
  for (const e of counted) {
    const end = e.ts + (e.dur ?? 0);
    if (e.ts < openUntil) continue; // inside an enclosing counted event
    openUntil = end;
    if (RENDER_EVENTS.has(e.name)) us += cpu(e);
  }
  return us;
}

const TRACE_CATEGORIES = ['devtools.timeline', 'disabled-by-default-devtools.timeline', 'toplevel'];

/** Measures FRAMES frames of whatever the page is playing. */
async function frames(browser: Browser, o: Opened): Promise<FrameCost> {
  await gc(o.cdp);
  await o.page.evaluate('new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done)))');
  await o.page.evaluate('window.__bench.frames.length = 0');
  await browser.startTracing(o.page, { categories: TRACE_CATEGORIES });
  const t0 = await taskSeconds(o.cdp);
  const list = (await o.page.evaluate(`new Promise((done) => {
    const step = () => { if (window.__bench.frames.length < ${FRAMES + 1}) requestAnimationFrame(step); else done(window.__bench.frames.slice(0, ${FRAMES})); };
    requestAnimationFrame(step);
  })`)) as [number, number][];
  const busy = (await taskSeconds(o.cdp)) - t0;
  const cpu = traceCpu((await browser.stopTracing()).toString('utf8'));
  // Each frame runs the app's callback and the probe's own tiny step callback; group by frame start.
  const byFrame = new Map<number, number>();
  for (const [at, d] of list) byFrame.set(Math.round(at), (byFrame.get(Math.round(at)) ?? 0) + d);
  const starts = [...byFrame.keys()].sort((a, b) => a - b);
  const n = Math.max(1, starts.length - 1);
  const main = [...byFrame.values()].reduce((a, b) => a + b, 0) / byFrame.size;
  const traced = Math.max(1, cpu.frames);
  return {
    mainMs: main, mainCpuMs: cpu.frameUs / 1000 / traced, taskMs: (busy * 1000) / n, taskCpuMs: cpu.taskUs / 1000 / traced,
    intervalMs: (starts[starts.length - 1] - starts[0]) / n,
  };
}

interface Interaction {
  ms: number;
  longestTaskMs: number;
  /** Main-thread CPU of every task from the input to two frames later, and of the longest one. */
  cpuMs?: number;
  longestTaskCpuMs?: number;
  /** Of that: the input handlers' own CPU (every EventDispatch), the costliest frame callback's, and style + layout + paint. */
  handlerCpuMs?: number;
  frameCpuMs?: number;
  renderCpuMs?: number;
  /** Style + layout + paint counted once (outside handlers and frame callbacks, Paint not doubled). */
  renderOuterCpuMs?: number;
}

/**
 * Runs `act` (real input through Playwright) and measures the handler's time
 * (window capture listener -> the end of the dispatch) plus the next frame
 * callback, and the longest long task from the input to two frames later.
 */
async function interaction(browser: Browser, page: Page, type: string, act: () => Promise<void>): Promise<Interaction> {
  await page.evaluate(`(() => {
    const b = window.__bench;
    b.ia = { t0: 0, t1: 0 };
    const first = () => { b.ia.t0 = performance.now(); queueMicrotask(() => {}); };
    window.addEventListener('${type}', first, { capture: true, once: true });
    window.addEventListener('${type}', () => { b.ia.t1 = performance.now(); }, { once: true });
  })()`);
  await browser.startTracing(page, { categories: TRACE_CATEGORIES });
  await act();
  const r = (await page.evaluate(`new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(() => {
    const b = window.__bench, ia = b.ia;
    const end = ia.t1 || performance.now();
    const next = b.frames.find(([at]) => at >= end);
    const tasks = b.longtasks.filter(([t, d]) => t + d >= ia.t0);
    done({ ms: (end - ia.t0) + (next ? next[1] : 0), longestTaskMs: Math.max(0, ...tasks.map(([, d]) => d)) });
  })))`)) as Interaction;
  const trace = traceCpu((await browser.stopTracing()).toString('utf8'));
  return {
    ...r, cpuMs: trace.taskUs / 1000, longestTaskCpuMs: trace.longestTaskUs / 1000,
    handlerCpuMs: trace.inputUs / 1000, frameCpuMs: trace.longestFrameUs / 1000, renderCpuMs: trace.renderUs / 1000,
    renderOuterCpuMs: trace.renderOuterUs / 1000,
  };
}

interface Studio extends Opened {
  frame: FrameCost[];
  key: Interaction;
  undo: Interaction;
  select: Interaction;
  scroll: Interaction;
}

async function studioInteractions(browser: Browser, o: Opened): Promise<Omit<Studio, keyof Opened | 'frame'>> {
  const page = o.page;
  const outliner = page.getByTestId('outliner');
  const box = (await outliner.boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height * 0.6);
  const scroll = await interaction(browser, page, 'wheel', () => page.mouse.wheel(0, 20_000));
  // Pick the last row the page shows after the scroll (a far object).
  const rows = page.getByTestId('object-item');
  await page.evaluate('new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done)))');
  const far = await page.evaluate(`(() => {
    const r = document.querySelector('[data-testid=outliner]').getBoundingClientRect();
    const vis = [...document.querySelectorAll('[data-testid=object-item]')].filter((e) => { const b = e.getBoundingClientRect(); return b.top >= r.top && b.bottom <= r.bottom && b.height > 0; });
    return vis.length ? vis[vis.length - 1].getAttribute('data-name') : null;
  })()`) as string | null;
  if (!far) throw new Error('no outliner row is visible after scrolling');
  const select = await interaction(browser, page, 'click', () => rows.and(page.locator(`[data-name="${far}"]`)).click());
  await page.keyboard.press(']');
  // The step's redraw (a frame change: every world and the whole pack) lands before `n`'s window, not in it.
  await page.evaluate('new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done)))');
  const key = await interaction(browser, page, 'keydown', () => page.keyboard.press('n'));
  const undo = await interaction(browser, page, 'keydown', () => page.keyboard.press('Control+z'));
  return { key, undo, select, scroll };
}

/**
 * A second selection in the outliner by a bare mouse press: the mouse is moved
 * over another row in view first (hover and Playwright's checks stay outside
 * the measured window), then pressed and released.
 */
async function outlinerPress(browser: Browser, page: Page): Promise<Interaction> {
  const at = (await page.evaluate(`(() => {
    const r = document.querySelector('[data-testid=outliner] .tree-scroll').getBoundingClientRect();
    const rows = [...document.querySelectorAll('[data-testid=object-item][aria-selected=false]')].map((e) => e.getBoundingClientRect())
      .filter((b) => b.top >= r.top && b.bottom <= r.bottom && b.height > 0);
    const b = rows[Math.floor(rows.length / 2)];
    return b ? [b.left + b.width / 2, b.top + b.height / 2] : null;
  })()`)) as [number, number] | null;
  if (!at) throw new Error('no unselected outliner row is in view');
  await page.mouse.move(at[0], at[1]);
  await page.evaluate('new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done)))');
  return interaction(browser, page, 'click', async () => {
    await page.mouse.down();
    await page.mouse.up();
  });
}

/**
 * An edit in the inspector: the selected object's translation x typed into
 * its field (outside the measured window), then Enter, which poses the
 * object (engine, viewport, outliner and the inspector's own fields follow).
 */
async function inspectorEdit(browser: Browser, page: Page): Promise<Interaction> {
  const tx = page.getByLabel('Translation x');
  const value = Number(await tx.inputValue());
  await tx.focus();
  await tx.fill(String(Number.isFinite(value) ? Math.round(value) + 1.5 : 1.5));
  await page.evaluate('new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done)))');
  const edit = await interaction(browser, page, 'keydown', () => page.keyboard.press('Enter'));
  const state = await page.getByTestId('key-state').textContent();
  if (!state?.includes('unkeyed pose')) throw new Error(`the inspector edit did not pose the object (key state "${state}")`);
  await page.keyboard.press('Escape');
  return edit;
}

/** Opens the dope sheet (its toggle) at full scale, then a wheel scroll of its rows and a click on a key in view. */
async function dopeSheetInteractions(browser: Browser, page: Page): Promise<{ dsScroll: Interaction; dsKey: Interaction }> {
  await page.getByTestId('dopesheet-toggle').click();
  await page.getByTestId('dopesheet-key').first().waitFor({ timeout: 60_000 });
  const raf2 = () => page.evaluate('new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done)))');
  await raf2();
  const rows = (await page.locator('[data-testid=dopesheet] .ds-scroll').boundingBox())!;
  await page.mouse.move(rows.x + rows.width / 2, rows.y + rows.height / 2);
  const dsScroll = await interaction(browser, page, 'wheel', () => page.mouse.wheel(0, 20_000));
  await raf2();
  // A key in the middle of the rows in view, pressed at its centre by the mouse (no locator checks in the measured window).
  const at = (await page.evaluate(`(() => {
    const box = document.querySelector('[data-testid=dopesheet] .ds-scroll').getBoundingClientRect();
    const keys = [...document.querySelectorAll('[data-testid=dopesheet-key]')].map((k) => k.getBoundingClientRect())
      .filter((b) => b.top >= box.top && b.bottom <= box.bottom && b.left > box.left + 200 && b.right < box.right - 20);
    const b = keys[Math.floor(keys.length / 2)];
    return b ? [b.left + b.width / 2, b.top + b.height / 2] : null;
  })()`)) as [number, number] | null;
  if (!at) throw new Error('no dope sheet key is in view after scrolling');
  await page.mouse.move(at[0], at[1]);
  await raf2();
  const dsKey = await interaction(browser, page, 'pointerdown', async () => {
    await page.mouse.down();
    await page.mouse.up();
  });
  if ((await page.locator('[data-testid=dopesheet-key][aria-selected=true]').count()) !== 1) throw new Error('the dope sheet click did not select one key');
  return { dsScroll, dsKey };
}

const DS_LABELS = { dsKey: 'dope sheet click on a key', dsScroll: 'dope sheet wheel scroll', press: 'outliner press on another row (mouse already over it)', edit: 'inspector edit (Enter in a field)' } as const;

/** Stage results on stderr (SCALE_PROGRESS=1), so a long run shows something before its end. */
const progress = (line: string) => process.env.SCALE_PROGRESS && console.error(`scale: ${line}`);

const LABELS = { key: '`n`', undo: 'Ctrl+Z', select: 'outliner click on a far row', scroll: 'outliner wheel scroll' } as const;

/** The two table rows of one interaction: CPU and longest task / wall; the handler, frame and render split. */
function interactionRows(label: string, m: Interaction): BenchReport['rows'] {
  return [{
    measure: `${label}: CPU ms (longest task CPU) / wall ms (longest long task)`,
    studio: `${fmt(m.cpuMs)} (${fmt(m.longestTaskCpuMs)}) / ${fmt(m.ms)} (${fmt(m.longestTaskMs)})`,
    'three.js': '',
  }, {
    measure: `${label}: CPU ms of the handlers / the next frame callback / style+layout+paint`,
    studio: `${fmt(m.handlerCpuMs)} / ${fmt(m.frameCpuMs)} / ${fmt(m.renderCpuMs)}`,
    'three.js': '',
  }];
}
const fmt = (v: number | undefined) => (v === undefined ? '-' : v.toFixed(1));

const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

/** Runs the scale benchmark. */
export async function run(): Promise<BenchReport> {
  const tmp = mkdtempSync(join(tmpdir(), 'inbetween-scale-'));
  const outDir = join(tmp, 'studio');
  await build({ root, configFile: join(root, 'vite.config.ts'), logLevel: 'silent', build: { outDir, emptyOutDir: true } });
  await buildThree(join(tmp, 'three-src'), join(tmp, 'three-dist'));
  cpSync(join(tmp, 'three-dist'), join(outDir, 'three'), { recursive: true });
  const text = scaleScene(OBJECTS, KEYS);
  writeFileSync(join(outDir, SCENE_FILE), text);
  // The scene goes out gzipped once, as a static host serves a precompressed file: the preview
  // server would otherwise gzip 25 MB on every request, 1.6-2.2 s of CPU on the 2 cores the pages share.
  const gzipped = gzipSync(text, { level: 6 });
  const precompressed: Plugin = {
    name: 'bench-precompressed-scene',
    configurePreviewServer(server) {
      server.middlewares.use((req, res, next) => {
        if (!req.url?.endsWith(`/${SCENE_FILE}`) || !/\bgzip\b/.test(String(req.headers['accept-encoding']))) return next();
        res.writeHead(200, { 'Content-Type': 'application/json', 'Content-Encoding': 'gzip', 'Content-Length': gzipped.length });
        res.end(gzipped);
      });
    },
  };
  const server = await preview({ root, configFile: join(root, 'vite.config.ts'), logLevel: 'silent', plugins: [precompressed], build: { outDir }, preview: { port: PORT, strictPort: true, host: '127.0.0.1' } });
  const browser = await chromium.launch({
    executablePath: chromiumPath(),
    args: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist', ...(process.getuid?.() === 0 ? ['--no-sandbox'] : [])],
  });
  try {
    const base = `http://127.0.0.1:${PORT}`;
    const studio = await open(browser, `${base}/?scene=${SCENE_FILE}`);
    const name = await studio.page.getByTestId('scene-name').textContent();
    if (name !== `Crowd ${OBJECTS}`) throw new Error(`the scale scene did not open (the page shows "${name}")`);
    const three = await open(browser, `${base}/three/index.html`);
    await three.page.evaluate('window.__play(false)');
    // One page plays at a time (2 cores): the studio by its play key, three.js by its loop.
    const studioFrames: FrameCost[] = [], threeFrames: FrameCost[] = [];
    for (let r = 0; r < ROUNDS; r++) {
      await studio.page.bringToFront();
      await studio.page.keyboard.press('\\');
      studioFrames.push(await frames(browser, studio));
      await studio.page.keyboard.press('\\');
      await three.page.bringToFront();
      await three.page.evaluate('window.__play(true)');
      threeFrames.push(await frames(browser, three));
      await three.page.evaluate('window.__play(false)');
    }
    await three.page.close();
    await studio.page.bringToFront();
    progress(`open ${JSON.stringify({ studio: [studio.openMs, studio.longestTaskMs, studio.heapMB], three: [three.openMs, three.longestTaskMs, three.heapMB] })}`);
    progress(`frames ${JSON.stringify({ studioFrames, threeFrames })}`);
    const ia = await studioInteractions(browser, studio);
    progress(`interactions ${JSON.stringify(ia)}`);
    const press = await outlinerPress(browser, studio.page);
    const edit = await inspectorEdit(browser, studio.page);
    const ds = await dopeSheetInteractions(browser, studio.page);
    progress(`dope sheet ${JSON.stringify({ press, edit, ...ds })}`);
    const all = { ...ia, ...ds, press, edit };
    const inAll = (x: Interaction) => (x.handlerCpuMs ?? 0) + (x.frameCpuMs ?? 0) + (x.renderOuterCpuMs ?? 0);
    const main = median(studioFrames.map((f) => f.mainMs)), threeMain = median(threeFrames.map((f) => f.mainMs));
    const cpu = median(studioFrames.map((f) => f.mainCpuMs)), threeCpu = median(threeFrames.map((f) => f.mainCpuMs));
    const taskCpu = median(studioFrames.map((f) => f.taskCpuMs)), threeTaskCpu = median(threeFrames.map((f) => f.taskCpuMs));
    const ratios = studioFrames.map((f, r) => threeFrames[r].mainCpuMs / f.mainCpuMs);
    const task = median(studioFrames.map((f) => f.taskMs)), threeTask = median(threeFrames.map((f) => f.taskMs));
    const interval = median(studioFrames.map((f) => f.intervalMs)), threeInterval = median(threeFrames.map((f) => f.intervalMs));
    const mb = (text.length / 2 ** 20).toFixed(1);
    return {
      title: `Scale: ${OBJECTS.toLocaleString('en-US')} objects x ${KEYS} keys (${mb} MB), headless Chromium + SwiftShader, 1280x800`,
      rows: [
        { measure: 'open: navigation -> first frame (wall ms)', studio: studio.openMs, 'three.js': three.openMs },
        { measure: 'open: main-thread CPU, navigation -> first frame + 2 s (ms)', studio: studio.openCpuMs, 'three.js': three.openCpuMs },
        { measure: 'open: longest task, CPU (ms)', studio: studio.longestTaskCpuMs, 'three.js': three.longestTaskCpuMs },
        { measure: 'open: longest long task, wall (ms)', studio: studio.longestTaskMs, 'three.js': three.longestTaskMs },
        { measure: 'JS heap after open + GC (MB)', studio: studio.heapMB, 'three.js': three.heapMB },
        { measure: 'playback: frame callbacks, thread CPU per frame (ms)', studio: cpu, 'three.js': threeCpu },
        { measure: 'playback: all main-thread tasks, thread CPU per frame (ms)', studio: taskCpu, 'three.js': threeTaskCpu },
        { measure: 'playback: frame callbacks, wall clock per frame (ms)', studio: main, 'three.js': threeMain },
        { measure: 'playback: main-thread task wall time per frame (ms)', studio: task, 'three.js': threeTask },
        { measure: 'playback: rAF interval (ms)', studio: interval, 'three.js': threeInterval },
        ...(['key', 'undo', 'select', 'scroll'] as const).flatMap((k) => interactionRows(LABELS[k], ia[k])),
        ...interactionRows(DS_LABELS.edit, edit),
        ...(['dsKey', 'dsScroll'] as const).flatMap((k) => interactionRows(DS_LABELS[k], ds[k])),
        ...(['key', 'undo', 'select', 'press', 'edit', 'scroll', 'dsKey', 'dsScroll'] as const).map((k) => ({
          measure: `${k in DS_LABELS ? DS_LABELS[k as keyof typeof DS_LABELS] : LABELS[k as keyof typeof LABELS]}: in all, handlers + frame callback + style+layout+paint counted once (ms)`,
          studio: `${fmt(inAll(all[k]))} (${fmt(all[k].handlerCpuMs)} + ${fmt(all[k].frameCpuMs)} + ${fmt(all[k].renderOuterCpuMs)})`,
          'three.js': '',
        })),
      ],
      notes: [
        `frame callback CPU ratio three.js / studio = ${(threeCpu / cpu).toFixed(2)} (goal >= 3; medians of ${ROUNDS} interleaved rounds of ${FRAMES} frames, GC before each; per round ${ratios.map((r) => r.toFixed(2)).join(', ')})`,
        'thread CPU: trace events\' thread time on the page\'s main thread (FireAnimationFrame, RunTask), so a loaded machine that deschedules the page does not inflate it; GL calls are queued to the GPU process, not waited for',
        'goals: open <= 3000 ms with no long task over 200 ms; frame callback <= 8 ms; n, undo, select, scroll <= 16 ms and no long task',
        'outliner press: a second selection, the mouse moved over the row before the measured window (the click above includes the move, the hover and Playwright\'s checks, and the first showing of the inspector\'s fields)',
        'inspector edit: a new translation x typed into the selected object\'s field before the measured window, then Enter (the object is posed); goal <= 16 ms in all and no long task',
        'dope sheet: opened by its toggle after the interactions above; its key click is a mouse press at the key\'s centre (no locator checks in the window); goal <= 16 ms in all and no long task, like the outliner\'s',
        '"in all" counts each style / layout / paint event once: the sums in the rows above also count the trace\'s nested Paint events and the layouts forced inside handlers and frame callbacks',
      ],
      json: {
        scale: {
          objects: OBJECTS, keys: OBJECTS * KEYS, openMs: studio.openMs, longestTaskMs: studio.longestTaskMs,
          heapMB: studio.heapMB, frameMainMs: cpu, frameTaskMs: taskCpu, threeFrameMainMs: threeCpu, threeFrameTaskMs: threeTaskCpu,
          frameWallMs: main, threeFrameWallMs: threeMain,
          openCpuMs: studio.openCpuMs, longestTaskCpuMs: studio.longestTaskCpuMs,
          keyMs: ia.key.cpuMs, undoMs: ia.undo.cpuMs, selectMs: ia.select.cpuMs, scrollMs: ia.scroll.cpuMs,
          keyHandlerMs: ia.key.handlerCpuMs, undoHandlerMs: ia.undo.handlerCpuMs, selectHandlerMs: ia.select.handlerCpuMs, scrollHandlerMs: ia.scroll.handlerCpuMs,
          selectFrameMs: ia.select.frameCpuMs, scrollFrameMs: ia.scroll.frameCpuMs,
          keyWallMs: ia.key.ms,
          dsKeyMs: ds.dsKey.cpuMs, dsScrollMs: ds.dsScroll.cpuMs,
          keyInAllMs: inAll(ia.key), undoInAllMs: inAll(ia.undo), selectInAllMs: inAll(ia.select), scrollInAllMs: inAll(ia.scroll),
          dsKeyInAllMs: inAll(ds.dsKey), dsScrollInAllMs: inAll(ds.dsScroll), pressInAllMs: inAll(press), editInAllMs: inAll(edit),
        },
      },
    };
  } finally {
    await browser.close();
    await new Promise<void>((done) => server.httpServer.close(() => done()));
    rmSync(tmp, { recursive: true, force: true });
  }
}
