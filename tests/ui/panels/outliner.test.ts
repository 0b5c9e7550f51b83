import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { treeOrder, type OutlinerItem } from '../../../src/ui/panels/outliner';

const items = (parents: number[]): OutlinerItem[] => parents.map((parent, i) => ({ name: `o${i}`, parent }));

describe('treeOrder', () => {
  it('puts children right after their parent, depth-first in index order', () => {
    // 0 root; 1 child of 3; 2 root; 3 child of 0; 4 child of 0; 5 child of 1
    const t = treeOrder(items([-1, 3, -1, 0, 0, 1]));
    expect([...t.order]).toEqual([0, 3, 1, 5, 4, 2]);
    expect([...t.depth]).toEqual([0, 2, 0, 1, 1, 3]);
    expect([...t.hasChildren]).toEqual([1, 1, 0, 1, 0, 0]);
  });
  it('makes roots of out-of-range and self parents, puts a cycle after them and never loses an object', () => {
    // 0 -> 1 -> 0 is a cycle; 2 points into it; 3 to itself; 4 out of range; 5 child of 3
    const t = treeOrder(items([1, 0, 0, 3, 99, 3]));
    expect([...t.order]).toEqual([3, 5, 4, 0, 1, 2]);
    expect([...t.depth]).toEqual([0, 1, 1, 0, 0, 1]);
    expect([...t.hasChildren]).toEqual([1, 0, 0, 1, 0, 0]);
  });
  it('shows every object exactly once, each child after its parent unless in a cycle (property)', () => {
    fc.assert(fc.property(fc.array(fc.integer({ min: -2, max: 40 }), { maxLength: 40 }), (parents) => {
      const t = treeOrder(items(parents));
      expect([...t.order].sort((a, b) => a - b)).toEqual(parents.map((_, i) => i));
      const at = new Map([...t.order].map((i, k) => [i, k]));
      parents.forEach((p, i) => {
        if (t.depth[i] > 0) {
          expect(at.get(p)!).toBeLessThan(at.get(i)!);
          expect(t.depth[i]).toBe(t.depth[p] + 1);
        }
      });
    }));
  });
  it('handles a chain deeper than any call stack', () => {
    const n = 50_000;
    const t = treeOrder(items(Array.from({ length: n }, (_, i) => i - 1)));
    expect(t.order[n - 1]).toBe(n - 1);
    expect(t.depth[n - 1]).toBe(n - 1);
  });
  it('is empty for no items', () => {
    expect(treeOrder([]).order.length).toBe(0);
  });
});
