import { describe, expect, it } from 'vitest';
import { clampFrame, PlayClock, wrapFrame } from '../../../src/ui/session/playback';

describe('wrapFrame', () => {
  it('steps and wraps at both ends of the inclusive range', () => {
    expect(wrapFrame(5, 1, 0, 10)).toBe(6);
    expect(wrapFrame(10, 1, 0, 10)).toBe(0);
    expect(wrapFrame(0, -1, 0, 10)).toBe(10);
    expect(wrapFrame(-5, -1, -5, 5)).toBe(5);
    expect(wrapFrame(3, 25, 0, 10)).toBe(6);
    expect(wrapFrame(7, 0, 7, 7)).toBe(7);
  });
  it('clampFrame rounds into range', () => {
    expect(clampFrame(3.6, 0, 10)).toBe(4);
    expect(clampFrame(-2, 0, 10)).toBe(0);
    expect(clampFrame(99, 0, 10)).toBe(10);
  });
});

describe('PlayClock', () => {
  it('derives the frame from elapsed time, not from the number of ticks', () => {
    const c = new PlayClock();
    c.start(1000, 4);
    expect(c.playing).toBe(true);
    expect(c.frameAt(1000, 24, 0, 100)).toBe(4);
    expect(c.frameAt(1000 + 1000 / 24 - 1, 24, 0, 100)).toBe(4);
    expect(c.frameAt(1000 + 1000 / 24, 24, 0, 100)).toBe(5);
    // a 2-second stall skips 48 frames instead of slowing down
    expect(c.frameAt(3000, 24, 0, 100)).toBe(52);
  });
  it('wraps at the end of the range', () => {
    const c = new PlayClock();
    c.start(0, 95);
    expect(c.frameAt(500, 20, 0, 100)).toBe(4); // 95 + 10 = 105 -> 105 - 101
  });
  it('stops', () => {
    const c = new PlayClock();
    c.start(0, 0);
    c.stop();
    expect(c.playing).toBe(false);
  });
});
