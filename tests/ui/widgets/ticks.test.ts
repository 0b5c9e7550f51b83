import { describe, expect, it } from 'vitest';
import { niceStep, tickFrames, tickSteps } from '../../../src/ui/widgets/ticks';

describe('ticks', () => {
  it('picks 1-2-5 steps with enough room', () => {
    expect(niceStep(100, 1000, 7)).toBe(1); // 10 px per frame
    expect(niceStep(100, 1000, 44)).toBe(5);
    expect(niceStep(1000, 1000, 44)).toBe(50);
    expect(niceStep(10, 1000, 2000)).toBe(10); // never beyond the range
  });
  it('keeps minor ticks dividing the numbered ones', () => {
    for (const [frames, width] of [[100, 1000], [240, 700], [37, 300], [5000, 1100], [1, 800]]) {
      const { minor, label } = tickSteps(frames, width);
      expect(label % minor, `${frames} over ${width}px`).toBe(0);
      expect(minor * (width / frames) >= 7 || minor >= frames).toBe(true);
    }
  });
  it('lists tick frames inside the range, negative ones too', () => {
    expect(tickFrames(-7, 12, 5)).toEqual([-5, 0, 5, 10]);
    expect(tickFrames(0, 0, 1)).toEqual([0]);
  });
});
