import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { reuseSorted } from '../../../src/ui/widgets/reuse';

/** Applies a plan to labelled elements: returns the element (old index or 'new') behind each new entry, and the old ones removed. */
function apply(old: readonly number[], plan: Int32Array): { taken: number[]; removed: number[] } {
  const taken = Array.from(plan).filter((k) => k >= 0);
  return { taken, removed: old.map((_, k) => k).filter((k) => !taken.includes(k)) };
}

const sortedSet = fc.uniqueArray(fc.integer({ min: 0, max: 60 }), { maxLength: 25 }).map((a) => a.sort((x, y) => x - y));

describe('reuseSorted', () => {
  it('inserts one element for an added key and keeps every other', () => {
    expect(Array.from(reuseSorted([0, 10, 20], [0, 1, 10, 20]))).toEqual([0, -1, 1, 2]);
  });

  it('removes only the element of a removed key', () => {
    const plan = reuseSorted([0, 1, 10, 20], [0, 10, 20]);
    expect(Array.from(plan)).toEqual([0, 2, 3]);
    expect(apply([0, 1, 10, 20], plan).removed).toEqual([1]);
  });

  it('rewrites elements in place for a list of other keys (a selection change)', () => {
    expect(Array.from(reuseSorted([0, 10, 20], [5, 15, 25]))).toEqual([0, 1, 2]);
    expect(Array.from(reuseSorted([0, 10], [5, 15, 25]))).toEqual([0, 1, -1]);
    expect(Array.from(reuseSorted([0, 10, 20, 30], [5]))).toEqual([0]);
    expect(Array.from(reuseSorted([], [1, 2]))).toEqual([-1, -1]);
    expect(Array.from(reuseSorted([1, 2], []))).toEqual([]);
  });

  it('keeps every shared key\'s element, takes old elements in order, and reuses before it creates', () => {
    fc.assert(fc.property(sortedSet, sortedSet, (old, next) => {
      const plan = reuseSorted(old, next);
      expect(plan.length).toBe(next.length);
      const taken = Array.from(plan).filter((k) => k >= 0);
      for (let t = 1; t < taken.length; t++) expect(taken[t]).toBeGreaterThan(taken[t - 1]); // in order: nothing moves
      next.forEach((f, j) => {
        const k = old.indexOf(f);
        if (k >= 0) expect(plan[j]).toBe(k); // a shared key keeps its element
        else if (plan[j] >= 0) expect(next).not.toContain(old[plan[j]]); // only a gone key's element is rewritten
      });
      const shared = next.filter((f) => old.includes(f)).length;
      expect(taken.length).toBeGreaterThanOrEqual(shared);
      expect(taken.length).toBeLessThanOrEqual(Math.min(old.length, next.length));
    }));
  });

  it('creates nothing when the lists are as long and share no key', () => {
    fc.assert(fc.property(sortedSet, (old) => {
      const next = old.map((f) => f + 100);
      expect(Array.from(reuseSorted(old, next))).toEqual(old.map((_, k) => k));
    }));
  });
});
