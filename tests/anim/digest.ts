// Digests of every example scene's evaluated matrices, for the bit-identity
// test of the all-linear default (tests/anim/linear.test.ts): SHA-256 over the
// raw float64 bytes of every object's local and world matrix at frames from
// start - 2 to end + 2 in quarter frames plus irrational offsets, in each mode,
// and of 40 seeded random timelines.
// tests/anim/data/linear-snapshot.json was written by this file's command
// BEFORE per-key easing existed, from the code of that time:
//   npx tsx tests/anim/digest.ts --write
// Never regenerate it to make a failing test pass: a difference means the
// linear path changed its output. When an example scene itself changes (the
// robot was re-keyed for issue 8), regenerate its digests with the pre-easing
// code (commit 03bf837) run on the new scene files, never with today's code.
import { createHash } from 'node:crypto';
import { readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { MODES, type Mode, Timeline } from '../../src/anim';
import { createEngine, parseScene } from '../../src/scene';
import { random } from './random';

const root = join(import.meta.dirname, '../..');
const scenes = join(root, 'public/scenes');
export const SNAPSHOT = join(import.meta.dirname, 'data/linear-snapshot.json');

/** The example scene files (not index.json), sorted. */
export function exampleFiles(): string[] {
  return readdirSync(scenes).filter((f) => f.endsWith('.json') && f !== 'index.json').sort();
}

/** The frames sampled for a range: quarter frames and a few irrational offsets. */
export function sampleFrames(start: number, end: number): number[] {
  const out: number[] = [];
  for (let f = start - 2; f <= end + 2; f += 0.25) out.push(f);
  for (let f = start - 1; f <= end + 1; f += Math.SQRT2) out.push(f);
  return out;
}

/** Hex SHA-256 of the local and world matrices of every object over the sampled frames in `mode`. */
export function digest(file: string, mode: Mode): string {
  const parsed = parseScene(readFileSync(join(scenes, file), 'utf8'), file);
  if (!parsed.ok) throw new Error(`${file} does not load`);
  const scene = parsed.scene;
  const engine = createEngine(scene);
  const n = scene.objects.length;
  const local = new Float64Array(16 * n);
  const world = new Float64Array(16 * n);
  const hash = createHash('sha256');
  for (const f of sampleFrames(scene.timeline.start, scene.timeline.end)) {
    engine.evaluateAll(f, local, world, mode);
    hash.update(new Uint8Array(local.buffer));
    hash.update(new Uint8Array(world.buffer));
  }
  return hash.digest('hex');
}

/** 40 random timelines (random affine keys, uneven spacing, 1 to 7 keys), from a fixed seed. */
export function randomTimelines(): Timeline[] {
  const rand = random(7);
  return Array.from({ length: 40 }, () => {
    const count = 1 + Math.floor(rand() * 7);
    let frame = Math.floor(rand() * 10) - 5;
    return new Timeline(Array.from({ length: count }, () => {
      frame += 1 + Math.floor(rand() * 12);
      const m = Array.from({ length: 16 }, () => rand() * 4 - 2);
      m[3] = m[7] = m[11] = 0;
      m[15] = 1;
      return { frame, matrix: m };
    }));
  });
}

/** Hex SHA-256 of the random timelines' matrices over frames -10..100 in steps of 0.3, in `mode`. */
export function randomDigest(mode: Mode): string {
  const hash = createHash('sha256');
  const out = new Float64Array(16);
  for (const t of randomTimelines()) {
    for (let f = -10; f <= 100; f += 0.3) hash.update(new Uint8Array(t.evaluate(out, f, mode).buffer));
  }
  return hash.digest('hex');
}

/** Every example's digest per mode, and the random timelines' under `(random)`. */
export function digests(): Record<string, Record<string, string>> {
  const out: Record<string, Record<string, string>> = {};
  for (const file of exampleFiles()) {
    out[file] = {};
    for (const mode of MODES) out[file][mode] = digest(file, mode);
  }
  out['(random)'] = {};
  for (const mode of MODES) out['(random)'][mode] = randomDigest(mode);
  return out;
}

if (process.argv.includes('--write')) writeFileSync(SNAPSHOT, JSON.stringify(digests(), null, 2) + '\n');
