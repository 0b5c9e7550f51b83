// The outliner: the scene's objects as a tree (children right under their
// parent, indented, parents first), click to select; virtualized, so only the
// rows in view exist in the DOM. Each shown row is `[data-testid=object-item]`
// with `data-name`, `aria-selected` and `aria-level`; the panel carries
// `data-count` (the number of objects), since the DOM does not hold them all.
// Invariants: names enter the DOM as text only; the selected object's row,
// whenever it is shown, has aria-selected="true" and every other shown row
// "false"; a parent index that is out of range or forms a cycle puts the
// object at the root rather than losing it; selecting scrolls its row into view.
// Cost: setObjects is O(n) in arrays (tree order) plus the rows in view;
// setSelected, scrolling and refreshes touch only the rows in view, and in
// them only the attributes and texts whose value changed.
import { el, setAttr, setText } from '../widgets/dom';
import { VirtualList } from '../widgets/virtuallist';

/** One outliner row's data. */
export interface OutlinerItem {
  readonly name: string;
  /** Index of the parent in the same list, or -1. */
  readonly parent: number;
  /** A short hint shown after the name (mesh name, "group", ...). */
  readonly hint?: string;
}

/** What the outliner reports. */
export interface OutlinerCallbacks {
  onSelect(index: number): void;
}

/** Row height in CSS pixels (matches `.tree .row` in studio.css). */
export const OUTLINER_ROW_HEIGHT = 22;

/** The object tree widget. */
export class Outliner {
  readonly element: HTMLElement;
  private readonly list: VirtualList;
  private readonly title: HTMLElement;
  private readonly empty: HTMLElement;
  private items: readonly OutlinerItem[] = [];
  /** Object index at each display position, and each object's depth and display position. */
  private order: Int32Array = new Int32Array(0);
  private depth: Int32Array = new Int32Array(0);
  private position: Int32Array = new Int32Array(0);
  private parents: Uint8Array = new Uint8Array(0);
  private selected = -1;

  constructor(private readonly callbacks: OutlinerCallbacks) {
    this.list = new VirtualList({
      rowHeight: OUTLINER_ROW_HEIGHT,
      bodyTag: 'ul',
      create: () => this.createRow(),
      render: (row, k) => this.renderRow(row, k),
    });
    const tree = this.list.body;
    tree.classList.add('tree');
    tree.setAttribute('role', 'tree');
    tree.setAttribute('aria-label', 'Objects');
    this.list.element.classList.add('tree-scroll');
    this.title = el('p', { class: 'scene-name', testid: 'scene-name' });
    this.empty = el('p', { class: 'empty', text: 'No objects' });
    this.element = el('nav', { class: 'panel outliner', testid: 'outliner', attrs: { 'aria-label': 'Outliner', 'data-count': '0' } }, [
      el('h2', { text: 'Scene' }),
      this.title,
      this.empty,
      this.list.element,
    ]);
    tree.addEventListener('click', (e) => this.pick(e.target));
    tree.addEventListener('mousedown', (e) => e.preventDefault()); // a click selects; the keys stay with the page
    tree.addEventListener('keydown', (e) => this.onKey(e));
  }

  /** Shows the scene's name above the tree (as text). */
  setTitle(name: string): void {
    this.title.textContent = name;
    this.title.title = name;
  }

  /** Replaces the tree. */
  setObjects(items: readonly OutlinerItem[]): void {
    this.items = items;
    const t = treeOrder(items);
    this.order = t.order;
    this.depth = t.depth;
    this.parents = t.hasChildren;
    this.position = new Int32Array(items.length);
    for (let k = 0; k < t.order.length; k++) this.position[t.order[k]] = k;
    this.selected = -1;
    this.element.dataset.count = String(items.length);
    this.empty.hidden = items.length > 0;
    this.list.element.scrollTop = 0;
    this.list.setCount(items.length);
  }

