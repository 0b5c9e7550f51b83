// Timeline.adopt with the packing's flips (what the parse worker sends): an
// adopted timeline's first edit re-decomposes only the keys it changed, as a
// timeline built on the page would, and packs exactly as a fresh timeline of
// the edited keys. Polar decompositions are counted through the math module.
import { describe, expect, it, vi } from 'vitest';
import fc from 'fast-check';
import { MODES, Timeline } from '../../src/anim';
import { random, randomMatrix } from './eased-digest';

const calls = vi.hoisted(() => ({ decompositions: 0 }));
vi.mock('../../src/math', async (importOriginal) => {
  const math = await importOriginal<typeof import('../../src/math')>();
  return {
    ...math,
    decomposeTransform: (...args: Parameters<typeof math.decomposeTransform>) => {
      calls.decompositions++;
      return math.decomposeTransform(...args);
    },
  };
});

/** A timeline of n seeded random keys, 10 frames apart. */
function built(n: number, seed: number): Timeline {
  const rand = random(seed);
  return new Timeline(Array.from({ length: n }, (_, k) => ({ frame: 10 * k, matrix: randomMatrix(rand) })));
}

/** An adopted copy of t (as fromWire makes one), with or without its flips. */
function adopted(t: Timeline, withFlips: boolean): Timeline {
  const keys = t.keys();
  return Timeline.adopt(keys.map((k) => k.frame), keys.map((k) => k.matrix), keys.map((k) => k.ease), t.packedData().slice(), withFlips ? t.packedFlips().slice() : undefined);
}

const bits = (a: Float64Array) => Array.from(new Uint32Array(a.slice().buffer));

describe('Timeline.adopt with the flips', () => {
  it('a first edit decomposes only the key it sets (all 20 without the flips)', () => {
    const source = built(20, 3);
    source.packedData();
    for (const [withFlips, expected] of [[true, 1], [false, 20]] as const) {
      const t = adopted(source, withFlips);
      calls.decompositions = 0;
      t.set(50, randomMatrix(random(9)));
      t.packedData();
      expect(calls.decompositions).toBe(expected);
    }
  });

  it('packedFlips are the packing\'s own: some keys of random timelines are negated', () => {
    const flips = Array.from({ length: 20 }, (_, s) => Array.from(built(12, s).packedFlips())).flat();
    expect(flips.some((f) => f === 1)).toBe(true);
    expect(flips.some((f) => f === 0)).toBe(true);
  });

  it('after any edits an adopted timeline packs and evaluates as a fresh timeline of the same keys, bit for bit', () => {
    fc.assert(fc.property(fc.integer({ min: 1, max: 12 }), fc.integer(), fc.array(fc.tuple(fc.nat(), fc.integer({ min: -20, max: 140 }), fc.boolean()), { minLength: 1, maxLength: 6 }), (n, seed, edits) => {
      const t = adopted(built(n, seed), true);
      const rand = random(seed + 1);
      for (const [pick, frame, add] of edits) {
        const frames = t.frames();
        if (add || frames.length === 1) t.set(frame, randomMatrix(rand));
        else t.remove(frames[pick % frames.length]);
      }
      const fresh = new Timeline(t.keys());
      expect(bits(t.packedData())).toEqual(bits(fresh.packedData()));
      expect(Array.from(t.packedFlips())).toEqual(Array.from(fresh.packedFlips()));
      const a = new Float64Array(16), b = new Float64Array(16);
      for (const mode of MODES) for (let f = -5; f < 150; f += 3.7) expect(bits(t.evaluate(a, f, mode))).toEqual(bits(fresh.evaluate(b, f, mode)));
    }), { numRuns: 200 });
  });
});
