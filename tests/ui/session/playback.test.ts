// The studio's play clock over the anim sequencer, under an injected clock:
// time-based frames, loop, once, ping-pong (exactly 0..N..0), negative speed,
// the play range, and re-anchoring when the fields change mid-play.
import { describe, expect, it } from 'vitest';
import { parseScene } from '../../../src/scene';
import { setPlayback } from '../../../src/ui/session/edits';
import { clampFrame, PlayClock, stepInBounds, Transport } from '../../../src/ui/session/playback';
import { readPlayback } from '../../../src/ui/session/playfields';
import { SessionStore } from '../../../src/ui/session/store';
import type { PlaybackFields } from '../../../src/ui/session/playfields';

const fields = (over: Partial<PlaybackFields> = {}): PlaybackFields => ({ start: 0, end: 100, loop: 'loop', speed: 1, playRange: null, ...over });

/** A clock whose time (ms) the test sets. */
function clock() {
  const time = { now: 0 };
  return { time, c: new PlayClock(() => time.now) };
}

/** The frames shown at each of `n` ticks of one frame's time at `fps`. */
function frames(c: PlayClock, time: { now: number }, fps: number, n: number): number[] {
  const out: number[] = [];
  for (let k = 0; k < n; k++) {
    time.now = (k * 1000) / fps;
    out.push(c.frame());
  }
  return out;
}

describe('stepInBounds and clampFrame', () => {
  it('steps and wraps at both ends of the inclusive range', () => {
    expect(stepInBounds(fields({ end: 30 }), 0, -1)).toBe(30);
    expect(stepInBounds(fields({ end: 30 }), 30, 1)).toBe(0);
    expect(stepInBounds(fields({ end: 30 }), 5, 3)).toBe(8);
  });

  it('clampFrame rounds into range', () => {
    expect(clampFrame(-3, 0, 10)).toBe(0);
    expect(clampFrame(4.6, 0, 10)).toBe(5);
    expect(clampFrame(12, 0, 10)).toBe(10);
  });

  it('[ and ] stay inside the play range', () => {
    expect(stepInBounds(fields({ playRange: [10, 20] }), 20, 1)).toBe(10);
    expect(stepInBounds(fields({ playRange: [10, 20] }), 10, -1)).toBe(20);
    expect(stepInBounds(fields(), 100, 1)).toBe(0);
  });
});

describe('PlayClock', () => {
  it('derives the frame from elapsed time, not from the number of ticks', () => {
    const { time, c } = clock();
    time.now = 1000;
    c.start(fields(), 24, 4);
    expect(c.frame()).toBe(4);
    time.now = 1000 + 1000 / 24 - 1;
    expect(c.frame()).toBe(4);
    time.now = 1000 + 1000 / 24;
    expect(c.frame()).toBe(5);
    time.now = 3000;
    expect(c.frame()).toBe(52);
  });

  it('loop wraps inside the play range', () => {
    const { time, c } = clock();
    c.start(fields({ playRange: [3, 6] }), 10, 3);
    expect(frames(c, time, 10, 10)).toEqual([3, 4, 5, 6, 3, 4, 5, 6, 3, 4]);
  });

  it('ping-pong runs exactly 0..N..0', () => {
    const { time, c } = clock();
    c.start(fields({ loop: 'ping-pong', start: 0, end: 4 }), 24, 0);
    expect(frames(c, time, 24, 13)).toEqual([0, 1, 2, 3, 4, 3, 2, 1, 0, 1, 2, 3, 4]);
  });

  it('once stops on the last frame', () => {
    const { time, c } = clock();
    c.start(fields({ loop: 'once', playRange: [0, 3] }), 10, 0);
    expect(frames(c, time, 10, 6)).toEqual([0, 1, 2, 3, 3, 3]);
    expect(c.playing).toBe(false);
  });

  it('negative speed plays backwards, at its magnitude', () => {
    const { time, c } = clock();
    c.start(fields({ speed: -2, playRange: [0, 5] }), 10, 5);
    expect(frames(c, time, 10, 5)).toEqual([5, 3, 1, 5, 3]);
  });

  it('a quarter speed shows each frame four ticks long', () => {
    const { time, c } = clock();
    c.start(fields({ speed: 0.25 }), 8, 0);
    expect(frames(c, time, 8, 9)).toEqual([0, 0, 0, 0, 1, 1, 1, 1, 2]);
  });

  it('changing the fields mid-play continues from the frame reached', () => {
    const { time, c } = clock();
    c.start(fields(), 10, 0);
    time.now = 500;
    expect(c.frame()).toBe(5);
    c.retime(fields({ speed: -1 }), 10);
    time.now = 700;
    expect(c.frame()).toBe(3);
  });

  it('stops', () => {
    const { c } = clock();
    c.start(fields(), 24, 0);
    c.stop();
    expect(c.playing).toBe(false);
  });
});

describe('Transport: the studio plays by the scene\'s loop mode, speed and play range', () => {
  const T = (x: number) => [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, 0, 0, 1];
  function studio(timeline: Record<string, unknown>) {
    const text = JSON.stringify({
      format: 'inbetween-scene', version: 2, name: 'T', timeline: { fps: 10, start: 0, end: 20, interpolation: 'polar-slerp', ...timeline },
      objects: [{ name: 'A', parent: null, mesh: 'Cube', matrix: T(0), keyframes: [{ frame: 0, matrix: T(0) }, { frame: 20, matrix: T(20) }] }],
    });
    const r = parseScene(text, 't.json');
    if (!r.ok) throw new Error(JSON.stringify(r.errors));
    const store = new SessionStore();
    const time = { now: 0 };
    const transport = new Transport(store, () => time.now);
    store.install(r.scene, 't.json', { text });
    const shown = (ticks: number) => Array.from({ length: ticks }, (_, k) => {
      time.now = k * 100; // one frame at 10 fps
      transport.advance();
      return store.session!.engine.frame;
    });
    return { store, transport, time, shown };
  }

  it('ping-pong inside the play range runs exactly 4..8..4 from the play range start', () => {
    const { transport, shown, store } = studio({ loop: 'ping-pong', playRange: [4, 8] });
    transport.goTo(4);
    transport.toggle();
    expect(shown(11)).toEqual([4, 5, 6, 7, 8, 7, 6, 5, 4, 5, 6]);
    expect(store.session!.engine.frame).toBe(6);
  });

  it('once stops at the end and says so; Home / End and [ / ] use the play range', () => {
    const { transport, shown, store } = studio({ loop: 'once', speed: 2, playRange: [2, 9] });
    const changes: boolean[] = [];
    transport.playingChanged.subscribe((on) => changes.push(on));
    transport.goTo(2);
    transport.toggle();
    expect(shown(6)).toEqual([2, 4, 6, 8, 9, 9]);
    expect(transport.playing).toBe(false);
    expect(changes).toEqual([true, false]);
    expect(transport.bounds()).toEqual([2, 9]);
    transport.goTo(9);
    transport.step(1);
    expect(store.session!.engine.frame).toBe(2);
    transport.step(-1);
    expect(store.session!.engine.frame).toBe(9);
  });

  it('an edit of the speed mid-play continues from the frame reached', () => {
    const { transport, store, time } = studio({});
    transport.toggle();
    time.now = 500;
    transport.advance();
    expect(store.session!.engine.frame).toBe(5);
    const s = store.session!;
    const before = readPlayback(s.scene);
    store.commit(setPlayback(s, before, { ...before, speed: -1 }, 'speed -1x'));
    time.now = 800;
    transport.advance();
    expect(store.session!.engine.frame).toBe(2);
  });
});
