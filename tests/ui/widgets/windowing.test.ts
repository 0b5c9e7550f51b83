import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { scrollToRow, visibleRows, type RowWindow } from '../../../src/ui/widgets/windowing';

const win = (): RowWindow => ({ first: -1, last: -1 });

describe('visibleRows', () => {
  it('covers the viewport, with overscan, clipped to the list', () => {
    // rows of 20 px, 100 px viewport scrolled to 50: rows 2 (40..60) to 7 (140..160) show.
    expect(visibleRows(win(), 50, 100, 20, 1000)).toEqual({ first: 2, last: 8 });
    expect(visibleRows(win(), 50, 100, 20, 1000, 3)).toEqual({ first: 0, last: 11 });
    expect(visibleRows(win(), 0, 100, 20, 3)).toEqual({ first: 0, last: 3 });
    expect(visibleRows(win(), 19_900, 100, 20, 1000, 2)).toEqual({ first: 993, last: 1000 });
  });
  it('is empty for no rows or a bad row height, and writes into out', () => {
    const out = win();
    expect(visibleRows(out, 0, 100, 20, 0)).toBe(out);
    expect(out).toEqual({ first: 0, last: 0 });
    expect(visibleRows(win(), 0, 100, 0, 10)).toEqual({ first: 0, last: 0 });
  });
  it('holds every row that intersects the viewport (property)', () => {
    fc.assert(fc.property(
      fc.integer({ min: 0, max: 5000 }), fc.integer({ min: 1, max: 40 }), fc.integer({ min: 0, max: 2000 }),
      fc.integer({ min: 0, max: 100_000 }), fc.integer({ min: 0, max: 10 }),
      (count, rowHeight, height, scrollTop, overscan) => {
        const w = visibleRows(win(), scrollTop, height, rowHeight, count, overscan);
        expect(0 <= w.first && w.first <= w.last && w.last <= count).toBe(true);
        for (let i = 0; i < count; i++) {
          const top = i * rowHeight, bottom = top + rowHeight;
          if (bottom > scrollTop && top < scrollTop + height) expect(i >= w.first && i < w.last).toBe(true);
        }
        expect(w.last - w.first).toBeLessThanOrEqual(Math.ceil(height / rowHeight) + 1 + 2 * overscan);
      },
    ), { numRuns: 200 });
  });
});

describe('scrollToRow', () => {
  it('moves the least distance, and not at all for a visible row', () => {
    expect(scrollToRow(100, 100, 20, 1000, 6)).toBe(100); // 120..140 inside 100..200
    expect(scrollToRow(100, 100, 20, 1000, 2)).toBe(40); // top edge
    expect(scrollToRow(100, 100, 20, 1000, 12)).toBe(160); // 240..260: bottom at 260
    expect(scrollToRow(100, 100, 20, 1000, 999)).toBe(19_900);
  });
  it('stays within the scrollable range', () => {
    expect(scrollToRow(0, 500, 20, 5, 4)).toBe(0); // the list is shorter than the view
    expect(scrollToRow(-30, 100, 20, 1000, 0)).toBe(0);
  });
  it('always shows the row whole when it fits (property)', () => {
    fc.assert(fc.property(
      fc.integer({ min: 1, max: 5000 }), fc.integer({ min: 1, max: 40 }), fc.integer({ min: 40, max: 2000 }),
      fc.integer({ min: 0, max: 100_000 }), fc.nat(),
      (count, rowHeight, height, start, pick) => {
        const index = pick % count;
        const max = Math.max(0, count * rowHeight - height);
        const s0 = Math.min(start, max);
        const s = scrollToRow(s0, height, rowHeight, count, index);
        if (rowHeight <= height) {
          expect(index * rowHeight).toBeGreaterThanOrEqual(s);
          expect((index + 1) * rowHeight).toBeLessThanOrEqual(s + height);
        }
        expect(s >= 0 && s <= max).toBe(true);
      },
    ), { numRuns: 200 });
  });
});
