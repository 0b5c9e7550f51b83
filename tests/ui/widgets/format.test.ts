import { describe, expect, it } from 'vitest';
import { formatNumber, parseNumber, sceneFileName } from '../../../src/ui/widgets/format';

describe('formatNumber', () => {
  it('trims trailing zeros and never shows -0', () => {
    expect(formatNumber(1.5)).toBe('1.5');
    expect(formatNumber(2)).toBe('2');
    expect(formatNumber(-0.00001)).toBe('0');
    expect(formatNumber(-2.12345)).toBe('-2.1235');
    expect(formatNumber(1234.5, 1)).toBe('1234.5');
    expect(formatNumber(Number.NaN)).toBe('NaN');
  });
});

describe('parseNumber', () => {
  it('accepts finite decimals only', () => {
    expect(parseNumber(' 1.25 ')).toBe(1.25);
    expect(parseNumber('-3')).toBe(-3);
    expect(parseNumber('.5')).toBe(0.5);
    expect(parseNumber('1e3')).toBe(1000);
    expect(parseNumber('')).toBeNull();
    expect(parseNumber('abc')).toBeNull();
    expect(parseNumber('1,5')).toBeNull();
    expect(parseNumber('Infinity')).toBeNull();
    expect(parseNumber('0x10')).toBeNull();
  });
});

describe('sceneFileName', () => {
  it('keeps ordinary names and replaces path characters', () => {
    expect(sceneFileName('Robot')).toBe('Robot.json');
    expect(sceneFileName('a/b:c')).toBe('a_b_c.json');
    expect(sceneFileName('')).toBe('scene.json');
    expect(sceneFileName('..')).toBe('scene.json');
  });
});
