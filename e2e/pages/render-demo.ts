// Render demo page (tests and development only; not part of the production
// build): draws a fixed scene with every render feature — lit cubes, a mirrored
// cube, a sheared cube, a sheared sphere, the other primitives, the grid, ghosts, a motion path
// with dots, the selection outline and a manipulator — or a 1,000-object
// benchmark scene, and exposes `window.demo` for e2e/render.spec.ts.
// Query: ?manip=translate|rotate|scale|none, ?hover=0..2, ?panes=1|2,
// ?scene=demo|bench, ?n=1000.
import { mat4 } from 'gl-matrix';
import {
  FlyController, manipulatorBasis, perspective, Renderer,
  type DrawItem, type FrameDesc, type Ghost, type ManipulatorKind, type Pane, type PickResult,
} from '../../src/render';
import { hitManipulator } from '../../src/render/handlehit';
import { projectPoint, viewProjection } from '../../src/render/ray';
import { createProgram, prepareProgram } from '../../src/render/program';

const params = new URLSearchParams(location.search);
const canvas = document.getElementById('viewport') as HTMLCanvasElement;
const renderer = new Renderer(canvas, { onContextRestored: () => draw() });

const f64 = () => new Float64Array(16);
const rgb = (r: number, g: number, b: number) => new Float32Array([r, g, b]);

/** T(x, y, z) · R_y(yaw) · S(sx, sy, sz), optionally with shear x += k·y before the scale. */
function pose(x: number, y: number, z: number, yawDeg: number, sx = 1, sy = 1, sz = 1, shear = 0): Float64Array {
  const m = f64();
  mat4.fromTranslation(m, [x, y, z]);
  mat4.rotateY(m, m, (yawDeg * Math.PI) / 180);
  const h = f64();
  mat4.identity(h);
  h[4] = shear; // column 1, row 0: x += shear * y
  mat4.multiply(m, m, h);
  mat4.scale(m, m, [sx, sy, sz]);
  return m;
}

function demoItems(): DrawItem[] {
  const gold = rgb(0.85, 0.62, 0.18);
  return [
    { mesh: 'Cube', world: pose(0, 0.5, 0, 30), color: rgb(0.85, 0.12, 0.1), shininess: 48, selected: true },
    { mesh: 'Cube', world: pose(-2.4, 0.5, 0.2, 30), color: gold, shininess: 24 },
    { mesh: 'Cube', world: pose(2.4, 0.5, 0.2, 30, -1, 1, 1), color: gold, shininess: 24 },
    { mesh: 'Sphere', world: pose(0, 0.7, -2.6, 0, 1.5, 1.3, 1, 0.7), color: rgb(0.2, 0.7, 0.3), shininess: 64 },
    { mesh: 'Torus', world: pose(-2.8, 0.3, -2.4, 20, 1.6, 1.6, 1.6), color: rgb(0.55, 0.3, 0.8), shininess: 32 },
    { mesh: 'Cylinder', world: pose(2.8, 0.6, -2.4, 0, 0.8, 1.2, 0.8), color: rgb(0.15, 0.6, 0.75), shininess: 16 },
    { mesh: 'Plane', world: pose(-2.6, 0.01, 2.4, 15, 1.4, 1, 1.4), color: rgb(0.7, 0.7, 0.72), shininess: 8 },
    { mesh: 'Cube', world: pose(0.6, 0.35, 3.9, 30, 0.7, 0.7, 0.7, 0.8), color: gold, shininess: 24 },
  ];
}

function demoGhosts(): Ghost[] {
  return [
    { mesh: 'Cube', world: pose(-0.9, 0.5, 2.0, 10), color: [0.35, 0.55, 1, 0.35] },
    { mesh: 'Cube', world: pose(1.0, 0.5, 1.9, 50), color: [1, 0.55, 0.2, 0.35] },
  ];
}

