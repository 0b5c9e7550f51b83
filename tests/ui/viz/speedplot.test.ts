// The speed plot's scale helpers (the drawing itself is checked in e2e/viz.spec.ts).
import { describe, expect, it } from 'vitest';
import { axisLabel, niceCeiling, plotCeiling, seriesPeak, type SpeedSeries } from '../../../src/ui/viz/speedplot';

describe('niceCeiling', () => {
  it('rounds up to 1, 2, 2.5 or 5 times a power of ten', () => {
    expect(niceCeiling(9)).toBe(10);
    expect(niceCeiling(11.3099)).toBe(20);
    expect(niceCeiling(2.2)).toBe(2.5);
    expect(niceCeiling(0.64)).toBe(1);
    expect(niceCeiling(0.3)).toBeCloseTo(0.5, 15);
    expect(niceCeiling(250)).toBe(250);
    expect(niceCeiling(5)).toBe(5);
  });
  it('gives 1 for nothing to show', () => {
    expect(niceCeiling(0)).toBe(1);
    expect(niceCeiling(Number.NaN)).toBe(1);
    expect(niceCeiling(Number.POSITIVE_INFINITY)).toBe(1);
  });
});

describe('seriesPeak and axisLabel', () => {
  const s = (mode: SpeedSeries['mode'], angular: number[], linear: number[], count = angular.length): SpeedSeries =>
    ({ mode, angular: Float64Array.from(angular), linear: Float64Array.from(linear), count });
  it('takes the largest value over the counted entries of every series', () => {
    const series = [s('polar-slerp', [9, 9, 0], [1, 1, 1]), s('linear-matrix', [6.3, 11.3, 99], [0.5, 2, 7], 2)];
    expect(seriesPeak(series, 'angular')).toBe(11.3);
    expect(seriesPeak(series, 'linear')).toBe(2);
    expect(seriesPeak([], 'angular')).toBe(0);
  });
  it('labels with at most two decimals', () => {
    expect(axisLabel(20)).toBe('20');
    expect(axisLabel(0.25)).toBe('0.25');
    expect(axisLabel(11.30993)).toBe('11.31');
  });
});

describe('plotCeiling', () => {
  const s = (mode: SpeedSeries['mode'], angular: number[]): SpeedSeries =>
    ({ mode, angular: Float64Array.from(angular), linear: new Float64Array(angular.length), count: angular.length });
  it('is the nice ceiling of the peak for ordinary data', () => {
    expect(plotCeiling([s('polar-slerp', new Array(10).fill(9))], 'angular')).toBe(10);
    expect(plotCeiling([s('linear-matrix', [6.34, 7.7, 9.16, 10.49, 11.31, 11.31, 10.49, 9.16, 7.7, 6.34])], 'angular')).toBe(20);
    expect(plotCeiling([], 'angular')).toBe(1);
    expect(plotCeiling([s('step', [0, 0, 0])], 'linear')).toBe(1);
  });
  it('stays below rare spikes: a flip of 180° in one frame among 3.75°/frame', () => {
    const steady = new Array(40).fill(3.75);
    const flipping = [...new Array(39).fill(3.75), 180];
    expect(plotCeiling([s('polar-slerp', steady), s('linear-matrix', flipping)], 'angular')).toBe(5);
  });
});
