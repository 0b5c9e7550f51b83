// The lab's pose text: parsing row-major "a b c d", formatting, presets.
import { describe, expect, it } from 'vitest';
import { findPreset, formatMatrix, formatNumber, parseMatrix, PRESETS } from '../../src/lab/pose';

describe('parseMatrix', () => {
  it('reads row-major text into column-major storage', () => {
    expect(Array.from(parseMatrix('1 2 3 4') as Float64Array)).toEqual([1, 3, 2, 4]);
  });
  it('accepts commas, brackets and extra spaces', () => {
    expect(Array.from(parseMatrix(' [1, -2.5; 3e-1  4] ') as Float64Array)).toEqual([1, 0.3, -2.5, 4]);
  });
  it('names the problem for a wrong count or a non-number', () => {
    expect(parseMatrix('1 2 x')).toBe('expected four numbers, got "1 2 x"');
    expect(parseMatrix('1 2 3')).toBe('expected four numbers, got "1 2 3"');
    expect(parseMatrix('1 2 3 4 5')).toBe('expected four numbers, got "1 2 3 4 5"');
    expect(parseMatrix('')).toBe('expected four numbers, got ""');
    expect(parseMatrix('1 2 3 Infinity')).toBe('expected four numbers, got "1 2 3 Infinity"');
  });
});

describe('formatNumber and formatMatrix', () => {
  it('rounds to 4 decimals and trims zeros', () => {
    expect(formatNumber(Math.SQRT1_2)).toBe('0.7071');
    expect(formatNumber(0.5)).toBe('0.5');
    expect(formatNumber(2)).toBe('2');
    expect(formatNumber(-1.23456)).toBe('-1.2346');
    expect(formatNumber(12.00004)).toBe('12');
  });
  it('never prints -0', () => {
    expect(formatNumber(-0)).toBe('0');
    expect(formatNumber(-1e-9)).toBe('0');
    expect(formatNumber(6.123e-17)).toBe('0');
  });
  it('writes a column-major matrix row-major', () => {
    expect(formatMatrix(Float64Array.of(1, 3, 2, 4))).toBe('1 2 3 4');
  });
  it('round-trips through parseMatrix', () => {
    const m = parseMatrix('0.25 -1 1.5 0') as Float64Array;
    expect(formatMatrix(parseMatrix(formatMatrix(m)) as Float64Array)).toBe('0.25 -1 1.5 0');
  });
});

describe('presets', () => {
  it('has unique ids and valid poses', () => {
    expect(new Set(PRESETS.map((p) => p.id)).size).toBe(PRESETS.length);
    for (const p of PRESETS) {
      expect(typeof parseMatrix(p.m0)).not.toBe('string');
      expect(typeof parseMatrix(p.m1)).not.toBe('string');
    }
  });
  it('includes a turn, a stretch against a turned stretch, a shear and a mirror', () => {
    expect(PRESETS.map((p) => p.id)).toEqual(
      ['turn90', 'turn180', 'stretch-turned', 'stretch-swap', 'shear', 'mirror']);
  });
  it('finds the preset of a pose pair, or none', () => {
    const a = parseMatrix('1 0 0 1') as Float64Array;
    expect(findPreset(a, parseMatrix('0 -1 1 0') as Float64Array)?.id).toBe('turn90');
    expect(findPreset(a, parseMatrix('1 1 0 1') as Float64Array)?.id).toBe('shear');
    expect(findPreset(a, parseMatrix('2 0 0 2') as Float64Array)).toBeUndefined();
  });
});