/** A parabola-ish motion path from (-3, 0.5, 2.2) to (3, 0.5, 2.2) and its frame dots. */
function pathPoints(n: number): Float64Array {
  const out = new Float64Array(3 * n);
  for (let i = 0; i < n; i++) {
    const t = i / (n - 1);
    out.set([-3 + 6 * t, 0.5 + 1.2 * Math.sin(Math.PI * t), 2.2 - 1.6 * Math.sin(Math.PI * t)], 3 * i);
  }
  return out;
}

function benchItems(n: number): DrawItem[] {
  const meshes = ['Cube', 'Sphere', 'Cylinder', 'Torus'];
  const side = Math.ceil(Math.cbrt(n));
  let seed = 7;
  const random = () => ((seed = (seed * 16807) % 2147483647) / 2147483647);
  return Array.from({ length: n }, (_, i) => {
    const [x, y, z] = [i % side, Math.floor(i / side) % side, Math.floor(i / side / side)];
    const c = 1.6 * (side - 1) / 2;
    return {
      mesh: meshes[i % 4],
      world: pose(1.6 * x - c, 1.6 * y + 0.6, 1.6 * z - c, 360 * random(), 0.6 + 0.6 * random(), 0.6 + 0.6 * random(), 0.6 + 0.6 * random(), random() - 0.5),
      color: rgb(0.3 + 0.7 * random(), 0.3 + 0.7 * random(), 0.3 + 0.7 * random()),
      shininess: 32,
      selected: i === 0,
    };
  });
}

function camera(eye: [number, number, number], target: [number, number, number]): Float64Array {
  const m = f64();
  mat4.lookAt(m, eye, target, [0, 1, 0]);
  return m;
}

const scene = params.get('scene') ?? 'demo';
const count = Number(params.get('n') ?? 1000);
const kindParam = params.get('manip') ?? 'translate';
const paneCount = Number(params.get('panes') ?? 1);
const items = scene === 'bench' ? benchItems(count) : demoItems();
const path = pathPoints(41);
const keys = new Float64Array([...path.subarray(0, 3), ...path.subarray(60, 63), ...path.subarray(120, 123)]);
const basis = manipulatorBasis(new Float64Array(9), 'world', mat4.identity(f64()));
const radius = scene === 'bench' ? 1.6 * Math.ceil(Math.cbrt(count)) : 0;

function makePane(i: number): Pane {
  const w = canvas.clientWidth / paneCount;
  const h = canvas.clientHeight;
  // The bench lattice spans `radius` units from y = 0.6 up: frame all of it.
  const eye: [number, number, number] = scene === 'bench' ? [radius * 1.1, radius * 1.3, radius * 1.9] : [5, 4, 7];
  const target: [number, number, number] = scene === 'bench' ? [0, radius / 2, 0] : [0, 0.4, 0];
  return {
    viewport: { x: i * w, y: 0, width: w, height: h },
    view: camera(eye, target),
    proj: perspective(f64(), 45, w / h, 0.1, 500),
    background: i === 0 ? [0.11, 0.12, 0.15] : [0.14, 0.11, 0.11],
    items,
    grid: true,
    ghosts: scene === 'bench' ? [] : demoGhosts(),
    lines: scene === 'bench' ? [] : [{ points: path, color: [1, 0.85, 0.3] }],
    dots: scene === 'bench' ? [] : [{ points: path, color: [0.95, 0.95, 0.95], size: 4 }, { points: keys, color: [1, 0.8, 0.2], size: 11 }],
    manipulator: kindParam === 'none' || scene === 'bench' ? null : {
      kind: kindParam as ManipulatorKind, origin: [0, 0.5, 0], basis, size: 90, hovered: Number(params.get('hover') ?? -1),
    },
  };
}

const frame: FrameDesc = { panes: Array.from({ length: paneCount }, (_, i) => makePane(i)) };

function draw(): number {
  const start = performance.now();
  renderer.render(frame);
  return performance.now() - start;
}

const vp = f64();
const out = new Float64Array(3);
const loseContext = renderer.gl.getExtension('WEBGL_lose_context');
const pixel = new Uint8Array(4);

/** Turns every bench object a little (so packing and upload are real per-frame work). */
function animate(step: number): void {
  const turn = mat4.fromYRotation(f64(), 0.01 * step);
  for (const item of items) mat4.multiply(item.world as Float64Array, item.world as Float64Array, turn);
}

