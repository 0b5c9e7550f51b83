// Windowing math for virtualized lists of fixed-height rows: which rows a
// scrolled viewport shows (plus an overscan margin), and where to scroll so a
// row comes into view. Pure numbers, no DOM (unit-tested in Node).
// Invariants: 0 <= first <= last <= count (last exclusive); a row that is
// already fully visible never moves the scroll position.
// Cost: O(1).

/** A half-open range of row indices [first, last). */
export interface RowWindow {
  first: number;
  last: number;
}

/**
 * The rows a viewport `height` pixels tall shows at `scrollTop`, widened by
 * `overscan` rows on each side and clipped to [0, count). Writes into `out`.
 */
export function visibleRows(out: RowWindow, scrollTop: number, height: number, rowHeight: number, count: number, overscan = 0): RowWindow {
  if (count <= 0 || !(rowHeight > 0)) {
    out.first = out.last = 0;
    return out;
  }
  const top = Math.max(0, scrollTop);
  const first = Math.floor(top / rowHeight) - overscan;
  const last = Math.ceil((top + Math.max(0, height)) / rowHeight) + overscan;
  out.first = Math.max(0, Math.min(count, first));
  out.last = Math.max(out.first, Math.min(count, last));
  return out;
}

/**
 * The scroll position that shows row `index` fully with the least movement
 * ("nearest"): unchanged when it is visible, else its top or bottom edge at
 * the viewport's edge. Never negative; never past the end of the list.
 */
export function scrollToRow(scrollTop: number, height: number, rowHeight: number, count: number, index: number): number {
  const max = Math.max(0, count * rowHeight - height);
  const top = index * rowHeight;
  const bottom = top + rowHeight;
  let next = scrollTop;
  if (top < scrollTop) next = top;
  else if (bottom > scrollTop + height) next = bottom - height;
  return Math.max(0, Math.min(max, next));
}
