// Playback sequencing under an injected clock (no wall clock): loop, once,
// ping-pong (literally 0..N..0), negative and fractional speeds, the play
// range, stepping with [ / ] inside it, Home / End, and re-anchoring.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  type LoopMode, type PlaySpec, type Playhead, PlaySequencer, endFrame, homeFrame, isLoopMode, playBounds, playSpec, playStart, playhead,
  stepFrame,
} from '../../src/anim';

const spec = (loop: LoopMode, from: number, to: number, speed = 1, fps = 24): PlaySpec => ({ fps, speed, loop, from, to });
const head = (): Playhead => ({ frame: 0, stopped: false, reversed: false });

/** Frames shown at ticks 0, 1, ... count - 1 of a 1/fps-second clock, started at `anchor`. */
function frames(s: PlaySpec, anchor: number, count: number): number[] {
  let now = 1000;
  const seq = new PlaySequencer(() => now);
  seq.start(s, anchor);
  const out: number[] = [];
  for (let k = 0; k < count; k++) {
    now = 1000 + (k * 1000) / s.fps;
    out.push(seq.current(s).frame);
  }
  return out;
}

describe('playhead', () => {
  it('ping-pong gives exactly 0..N..0, each end once per bounce', () => {
    expect(frames(spec('ping-pong', 0, 3), 0, 13)).toEqual([0, 1, 2, 3, 2, 1, 0, 1, 2, 3, 2, 1, 0]);
    expect(frames(spec('ping-pong', 10, 12), 10, 9)).toEqual([10, 11, 12, 11, 10, 11, 12, 11, 10]);
  });

  it('ping-pong backwards, from the middle, and at double speed', () => {
    expect(frames(spec('ping-pong', 0, 3, -1), 2, 9)).toEqual([2, 1, 0, 1, 2, 3, 2, 1, 0]);
    expect(frames(spec('ping-pong', 0, 4, 2), 0, 6)).toEqual([0, 2, 4, 2, 0, 2]);
  });

  it('loop wraps after the end to the start (a period of N + 1 frames), both ways', () => {
    expect(frames(spec('loop', 0, 3), 2, 7)).toEqual([2, 3, 0, 1, 2, 3, 0]);
    expect(frames(spec('loop', 5, 7, -1), 6, 6)).toEqual([6, 5, 7, 6, 5, 7]);
  });

  it('once stops on the last frame in the direction of play', () => {
    let now = 0;
    const s = spec('once', 0, 3);
    const seq = new PlaySequencer(() => now);
    seq.start(s, 1);
    const seen: [number, boolean, boolean][] = [];
    for (let k = 0; k < 5; k++) {
      now = (k * 1000) / 24;
      const h = seq.current(s);
      seen.push([h.frame, h.stopped, seq.playing]);
    }
    expect(seen).toEqual([[1, false, true], [2, false, true], [3, true, false], [3, true, false], [3, true, false]]);
    expect(frames(spec('once', 2, 6, -1), 4, 5)).toEqual([4, 3, 2, 2, 2]);
  });

  it('half speed shows each frame for two ticks; fps scales time', () => {
    expect(frames(spec('loop', 0, 10, 0.5), 0, 6)).toEqual([0, 0, 1, 1, 2, 2]);
    const h = playhead(head(), spec('loop', 0, 100, 1, 30), 0, 1);
    expect(h.frame).toBe(30);
  });

  it('a stall skips frames instead of slowing down (time-based, like PlayClock)', () => {
    expect(playhead(head(), spec('loop', 0, 100), 4, 2).frame).toBe(52);
    expect(playhead(head(), spec('loop', 0, 100), 4, 1 / 24 - 1e-6).frame).toBe(4);
    expect(playhead(head(), spec('loop', 0, 100), 4, -5).frame).toBe(4);
  });

  it('every frame is an integer in the range, for any spec and time', () => {
    fc.assert(fc.property(fc.constantFrom<LoopMode>('loop', 'once', 'ping-pong'), fc.integer({ min: -50, max: 50 }), fc.integer({ min: 0, max: 40 }),
      fc.double({ min: -8, max: 8, noNaN: true }).filter((x) => Math.abs(x) > 0.01), fc.double({ min: 0, max: 1000, noNaN: true }),
      fc.double({ min: -100, max: 100, noNaN: true }), fc.boolean(), (loop, from, len, speed, elapsed, anchor, reversed) => {
        const h = playhead(head(), spec(loop, from, from + len, speed), anchor, elapsed, reversed);
        expect(Number.isInteger(h.frame)).toBe(true);
        expect(h.frame).toBeGreaterThanOrEqual(from);
        expect(h.frame).toBeLessThanOrEqual(from + len);
      }));
  });

  it('ping-pong reports the leg, and re-anchoring on it continues the same sequence', () => {
    const s = spec('ping-pong', 0, 3);
    expect(playhead(head(), s, 0, 4 / 24)).toEqual({ frame: 2, stopped: false, reversed: true });
    expect(playhead(head(), s, 0, 1 / 24)).toEqual({ frame: 1, stopped: false, reversed: false });
    expect(playhead(head(), s, 2, 1 / 24, true).frame).toBe(1);
    let now = 0;
    const seq = new PlaySequencer(() => now);
    seq.start(s, 0);
    const out: number[] = [];
    for (let k = 0; k < 10; k++) {
      now = (k * 1000) / 24;
      if (k === 5) seq.reanchor(s);
      out.push(seq.current(s).frame);
    }
    expect(out).toEqual([0, 1, 2, 3, 2, 1, 0, 1, 2, 3]);
  });

  it('re-anchoring before a speed change continues from the current frame', () => {
    let now = 0;
    const slow = spec('loop', 0, 100);
    const fast = spec('loop', 0, 100, 3);
    const seq = new PlaySequencer(() => now);
    seq.start(slow, 10);
    now = 500;
    seq.reanchor(slow);
    expect(seq.current(fast).frame).toBe(22);
    now = 1500;
    expect(seq.current(fast).frame).toBe(22 + 72);
  });
});

