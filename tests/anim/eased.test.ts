// The evaluation hot path (segment cursor, eased dispatch, kernels) gives
// exactly the numbers it gave before it was optimised: digests of eased
// timelines and of engine playback recorded from the earlier code
// (tests/anim/eased-digest.ts), and, for any keys, eases and frame sequence
// (jumping forwards and backwards, whole and fractional frames), a timeline
// played in order and an engine's update() equal a fresh evaluation of
// each frame on its own, bit for bit.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { type Ease, Engine, MODES, type Mode, Timeline } from '../../src/anim';
import { KERNELS, OVERSHOOT_KERNELS, runKernel } from '../../src/anim/kernels';
import { STRIDE } from '../../src/anim/keys';
import { easeCurve } from '../../src/anim/ease';
import { bezierCoefficients, bezierEase } from '../../src/math';
import { EASED_SNAPSHOT, easedDigest, playbackDigest, random, randomMatrix } from './eased-digest';

const snapshot = JSON.parse(readFileSync(EASED_SNAPSHOT, 'utf8')) as Record<'timelines' | 'playback', Record<Mode, string>>;

describe('eased evaluation, bit for bit as before the optimisation', () => {
  for (const mode of MODES) {
    it(`random eased timelines in ${mode}`, () => expect(easedDigest(mode)).toBe(snapshot.timelines[mode]));
    it(`engine playback of them in ${mode}`, () => expect(playbackDigest(mode)).toBe(snapshot.playback[mode]));
  }
});

const unit = fc.double({ min: 0, max: 1, noNaN: true });
const easeArb: fc.Arbitrary<Ease> = fc.oneof(
  fc.constantFrom<Ease>('linear', 'hold', 'ease', 'ease-in', 'ease-out', 'ease-in-out'),
  fc.tuple(unit, fc.double({ min: -1, max: 2, noNaN: true }), unit, fc.double({ min: -1, max: 2, noNaN: true })).map((c) => c as Ease),
);
/** Keys: distinct increasing frames (gaps 1..30), a seeded random matrix and an ease each. */
const keysArb = fc.tuple(fc.array(fc.tuple(fc.integer({ min: 1, max: 30 }), easeArb), { minLength: 1, maxLength: 12 }), fc.integer())
  .map(([gaps, seed]) => {
    const rand = random(seed);
    let frame = -20;
    return gaps.map(([gap, ease]) => ({ frame: (frame += gap), matrix: randomMatrix(rand), ease }));
  });
/** A frame sequence: steps forwards and backwards, small and large, whole frames, seeks. */
const framesArb = fc.array(fc.oneof(
  fc.double({ min: -2, max: 2, noNaN: true }).map((d) => ({ step: d })),
  fc.double({ min: -400, max: 400, noNaN: true }).map((d) => ({ step: d })),
  fc.integer({ min: -40, max: 400 }).map((f) => ({ to: f })),
  fc.double({ min: -40, max: 400, noNaN: true }).map((f) => ({ to: f })),
), { minLength: 1, maxLength: 80 }).map((moves) => {
  let f = 0;
  return moves.map((m) => (f = 'to' in m ? m.to : f + m.step));
});
const modeArb = fc.constantFrom<Mode>(...MODES);

/** The matrix at `frame` from a timeline that has evaluated nothing before (no cursor, no cache). */
function fresh(t: Timeline, frame: number, mode: Mode): Float64Array {
  const keys = t.keys();
  const first = Timeline.adopt(keys.map((k) => k.frame), keys.map((k) => k.matrix), keys.map((k) => k.ease), t.packedData());
  return first.evaluate(new Float64Array(16), frame, mode);
}

const bits = (m: Float64Array) => Array.from(new Uint32Array(m.slice().buffer));

