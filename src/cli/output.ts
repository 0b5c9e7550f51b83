// The bake command's output: every object's local (and optionally world)
// matrix at each requested frame, as JSON text with plain numbers.
// Invariants: frames are A + k·S (computed, not accumulated, rounded to 1e-9) up to B; object
// names are written as JSON strings (any name is safe, "__proto__" included);
// numbers are shortest round-trip, -0 written as 0. Cost: O(frames × objects).
import type { Mode } from '../anim/mode';
import { type Scene, createEngine } from '../scene';

/** What to bake: frame range (inclusive), step, mode override, world matrices. */
export interface BakeRequest {
  frames: [number, number];
  step: number;
  mode: Mode | null;
  world: boolean;
}

/**
 * The frames A, A+S, ... up to B (B included when it lies on the grid),
 * rounded to 1e-9 so that steps such as 0.1 print as 0.3, not 0.30000000000000004.
 */
export function bakeFrames(a: number, b: number, step: number): number[] {
  const count = Math.floor((b - a) / step + 1e-9) + 1;
  return Array.from({ length: count }, (_, k) => Math.round((a + k * step) * 1e9) / 1e9);
}

/** Evaluates the scene and writes the bake JSON text (with a trailing newline). */
export function bakeScene(scene: Scene, request: BakeRequest): string {
  const engine = createEngine(scene);
  const n = scene.objects.length;
  const frames = bakeFrames(request.frames[0], request.frames[1], request.step);
  const local = new Float64Array(16 * n);
  const world = new Float64Array(16 * n);
  const locals: string[][] = scene.objects.map(() => []);
  const worlds: string[][] = scene.objects.map(() => []);
  for (const f of frames) {
    engine.evaluateAll(f, local, request.world ? world : undefined, request.mode ?? undefined);
    for (let i = 0; i < n; i++) {
      locals[i].push(row(local, i));
      if (request.world) worlds[i].push(row(world, i));
    }
  }
  const parts = [`  "frames": [${frames.map(num).join(', ')}]`, `  "objects": ${block(scene, locals)}`];
  if (request.world) parts.push(`  "world": ${block(scene, worlds)}`);
  return `{\n${parts.join(',\n')}\n}\n`;
}

function num(x: number): string {
  return x === 0 ? '0' : String(x);
}

function row(buf: Float64Array, i: number): string {
  return `[${Array.from(buf.subarray(16 * i, 16 * i + 16), num).join(', ')}]`;
}

function block(scene: Scene, rows: string[][]): string {
  if (rows.length === 0) return '{}';
  const entries = scene.objects.map((o, i) => `    ${JSON.stringify(o.name)}: [\n${rows[i].map((r) => `      ${r}`).join(',\n')}\n    ]`);
  return `{\n${entries.join(',\n')}\n  }`;
}