describe('playStart', () => {
  it('clamps into the range; once at its end restarts from the other end', () => {
    expect(playStart(spec('loop', 10, 20), 3)).toBe(10);
    expect(playStart(spec('loop', 10, 20), 30.4)).toBe(20);
    expect(playStart(spec('once', 10, 20), 20)).toBe(10);
    expect(playStart(spec('once', 10, 20, -1), 10)).toBe(20);
    expect(playStart(spec('once', 10, 20), 14.6)).toBe(15);
    expect(playStart(spec('ping-pong', 10, 20), 20)).toBe(20);
  });
});

describe('stepping and Home / End', () => {
  it('[ / ] wrap inside the play range', () => {
    expect(stepFrame(12, 1, 10, 20)).toBe(13);
    expect(stepFrame(20, 1, 10, 20)).toBe(10);
    expect(stepFrame(10, -1, 10, 20)).toBe(20);
    expect(stepFrame(15, 25, 10, 20)).toBe(18);
    expect(stepFrame(7, 0, 7, 7)).toBe(7);
  });

  it('from outside the range, ] enters at its start and [ at its end', () => {
    expect(stepFrame(3, 1, 10, 20)).toBe(10);
    expect(stepFrame(30, 1, 10, 20)).toBe(10);
    expect(stepFrame(3, -1, 10, 20)).toBe(20);
    expect(stepFrame(30, -1, 10, 20)).toBe(20);
    expect(stepFrame(30, 3, 10, 20)).toBe(12);
  });

  it('agrees with the studio\'s wrap-around stepping over the whole timeline', () => {
    fc.assert(fc.property(fc.integer({ min: -20, max: 20 }), fc.integer({ min: 1, max: 30 }), fc.integer({ min: -40, max: 40 }), (from, len, delta) => {
      for (let f = from; f <= from + len; f++) {
        const count = len + 1;
        expect(stepFrame(f, delta, from, from + len)).toBe(from + ((((f - from + delta) % count) + count) % count));
      }
    }));
  });

  it('Home / End go to the range ends; bounds fall back to start..end', () => {
    const t = { fps: 24, start: 0, end: 100, playRange: [20, 40] as [number, number] };
    const s = playSpec(t);
    expect([homeFrame(s), endFrame(s)]).toEqual([20, 40]);
    expect(playBounds({ fps: 24, start: 0, end: 100 })).toEqual([0, 100]);
    expect(playBounds({ fps: 24, start: 0, end: 100, playRange: null })).toEqual([0, 100]);
    expect(playSpec({ fps: 30, start: -5, end: 5 })).toEqual({ fps: 30, speed: 1, loop: 'loop', from: -5, to: 5 });
    expect(playSpec({ fps: 30, start: -5, end: 5, loop: 'once', speed: -2 })).toEqual({ fps: 30, speed: -2, loop: 'once', from: -5, to: 5 });
  });

  it('isLoopMode', () => {
    expect(['loop', 'once', 'ping-pong', 'bounce', 3].map(isLoopMode)).toEqual([true, true, true, false, false]);
  });
});