describe('a cached segment never changes a result', () => {
  it('a timeline played through any frame sequence equals fresh evaluation of each frame', () => {
    fc.assert(fc.property(keysArb, framesArb, modeArb, (keys, frames, mode) => {
      const t = new Timeline(keys);
      const out = new Float64Array(16);
      for (const f of frames) expect(bits(t.evaluate(out, f, mode))).toEqual(bits(fresh(t, f, mode)));
    }), { numRuns: 300 });
  });

  it('so does an engine, through update(), also after an edit moves the keys', () => {
    fc.assert(fc.property(fc.array(keysArb, { minLength: 1, maxLength: 6 }), framesArb, modeArb, fc.nat(), (all, frames, mode, at) => {
      const timelines = all.map((keys) => new Timeline(keys));
      const engine = new Engine(timelines.map((timeline, i) => ({ name: `n${i}`, parent: i === 0 ? -1 : 0, timeline, mode: null })),
        { start: -40, end: 400, fps: 24, mode });
      frames.forEach((f, j) => {
        if (j === at % frames.length) {
          // An edit in the middle: a key removed or added, so cached segment indices point elsewhere.
          const t = timelines[j % timelines.length];
          if (t.size > 1) t.remove(t.frames()[Math.floor(t.size / 2)]);
          else t.set(t.firstFrame + 7, randomMatrix(random(j)), 'ease-in');
        }
        engine.setFrame(f);
        engine.update();
        timelines.forEach((t, i) => expect(bits(engine.local(i))).toEqual(bits(fresh(t, f, mode))));
      });
    }), { numRuns: 150 });
  });

  it('heldKey after a cached evaluation is the one a fresh evaluation reports', () => {
    fc.assert(fc.property(keysArb, framesArb, modeArb, (keys, frames, mode) => {
      const t = new Timeline(keys);
      const out = new Float64Array(16);
      for (const f of frames) {
        t.evaluate(out, f, mode);
        const first = Timeline.adopt(t.frames(), t.keys().map((k) => k.matrix), t.keys().map((k) => k.ease), t.packedData());
        first.evaluate(out, f, mode);
        expect(t.heldKey).toBe(first.heldKey);
      }
    }), { numRuns: 200 });
  });
});

describe('runKernel', () => {
  it('is KERNELS[mode] (OVERSHOOT_KERNELS[mode] when over) bit for bit, for any keys and parameter', () => {
    fc.assert(fc.property(keysArb.filter((k) => k.length >= 2), fc.nat(), fc.double({ min: -1, max: 2, noNaN: true }), modeArb, (keys, at, t, mode) => {
      const d = new Timeline(keys).packedData();
      const k = at % (keys.length - 1);
      const seg = { a: k * STRIDE, b: (k + 1) * STRIDE, h: keys[k + 1].frame - keys[k].frame, t };
      const over = !(t >= 0 && t <= 1);
      const got = new Float64Array(16);
      const want = new Float64Array(16);
      runKernel(got, d, seg, mode, over);
      (over ? OVERSHOOT_KERNELS : KERNELS)[mode](want, d, { ...seg });
      expect(bits(got)).toEqual(bits(want));
    }), { numRuns: 400 });
  });
});

describe('eased evaluation against the plain bezier solver', () => {
  // Independent of the snapshot: the timeline's prepared solver (quintic,
  // one-step and checked intervals) against the segment evaluated at the
  // plain solver's eased parameter, for any keys, eases, frames and mode.
  it('matches the kernel at the plain solver\'s eased parameter to 1e-9', () => {
    const coefficients = new Float64Array(6);
    fc.assert(fc.property(keysArb.filter((k) => k.length >= 2), fc.array(fc.double({ min: -30, max: 400, noNaN: true }), { minLength: 1, maxLength: 20 }), modeArb, (keys, frames, mode) => {
      const timeline = new Timeline(keys);
      const d = timeline.packedData();
      const got = new Float64Array(16);
      const want = new Float64Array(16);
      for (const frame of frames) {
        timeline.evaluate(got, frame, mode);
        let k = keys.length - 1;
        while (k > 0 && keys[k].frame > frame) k--;
        const held = frame <= keys[0].frame || k === keys.length - 1 || frame === keys[k].frame || mode === 'step' || keys[k].ease === 'hold';
        if (held) want.set(timeline.matrixAt(keys[frame <= keys[0].frame ? 0 : k].frame)!);
        else {
          const h = keys[k + 1].frame - keys[k].frame;
          const u = (frame - keys[k].frame) / h;
          const c = easeCurve(keys[k].ease);
          const t = c === null ? u : bezierEase(bezierCoefficients(coefficients, 0, c[0], c[1], c[2], c[3]), 0, u);
          runKernel(want, d, { a: k * STRIDE, b: (k + 1) * STRIDE, h, t }, mode, !(t >= 0 && t <= 1));
        }
        for (let i = 0; i < 16; i++) expect(Math.abs(got[i] - want[i])).toBeLessThan(1e-9);
      }
    }), { numRuns: 300 });
  });
});
