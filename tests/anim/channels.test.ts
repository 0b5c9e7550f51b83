// The graph editor's derived channels (src/anim/channels.ts), literal values:
// a 90° turn's angle under linear and ease-in-out timing, principal stretches
// of diagonal and turned stretches, translation lerps, the sawtooth of the
// angle at keys, the holds outside the keys, and that sampling leaves the
// engine's output alone.
import { describe, expect, it } from 'vitest';
import { Engine, Timeline, type Ease, type Mode } from '../../src/anim';
import { CHANNELS, channelPieces, channelRange, channelSamples, sampleChannels, sampleTiming } from '../../src/anim/channels';
import { I, rz, tr } from './helpers';

const ANGLE = 3;

function turn(ease: Ease = 'linear', mode: Mode = 'polar-slerp', perFrame = 1) {
  const t = new Timeline([{ frame: 0, matrix: I, ease }, { frame: 10, matrix: rz(90) }]);
  return sampleChannels(channelSamples(), t, mode, 0, 10, perFrame);
}

const value = (s: ReturnType<typeof turn>, i: number, c: number) => s.values[i * CHANNELS + c];

/** Column-major 4x4 of a 3x3 stretch given by rows (symmetric), at the origin. */
function stretch(a: number, b: number, c: number, d = 0): number[] {
  return [a, d, 0, 0, d, b, 0, 0, 0, 0, c, 0, 0, 0, 0, 1];
}

describe('the rotation angle from the previous key', () => {
  it('a 90° turn over 10 frames under polar-slerp: 0, 9, 18, ..., 90 at the frames', () => {
    const s = turn();
    expect(s.count).toBe(11);
    for (let f = 0; f <= 10; f++) {
      expect(s.frames[f]).toBe(f);
      expect(value(s, f, ANGLE)).toBeCloseTo(9 * f, 9);
    }
  });

  it('under ease-in-out: 90 x the CSS curve (0.42, 0, 0.58, 1) at the sample points', () => {
    const s = turn('ease-in-out', 'polar-slerp', 4);
    const at = (f: number) => value(s, Math.round(f * 4), ANGLE);
    // y(s) where x(s) = u, worked out by bisection to 1e-15
    expect(at(1)).toBeCloseTo(1.7750208193480077, 9);
    expect(at(2)).toBeCloseTo(7.349387063930773, 9);
    expect(at(2.5)).toBeCloseTo(11.624573794258781, 9);
    expect(at(5)).toBeCloseTo(45, 9);
    expect(at(7)).toBeCloseTo(73.13436839652185, 9);
    expect(at(10)).toBeCloseTo(90, 12);
  });

  it('squad (catmull-rom) of two keys: 0 to 90, rising, point-symmetric about the middle', () => {
    const s = turn('linear', 'catmull-rom');
    expect(value(s, 0, ANGLE)).toBe(0);
    expect(value(s, 10, ANGLE)).toBeCloseTo(90, 12);
    for (let f = 1; f <= 10; f++) expect(value(s, f, ANGLE)).toBeGreaterThan(value(s, f - 1, ANGLE));
    for (let f = 0; f <= 10; f++) expect(value(s, f, ANGLE) + value(s, 10 - f, ANGLE)).toBeCloseTo(90, 9);
  });

  it('restarts at 0 on each key: the key frame closes one piece at the full turn and opens the next at 0', () => {
    const t = new Timeline([{ frame: 0, matrix: I }, { frame: 10, matrix: rz(90) }, { frame: 20, matrix: rz(120) }]);
    const s = sampleChannels(channelSamples(), t, 'polar-slerp', 0, 20, 1);
    expect(s.count).toBe(22);
    expect(s.frames[10]).toBe(10);
    expect(s.frames[11]).toBe(10);
    expect(value(s, 10, ANGLE)).toBeCloseTo(90, 9);
    expect(value(s, 11, ANGLE)).toBeCloseTo(0, 9);
    expect(value(s, 16, ANGLE)).toBeCloseTo(15, 9);
    expect(value(s, 21, ANGLE)).toBeCloseTo(30, 9);
  });

  it('hold is 0 for the whole segment', () => {
    const s = turn('hold');
    for (let f = 0; f < 10; f++) expect(value(s, f, ANGLE)).toBe(0);
    expect(value(s, 10, ANGLE)).toBeCloseTo(90, 9);
  });
});