/** Hooks for e2e/render.spec.ts. */
const demo = {
  frame,
  renderer,
  draw,
  /** CSS pixel position of a world point in pane i. */
  project(x: number, y: number, z: number, i = 0): number[] {
    const p = frame.panes[i];
    viewProjection(vp, p.view, p.proj);
    projectPoint(out, vp, x, y, z, p.viewport.width, p.viewport.height);
    return [out[0] + p.viewport.x, out[1] + p.viewport.y];
  },
  /** RGBA of the drawing-buffer pixel under CSS position (x, y). */
  pixel(x: number, y: number): number[] {
    const gl = renderer.gl;
    const ratio = canvas.width / canvas.clientWidth;
    gl.readPixels(Math.floor(x * ratio), canvas.height - 1 - Math.floor(y * ratio), 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
    return Array.from(pixel);
  },
  pick(x: number, y: number): PickResult {
    return renderer.pick(frame, x, y);
  },
  hit(x: number, y: number): number {
    const p = frame.panes[0];
    return p.manipulator ? hitManipulator(p.manipulator, p.view, p.proj, p.viewport.width, p.viewport.height, x - p.viewport.x, y - p.viewport.y) : -1;
  },
  /** Loses the context through WEBGL_lose_context (kept: a lost context hands out no extensions). */
  lose(): void {
    loseContext?.loseContext();
  },
  restore(): void {
    loseContext?.restoreContext();
  },
  /** Average ms per frame over `frames` animated frames: CPU submission, and until the pixels are done (readPixels sync). */
  bench(frames: number): { cpuMs: number; frameMs: number; drawCalls: number; instances: number } {
    for (let i = 0; i < 3; i++) { animate(1); draw(); demo.pixel(0, 0); }
    let cpu = 0;
    const start = performance.now();
    for (let i = 0; i < frames; i++) {
      animate(1);
      cpu += draw();
      demo.pixel(0, 0);
    }
    const total = performance.now() - start;
    return { cpuMs: cpu / frames, frameMs: total / frames, drawCalls: renderer.stats.drawCalls, instances: renderer.stats.instances };
  },
  /** The error a shader that does not compile throws (the driver's info log included); `prepared`: started ahead by prepareProgram. */
  shaderError(vs = '#version 300 es\nvoid main() { gl_Position = vec4(undefinedThing); }', fs = '#version 300 es\nvoid main() {}', prepared = false): string {
    try {
      if (prepared) prepareProgram(renderer.gl, vs, fs);
      createProgram(renderer.gl, vs, fs);
      return 'compiled';
    } catch (e) {
      return (e as Error).message;
    }
  },
  /** A program built with and without prepareProgram: its uniform names, each way, and whether the two programs differ. */
  preparedUniforms(): { direct: string[]; prepared: string[]; distinct: boolean } {
    const vs = '#version 300 es\nuniform mat4 uM;\nuniform vec3 uA[2];\nvoid main() { gl_Position = uM * vec4(uA[0] + uA[1], 1.0); }';
    const fs = '#version 300 es\nprecision mediump float;\nuniform vec4 uColor;\nout vec4 o;\nvoid main() { o = uColor; }';
    const direct = createProgram(renderer.gl, vs, fs);
    prepareProgram(renderer.gl, vs, fs);
    const prepared = createProgram(renderer.gl, vs, fs);
    return { direct: [...direct.uniforms.keys()].sort(), prepared: [...prepared.uniforms.keys()].sort(), distinct: direct.program !== prepared.program };
  },
  /** A fly camera from pane 0's pose, so tests can check controllers against the renderer. */
  fly(): FlyController {
    const f = new FlyController();
    const cam = f64();
    mat4.invert(cam, frame.panes[0].view as Float64Array);
    f.setFromCameraMatrix(cam);
    return f;
  },
};

declare global {
  interface Window {
    demo: typeof demo;
  }
}
window.demo = demo;
draw();
document.body.dataset.ready = 'true';