  /** Marks `index` (or nothing, -1) as selected and scrolls its row into view. */
  setSelected(index: number): void {
    const old = this.selected;
    this.selected = index >= 0 && index < this.items.length ? index : -1;
    // Scroll (which reads scrollTop) before writing any row, so the read never forces a layout of dirtied rows.
    if (this.selected >= 0) this.list.scrollToIndex(this.position[this.selected]);
    if (old >= 0 && old < this.items.length) this.list.refreshIndex(this.position[old]);
    if (this.selected >= 0) this.list.refreshIndex(this.position[this.selected]);
  }

  private createRow(): HTMLElement {
    const li = el('li', { testid: 'object-item', attrs: { role: 'treeitem', tabindex: '-1' } }, [
      el('div', { class: 'row' }, [el('span', { class: 'name' }), el('span', { class: 'hint' })]),
    ]);
    return li;
  }

  /** Fills a row, writing only what differs from what it shows (a refresh of an unchanged row touches nothing). */
  private renderRow(li: HTMLElement, k: number): void {
    const i = this.order[k];
    const item = this.items[i];
    const row = li.firstElementChild as HTMLElement;
    const [name, hint] = row.children;
    setText(name, item.name);
    setText(hint, item.hint ?? '');
    const pad = `${6 + 14 * this.depth[i]}px`;
    if (row.style.paddingLeft !== pad) row.style.paddingLeft = pad;
    setAttr(li, 'data-name', item.name);
    setAttr(li, 'data-index', String(i));
    setAttr(li, 'aria-level', String(this.depth[i] + 1));
    setAttr(li, 'aria-selected', String(i === this.selected));
    setAttr(li, 'tabindex', i === this.selected ? '0' : '-1');
    setAttr(li, 'aria-expanded', this.parents[i] ? 'true' : null);
  }

  private pick(target: EventTarget | null): void {
    const li = (target as HTMLElement | null)?.closest?.('[data-testid=object-item]') as HTMLElement | null;
    if (li) this.callbacks.onSelect(Number(li.dataset.index));
  }

  private onKey(e: KeyboardEvent): void {
    if (e.key !== 'Enter' && e.key !== ' ') return;
    e.preventDefault();
    e.stopPropagation();
    this.pick(e.target);
  }
}

/** The tree in display order: parents first, each followed by its children (depth-first, index order). */
export interface TreeOrder {
  /** Object index at each display position. */
  order: Int32Array;
  /** Depth of each object (0 for a root). */
  depth: Int32Array;
  /** 1 where an object has children. */
  hasChildren: Uint8Array;
}

/**
 * Lays the items out depth-first without recursion, O(n). An out-of-range or
 * self parent makes a root; an object whose parent chain never reaches a root
 * (a cycle) is shown at the root, in index order, with what hangs from it.
 */
export function treeOrder(items: readonly OutlinerItem[]): TreeOrder {
  const n = items.length;
  const children: number[][] = Array.from({ length: n }, () => []);
  const starts: number[] = [];
  for (let i = 0; i < n; i++) {
    const p = items[i].parent;
    if (p >= 0 && p < n && p !== i) children[p].push(i);
    else starts.push(i);
  }
  const order = new Int32Array(n), depth = new Int32Array(n), hasChildren = new Uint8Array(n);
  const seen = new Uint8Array(n);
  let k = 0;
  const walk = (root: number) => {
    const stack = [root];
    depth[root] = 0;
    seen[root] = 1;
    while (stack.length > 0) {
      const i = stack.pop()!;
      order[k++] = i;
      const kids = children[i];
      for (let c = kids.length - 1; c >= 0; c--) {
        const j = kids[c];
        if (seen[j]) continue;
        seen[j] = hasChildren[i] = 1;
        depth[j] = depth[i] + 1;
        stack.push(j);
      }
    }
  };
  for (const r of starts) walk(r);
  for (let i = 0; i < n; i++) if (!seen[i]) walk(i);
  return { order, depth, hasChildren };
}
