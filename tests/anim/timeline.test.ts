// Timeline as the original framework's sorted set, and its cursor.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { MODES, Timeline } from '../../src/anim';
import { I, rz, tr } from './helpers';

function timeline(...frames: number[]): Timeline {
  return new Timeline(frames.map((f) => ({ frame: f, matrix: tr(f, 0, 0) })));
}

describe('Timeline sorted set', () => {
  it('keeps keys sorted whatever the insertion order', () => {
    const t = timeline(20, -5, 7);
    t.set(3, I);
    expect(t.frames()).toEqual([-5, 3, 7, 20]);
    expect([t.size, t.firstFrame, t.lastFrame]).toEqual([4, -5, 20]);
  });

  it('set at an existing frame replaces the matrix, keeping one key', () => {
    const t = timeline(0, 10);
    t.set(10, tr(9, 9, 9));
    expect(t.frames()).toEqual([0, 10]);
    expect(Array.from(t.matrixAt(10) as Float64Array)).toEqual(tr(9, 9, 9));
  });

  it('remove deletes a key, refuses a missing frame and always keeps the last key', () => {
    const t = timeline(0, 10, 20);
    expect(t.remove(5)).toBe(false);
    expect(t.remove(10)).toBe(true);
    expect(t.remove(0)).toBe(true);
    expect(t.remove(20)).toBe(false);
    expect(t.frames()).toEqual([20]);
  });

  it('has, matrixAt (a copy) and null for missing frames', () => {
    const t = timeline(0, 10);
    expect([t.has(0), t.has(10), t.has(5), t.has(0.5)]).toEqual([true, true, false, false]);
    expect(t.matrixAt(5)).toBeNull();
    const m = t.matrixAt(10) as Float64Array;
    m[12] = 99;
    expect((t.matrixAt(10) as Float64Array)[12]).toBe(10);
  });

  it('prevKey and nextKey are strictly before and after, null at the ends', () => {
    const t = timeline(0, 10, 20);
    expect([t.prevKey(10), t.nextKey(10)]).toEqual([0, 20]);
    expect([t.prevKey(12.5), t.nextKey(12.5)]).toEqual([10, 20]);
    expect([t.prevKey(0), t.nextKey(20)]).toEqual([null, null]);
    expect([t.prevKey(-100), t.nextKey(-100)]).toEqual([null, 0]);
    expect([t.prevKey(100), t.nextKey(100)]).toEqual([20, null]);
  });

  it('version grows on each edit and not on refused ones', () => {
    const t = timeline(0);
    expect(t.version).toBe(0);
    t.set(5, I);
    t.set(5, I);
    expect(t.version).toBe(2);
    t.remove(7);
    expect(t.version).toBe(2);
    t.remove(5);
    expect(t.version).toBe(3);
  });

  it('rejects fractional frames, wrong matrix sizes and empty timelines', () => {
    const t = timeline(0);
    expect(() => t.set(1.5, I)).toThrow('keyframe frames are integers, got 1.5');
    expect(() => t.set(1, [1, 2, 3])).toThrow('a keyframe matrix has 16 numbers, got 3');
    expect(() => new Timeline([])).toThrow('a timeline needs at least one keyframe');
  });

  it('stores keys as affine transforms (last row 0 0 0 1)', () => {
    const t = timeline(0);
    t.set(4, [1, 0, 0, 1e-17, 0, 1, 0, 0, 0, 0, 1, -2e-18, 3, 4, 5, 0.9999999999999999]);
    expect(Array.from(t.matrixAt(4) as Float64Array)).toEqual(tr(3, 4, 5));
  });

  it('copies the matrices it is given', () => {
    const m = tr(1, 2, 3);
    const t = new Timeline([{ frame: 0, matrix: m }]);
    m[12] = 50;
    expect((t.matrixAt(0) as Float64Array)[12]).toBe(1);
  });

  it('re-prepares keys after an edit (a new key changes the in-betweens)', () => {
    const t = new Timeline([{ frame: 0, matrix: I }, { frame: 10, matrix: tr(10, 0, 0) }]);
    const out = new Float64Array(16);
    expect(t.evaluate(out, 5, 'polar-slerp')[12]).toBe(5);
    t.set(5, tr(0, 0, 0));
    expect(t.evaluate(out, 7.5, 'polar-slerp')[12]).toBe(5);
  });
});

describe('Timeline cursor', () => {
  it('gives the same values for any order of frames as a fresh timeline does', () => {
    const keys = [0, 3, 4, 10, 11, 30].map((f, i) => ({ frame: f, matrix: rz(i * 37, [f, i, 0]) }));
    const shared = new Timeline(keys);
    const a = new Float64Array(16);
    const b = new Float64Array(16);
    fc.assert(fc.property(fc.array(fc.double({ min: -5, max: 35, noNaN: true }), { maxLength: 40 }), fc.constantFrom(...MODES), (frames, mode) => {
      for (const f of frames) {
        shared.evaluate(a, f, mode);
        new Timeline(keys).evaluate(b, f, mode);
        expect(Array.from(a)).toEqual(Array.from(b));
      }
    }));
  });
});
