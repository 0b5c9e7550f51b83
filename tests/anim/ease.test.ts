// Ease values (anim/ease.ts) and the Timeline's key-ease API: set with an
// ease, easeAt, setEase, replaceKeys (one sort, one version step), keys().
import { describe, expect, it } from 'vitest';
import {
  CSS_EASES, EASE_PRESETS, type Ease, Timeline, applyEase, easeCurve, easeProblem, isEase, sameEase, toEase,
} from '../../src/anim';
import { I, tr } from './helpers';

describe('ease values', () => {
  it('lists the presets in the graph editor order and the CSS control points', () => {
    expect(EASE_PRESETS).toEqual(['linear', 'ease', 'ease-in', 'ease-out', 'ease-in-out', 'hold']);
    expect(CSS_EASES).toEqual({ 'ease': [0.25, 0.1, 0.25, 1], 'ease-in': [0.42, 0, 1, 1], 'ease-out': [0, 0, 0.58, 1], 'ease-in-out': [0.42, 0, 0.58, 1] });
  });

  it('accepts presets and curves in range, edges included', () => {
    for (const e of [...EASE_PRESETS, [0, -1, 1, 2], [1, 2, 0, -1], [0.5, 0.5, 0.5, 0.5]]) expect(isEase(e)).toBe(true);
  });

  it('names what is wrong', () => {
    const all = 'one of linear, ease, ease-in, ease-out, ease-in-out, hold, or [x1, y1, x2, y2]';
    const curve = '[x1, y1, x2, y2] with x1, x2 in [0, 1] and y1, y2 in [-1, 2]';
    expect(easeProblem('bounce')).toBe(`unknown ease "bounce"; expected ${all}`);
    expect(easeProblem(3)).toBe(`expected ${all}, got number`);
    expect(easeProblem(null)).toBe(`expected ${all}, got null`);
    expect(easeProblem([0, 0, 1])).toBe(`expected ${curve}, got 3 numbers`);
    expect(easeProblem([0, 0, 1, '1'])).toBe(`expected ${curve}, element 3 is not a finite number`);
    expect(easeProblem([0, 0, 1, Infinity])).toBe(`expected ${curve}, element 3 is not a finite number`);
    expect(easeProblem([1.5, 0, 1, 1])).toBe('x1 (element 0) must be between 0 and 1, got 1.5');
    expect(easeProblem([0, 0, -0.1, 1])).toBe('x2 (element 2) must be between 0 and 1, got -0.1');
    expect(easeProblem([0, -1.5, 1, 1])).toBe('y1 (element 1) must be between -1 and 2, got -1.5');
    expect(easeProblem([0, 0, 1, 2.5])).toBe('y2 (element 3) must be between -1 and 2, got 2.5');
  });

  it('toEase copies and freezes curves, keeps presets, and throws on bad values', () => {
    const input = [0.1, 0.2, 0.3, 0.4];
    const e = toEase(input as unknown as Ease);
    input[0] = 0.9;
    expect(e).toEqual([0.1, 0.2, 0.3, 0.4]);
    expect(Object.isFrozen(e)).toBe(true);
    expect(toEase('hold')).toBe('hold');
    expect(() => toEase('fast' as Ease)).toThrow('bad ease: unknown ease "fast"');
  });

  it('sameEase, easeCurve', () => {
    expect(sameEase([0, 0, 1, 1], [0, 0, 1, 1])).toBe(true);
    expect(sameEase([0, 0, 1, 1], [0, 0, 1, 0.5])).toBe(false);
    expect(sameEase('ease', CSS_EASES.ease)).toBe(false);
    expect(sameEase('hold', 'hold')).toBe(true);
    expect([easeCurve('linear'), easeCurve('hold'), easeCurve('ease-out'), easeCurve([0.2, 1, 0.3, 1])]).toEqual([null, null, [0, 0, 0.58, 1], [0.2, 1, 0.3, 1]]);
  });

  it('applyEase: linear is u, hold jumps at the end, presets follow CSS', () => {
    expect([applyEase('linear', 0.3), applyEase('hold', 0.3), applyEase('hold', 0.999), applyEase('hold', 1)]).toEqual([0.3, 0, 0, 1]);
    expect(Math.abs(applyEase('ease', 0.5) - 0.80240338758485698951)).toBeLessThan(1e-12);
    expect(Math.abs(applyEase([0.42, 0, 0.58, 1], 0.25) - 0.12916193104731981164)).toBeLessThan(1e-12);
    expect(applyEase([0.3, -0.4, 0.6, 1.5], 0.8)).toBeGreaterThan(1);
  });
});

