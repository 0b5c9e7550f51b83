// Digests of eased evaluation, for the bit-identity test of the engine's
// optimised hot path (tests/anim/eased.test.ts): SHA-256 over the raw
// float64 bytes of (1) 60 seeded random timelines with random eases (every
// preset, hold, linear, monotone and overshooting custom curves) evaluated
// at fixed frames in each mode, and (2) an engine of those timelines in a
// hierarchy played through a seeded frame sequence (small steps forward,
// jumps back, seeks, whole frames), local and world matrices after each
// update().
// tests/anim/data/eased-snapshot.json was written by this file's command
//   npx tsx tests/anim/eased-digest.ts --write
// first from the code before the evaluation hot path was optimised (commit
// 7117be8), then once more on purpose when the prepared bezier solver
// changed (64-interval table, certified one-step intervals): that moved the
// eased matrices by at most 5.8e-11 (of 1.5 million numbers, 107,507
// changed in their last bits; step mode's digests stayed the same); and a
// third time, on purpose, when the solver gained per-interval quintics
// (256 intervals): at most 5.0e-11 (121,475 of 1,539,840 numbers; step
// unchanged). Accuracy itself is checked apart from this snapshot, against
// the plain solver, in tests/anim/eased.test.ts.
// Never regenerate it to make a failing test pass: a difference means eased
// (or linear) evaluation changed its output.
import { createHash } from 'node:crypto';
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { type Ease, Engine, MODES, type Mode, Timeline } from '../../src/anim';
import { random } from './random';

export { random };

export const EASED_SNAPSHOT = join(import.meta.dirname, 'data/eased-snapshot.json');

const PRESETS: Ease[] = ['linear', 'hold', 'ease', 'ease-in', 'ease-out', 'ease-in-out'];

/** A random ease: a preset, a monotone curve or one overshooting in y. */
export function randomEase(rand: () => number): Ease {
  const r = rand();
  if (r < 0.5) return PRESETS[Math.floor(rand() * PRESETS.length)];
  if (r < 0.75) return [rand(), rand(), rand(), rand()];
  return [rand(), rand() * 3 - 1, rand(), rand() * 3 - 1];
}

/** A random affine key matrix: rotation (unit quaternion) times a stretch with some shear, then a translation. */
export function randomMatrix(rand: () => number): number[] {
  const q = [rand() - 0.5, rand() - 0.5, rand() - 0.5, rand() - 0.5];
  const n = Math.hypot(...q) || 1;
  const [x, y, z, w] = q.map((v) => v / n);
  const r = [
    1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y),
    2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x),
    2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y),
  ];
  const s = [0.5 + rand(), 0.5 + rand(), 0.5 + rand()];
  const shear = rand() * 0.4 - 0.2;
  const m = new Array<number>(16).fill(0);
  for (let c = 0; c < 3; c++) for (let i = 0; i < 3; i++) m[4 * c + i] = r[3 * c + i] * s[c] + (c === 1 ? shear * r[i] : 0);
  m[12] = rand() * 10 - 5; m[13] = rand() * 10 - 5; m[14] = rand() * 10 - 5; m[15] = 1;
  return m;
}

/** 60 random eased timelines (1 to 9 keys, uneven integer spacing), from a fixed seed. */
export function easedTimelines(): Timeline[] {
  const rand = random(11);
  return Array.from({ length: 60 }, () => {
    const count = 1 + Math.floor(rand() * 9);
    let frame = Math.floor(rand() * 10) - 5;
    return new Timeline(Array.from({ length: count }, () => {
      frame += 1 + Math.floor(rand() * 12);
      return { frame, matrix: randomMatrix(rand), ease: randomEase(rand) };
    }));
  });
}

/** Hex SHA-256 of the eased timelines' matrices over frames -10..110 in steps of 0.3, in `mode`. */
export function easedDigest(mode: Mode): string {
  const hash = createHash('sha256');
  const out = new Float64Array(16);
  for (const t of easedTimelines()) {
    for (let f = -10; f <= 110; f += 0.3) hash.update(new Uint8Array(t.evaluate(out, f, mode).buffer));
  }
  return hash.digest('hex');
}

/** A seeded frame sequence over [-5, 115]: small steps forward, whole frames, jumps back, seeks. */
export function frameSequence(seed: number, length: number): number[] {
  const rand = random(seed);
  const frames: number[] = [];
  let f = 0;
  for (let i = 0; i < length; i++) {
    const r = rand();
    if (r < 0.6) f += rand() * 0.8;
    else if (r < 0.7) f = Math.round(f + 1);
    else if (r < 0.8) f -= rand() * 3;
    else if (r < 0.9) f -= rand() * 0.5;
    else f = rand() * 120 - 5;
    if (f > 115) f -= 120;
    frames.push(f);
  }
  return frames;
}

/** Hex SHA-256 of an engine over the eased timelines (groups of five: a root and four children) played through frameSequence. */
export function playbackDigest(mode: Mode): string {
  const timelines = easedTimelines();
  const engine = new Engine(timelines.map((timeline, i) => ({
    name: `n${i}`, parent: i % 5 === 0 ? -1 : i - (i % 5), timeline, mode: null,
  })), { start: -5, end: 115, fps: 24, mode });
  const hash = createHash('sha256');
  const local = new Float64Array(16);
  for (const f of frameSequence(5, 2000)) {
    engine.setFrame(f);
    engine.update();
    for (let i = 0; i < engine.size; i++) {
      local.set(engine.local(i));
      hash.update(new Uint8Array(local.buffer));
      local.set(engine.world(i));
      hash.update(new Uint8Array(local.buffer));
    }
  }
  return hash.digest('hex');
}

/** Both digests per mode. */
export function easedDigests(): Record<string, Record<string, string>> {
  const out: Record<string, Record<string, string>> = { timelines: {}, playback: {} };
  for (const mode of MODES) {
    out.timelines[mode] = easedDigest(mode);
    out.playback[mode] = playbackDigest(mode);
  }
  return out;
}

if (process.argv.includes('--write')) writeFileSync(EASED_SNAPSHOT, JSON.stringify(easedDigests(), null, 2) + '\n');
