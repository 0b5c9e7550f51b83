// A virtualized list of fixed-height rows: a scrolling viewport whose body is
// as tall as all rows, holding DOM elements only for the rows in view (plus
// an overscan margin), reused as the list scrolls. The outliner uses it; the
// dope sheet's rows can too (one `render` per visible row).
// Invariants: the body's children are the pooled rows in index order (so DOM
// order is list order); a row element shows exactly one index at a time;
// `render` is called only for rows whose index changed or on refresh; the
// caller owns the rows' content and attributes, the list only their position.
// Cost: a scroll or resize renders at most the rows that came into view;
// setCount and refresh render the visible rows (O(rows in view), never O(count)).
import { scrollToRow, visibleRows, type RowWindow } from './windowing';

/** How rows are made and filled. */
export interface VirtualListOptions {
  /** Row height in CSS pixels (every row has this height). */
  readonly rowHeight: number;
  /** Rows rendered beyond each edge of the viewport (default 8). */
  readonly overscan?: number;
  /** The tag of the body that holds the rows (default 'div'; 'ul' for lists and trees). */
  readonly bodyTag?: keyof HTMLElementTagNameMap;
  /** Makes an empty row element (the list positions it). */
  create(): HTMLElement;
  /** Fills `row` to show item `index`. */
  render(row: HTMLElement, index: number): void;
}

/** The scrolling viewport with its pooled rows. */
export class VirtualList {
  /** The scrolling element (give it a height through CSS). */
  readonly element: HTMLElement;
  /** The element that holds the rows (set roles on it). */
  readonly body: HTMLElement;
  private readonly pool: HTMLElement[] = [];
  private readonly shown: number[] = [];
  private readonly window: RowWindow = { first: 0, last: 0 };
  private total = 0;
  private viewHeight = 0;

  constructor(private readonly options: VirtualListOptions) {
    this.body = document.createElement(options.bodyTag ?? 'div');
    this.body.className = 'vlist-body';
    this.element = document.createElement('div');
    this.element.className = 'vlist';
    this.element.append(this.body);
    this.element.addEventListener('scroll', () => this.update(false));
    new ResizeObserver(() => {
      this.viewHeight = this.element.clientHeight;
      this.update(false);
    }).observe(this.element);
  }

  /** Sets the number of rows and re-renders the rows in view. */
  setCount(count: number): void {
    this.total = Math.max(0, count);
    this.body.style.height = `${this.total * this.options.rowHeight}px`;
    this.update(true);
  }

  /** Re-renders every row in view (the data behind them changed). */
  refresh(): void {
    this.update(true);
  }

  /** Re-renders the row showing `index`, if it is in view. */
  refreshIndex(index: number): void {
    const k = index - this.window.first;
    if (k >= 0 && k < this.pool.length && this.shown[k] === index) this.options.render(this.pool[k], index);
  }

  /** Scrolls the least distance that shows row `index` whole, and renders it. */
  scrollToIndex(index: number): void {
    if (index < 0 || index >= this.total) return;
    const h = this.height();
    const top = scrollToRow(this.element.scrollTop, h, this.options.rowHeight, this.total, index);
    if (top !== this.element.scrollTop) this.element.scrollTop = top;
    this.update(false);
  }

  /** The viewport's height, measured once and then kept by the ResizeObserver. */
  private height(): number {
    if (this.viewHeight <= 0) this.viewHeight = this.element.clientHeight;
    return this.viewHeight;
  }

  private update(force: boolean): void {
    const { rowHeight, overscan = 8 } = this.options;
    // Before the first layout the height is unknown: render a screenful.
    const h = this.height() || 30 * rowHeight;
    const w = visibleRows(this.window, this.element.scrollTop, h, rowHeight, this.total, overscan);
    const n = w.last - w.first;
    while (this.pool.length < n) {
      const row = this.options.create();
      row.style.height = `${rowHeight}px`;
      this.pool.push(row);
      this.shown.push(-1);
      this.body.append(row);
    }
    while (this.pool.length > n) {
      this.pool.pop()!.remove();
      this.shown.pop();
    }
    for (let k = 0; k < n; k++) {
      const index = w.first + k;
      if (!force && this.shown[k] === index) continue;
      const row = this.pool[k];
      row.style.transform = `translateY(${index * rowHeight}px)`;
      this.shown[k] = index;
      this.options.render(row, index);
    }
  }
}