describe('the stretch principal values, largest first', () => {
  it('diag(2, 1, 1) gives 2, 1, 1; diag(1, 3, 2) gives 3, 2, 1', () => {
    for (const [m, want] of [[stretch(2, 1, 1), [2, 1, 1]], [stretch(1, 3, 2), [3, 2, 1]]] as const) {
      const s = sampleChannels(channelSamples(), new Timeline([{ frame: 0, matrix: m }]), 'polar-slerp', 0, 0, 1);
      expect(s.count).toBe(2);
      for (let c = 0; c < 3; c++) expect(value(s, 0, 4 + c)).toBeCloseTo(want[c], 12);
    }
  });

  it('a shear-free symmetric stretch [[2, 1], [1, 2]] in xy: 3, 1, and 1 along z', () => {
    const s = sampleChannels(channelSamples(), new Timeline([{ frame: 0, matrix: stretch(2, 2, 1, 1) }]), 'polar-slerp', 0, 0, 1);
    expect(value(s, 0, 4)).toBeCloseTo(3, 12);
    expect(value(s, 0, 5)).toBeCloseTo(1, 12);
    expect(value(s, 0, 6)).toBeCloseTo(1, 12);
  });

  it('a turned stretch R·diag(3, 1, 1) keeps 3, 1, 1 (the rotation goes to the angle)', () => {
    const r = rz(30);
    const m = r.map((x, i) => (i < 3 ? 3 * x : x)); // first column scaled: R·diag(3, 1, 1)
    const t = new Timeline([{ frame: 0, matrix: I }, { frame: 10, matrix: m }]);
    const s = sampleChannels(channelSamples(), t, 'polar-slerp', 0, 10, 1);
    expect(value(s, 10, 4)).toBeCloseTo(3, 12);
    expect(value(s, 10, 5)).toBeCloseTo(1, 12);
    expect(value(s, 10, ANGLE)).toBeCloseTo(30, 9);
    // polar-slerp lerps the stretch: halfway diag(2, 1, 1)
    expect(value(s, 5, 4)).toBeCloseTo(2, 12);
    expect(value(s, 5, ANGLE)).toBeCloseTo(15, 9);
  });
});

describe('translation and the pieces', () => {
  it('x, y, z lerp under polar-slerp, and hold outside the keys', () => {
    const t = new Timeline([{ frame: 0, matrix: tr(0, 0, 0) }, { frame: 10, matrix: tr(10, -5, 2) }]);
    const s = sampleChannels(channelSamples(), t, 'polar-slerp', -5, 15, 1);
    // hold [-5, 0] (2 samples), segment [0, 10] (11), hold [10, 15] (2)
    expect(channelPieces([0, 10], -5, 15)).toEqual([-5, 0, 0, 10, 10, 15]);
    expect(s.count).toBe(15);
    expect(Array.from(s.frames.subarray(0, s.count))).toEqual([-5, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 10, 15]);
    expect([value(s, 0, 0), value(s, 1, 0)]).toEqual([0, 0]);
    expect([value(s, 5, 0), value(s, 5, 1), value(s, 5, 2)]).toEqual([3, -1.5, 0.6]);
    expect([value(s, 14, 0), value(s, 14, 1), value(s, 14, 2), value(s, 14, ANGLE)]).toEqual([10, -5, 2, 0]);
    expect(channelRange(s, 0, 3)).toEqual([-5, 10]);
  });

  it('under ease-in the translation is the CSS ease-in of the frame', () => {
    const t = new Timeline([{ frame: 0, matrix: tr(0, 0, 0), ease: 'ease-in' }, { frame: 10, matrix: tr(10, 0, 0) }]);
    const s = sampleChannels(channelSamples(), t, 'linear-matrix', 0, 10, 1);
    expect(value(s, 5, 0)).toBeCloseTo(3.1535681257253945, 9);
    expect(value(s, 8, 0)).toBeCloseTo(6.916339333193131, 9);
  });

  it('sampling does not disturb the live engine', () => {
    const t = new Timeline([{ frame: 0, matrix: I }, { frame: 10, matrix: rz(90, [4, 0, 0]) }, { frame: 20, matrix: I }]);
    const engine = new Engine([{ name: 'a', parent: -1, timeline: t, mode: null }], { start: 0, end: 20, fps: 24, mode: 'polar-slerp' });
    engine.setFrame(13.5);
    engine.update();
    const before = Array.from(engine.local(0));
    sampleChannels(channelSamples(), t, 'catmull-rom', 0, 20, 3);
    expect(engine.update().length).toBe(0);
    expect(Array.from(engine.local(0))).toEqual(before);
  });
});

describe('timing curves', () => {
  it('eased u against frame: ease-out at the quarter points of [10, 30]', () => {
    const out = sampleTiming(new Float64Array(10), 'ease-out', 10, 30, 5);
    expect(Array.from(out.filter((_, i) => i % 2 === 0))).toEqual([10, 15, 20, 25, 30]);
    expect(out[1]).toBe(0);
    expect(out[3]).toBeCloseTo(0.37813813082510966, 9);
    expect(out[5]).toBeCloseTo(0.6846431874274606, 9);
    expect(out[9]).toBe(1);
  });
});