describe('Timeline eases', () => {
  const two = () => new Timeline([{ frame: 0, matrix: I }, { frame: 10, matrix: tr(10, 0, 0), ease: 'ease-in' }]);

  it('keys carry their ease; linear by default', () => {
    const t = two();
    expect([t.easeAt(0), t.easeAt(10), t.easeAt(5)]).toEqual(['linear', 'ease-in', null]);
    expect(t.eased).toBe(true);
    expect(new Timeline([{ frame: 0, matrix: I }]).eased).toBe(false);
  });

  it('set: a new key is linear unless given an ease; a replaced key keeps its ease unless given one', () => {
    const t = two();
    t.set(5, I);
    t.set(10, tr(1, 0, 0));
    expect([t.easeAt(5), t.easeAt(10)]).toEqual(['linear', 'ease-in']);
    t.set(10, tr(2, 0, 0), 'hold');
    t.set(7, I, [0.1, 0, 0.9, 1]);
    expect([t.easeAt(10), t.easeAt(7)]).toEqual(['hold', [0.1, 0, 0.9, 1]]);
  });

  it('set with a bad ease throws and changes nothing', () => {
    const t = two();
    expect(() => t.set(3, I, [2, 0, 0, 1])).toThrow('bad ease: x1 (element 0) must be between 0 and 1, got 2');
    expect(t.frames()).toEqual([0, 10]);
    expect(t.version).toBe(0);
  });

  it('setEase changes one key (one version step), refuses a missing frame, throws on a bad ease', () => {
    const t = two();
    expect(t.setEase(0, 'ease-out')).toBe(true);
    expect(t.version).toBe(1);
    expect(t.easeAt(0)).toBe('ease-out');
    expect(t.setEase(4, 'ease')).toBe(false);
    expect(() => t.setEase(0, 'slow' as Ease)).toThrow('bad ease');
    expect([t.version, t.easeAt(0)]).toEqual([1, 'ease-out']);
  });

  it('setEase changes the in-betweens (the packed eases follow edits)', () => {
    const t = two();
    const out = new Float64Array(16);
    expect(t.evaluate(out, 5, 'polar-slerp')[12]).toBe(5);
    t.setEase(0, 'hold');
    expect(t.evaluate(out, 5, 'polar-slerp')[12]).toBe(0);
    t.setEase(0, 'linear');
    expect(t.evaluate(out, 5, 'polar-slerp')[12]).toBe(5);
  });

  it('replaceKeys sorts once, keeps the last of a repeated frame, steps version once', () => {
    const t = two();
    t.replaceKeys([
      { frame: 30, matrix: tr(3, 0, 0) }, { frame: -2, matrix: tr(1, 0, 0), ease: 'ease' },
      { frame: 30, matrix: tr(4, 0, 0), ease: 'hold' }, { frame: 5, matrix: I },
    ]);
    expect(t.version).toBe(1);
    expect(t.frames()).toEqual([-2, 5, 30]);
    expect(t.keys().map((k) => [k.frame, k.matrix[12], k.ease])).toEqual([[-2, 1, 'ease'], [5, 0, 'linear'], [30, 4, 'hold']]);
  });

  it('replaceKeys with a bad key or no keys throws and changes nothing', () => {
    const t = two();
    expect(() => t.replaceKeys([])).toThrow('a timeline needs at least one keyframe');
    expect(() => t.replaceKeys([{ frame: 1, matrix: I }, { frame: 2.5, matrix: I }])).toThrow('keyframe frames are integers, got 2.5');
    expect(() => t.replaceKeys([{ frame: 1, matrix: I, ease: [0, 0, 0] as unknown as Ease }])).toThrow('bad ease');
    expect([t.version, t.frames()]).toEqual([0, [0, 10]]);
  });

  it('replaceKeys moves 1,000 keys in one edit and the evaluation follows', () => {
    const keys = Array.from({ length: 1000 }, (_, i) => ({ frame: i * 2, matrix: tr(i, 0, 0), ease: (i % 2 ? 'ease' : 'linear') as Ease }));
    const t = new Timeline(keys);
    t.replaceKeys(t.keys().map((k) => ({ ...k, frame: k.frame + 7 })));
    expect([t.version, t.size, t.firstFrame, t.lastFrame, t.easeAt(9)]).toEqual([1, 1000, 7, 2005, 'ease']);
    expect(t.evaluate(new Float64Array(16), 8, 'polar-slerp')[12]).toBe(0.5);
  });

  it('keys() and the constructor copy: outside edits never reach the timeline', () => {
    const curve = [0.2, 0.1, 0.3, 0.9];
    const t = new Timeline([{ frame: 0, matrix: I, ease: curve as unknown as Ease }]);
    curve[0] = 1;
    const k = t.keys()[0];
    k.matrix[12] = 9;
    expect(t.easeAt(0)).toEqual([0.2, 0.1, 0.3, 0.9]);
    expect((t.matrixAt(0) as Float64Array)[12]).toBe(0);
  });

  it('remove drops the key with its ease', () => {
    const t = two();
    t.set(5, I, 'hold');
    t.remove(5);
    t.set(5, I);
    expect(t.easeAt(5)).toBe('linear');
  });
});
