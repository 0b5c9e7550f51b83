// The outliner: the scene's objects as a tree (children under their parent),
// click to select. Each row is `[data-testid=object-item]` with `data-name`
// and `aria-selected`.
// Invariants: names enter the DOM as text only; exactly the selected row has
// aria-selected="true" (all others "false"); a parent index that is out of
// range or forms a cycle puts the object at the root rather than losing it.
// Cost: setObjects builds one <li> per object (O(n)); setSelected touches two.
import { el } from '../widgets/dom';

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

/** The object tree widget. */
export class Outliner {
  readonly element: HTMLElement;
  private readonly tree: HTMLElement;
  private readonly title: HTMLElement;
  private rows: HTMLElement[] = [];
  private selected = -1;

  constructor(private readonly callbacks: OutlinerCallbacks) {
    this.tree = el('ul', { class: 'tree', attrs: { role: 'tree', 'aria-label': 'Objects' } });
    this.title = el('p', { class: 'scene-name', testid: 'scene-name' });
    this.element = el('nav', { class: 'panel outliner', testid: 'outliner', attrs: { 'aria-label': 'Outliner' } }, [
      el('h2', { text: 'Scene' }),
      this.title,
      this.tree,
    ]);
    this.tree.addEventListener('click', (e) => this.pick(e.target));
    this.tree.addEventListener('mousedown', (e) => e.preventDefault()); // a click selects; the keys stay with the page
    this.tree.addEventListener('keydown', (e) => this.onKey(e));
  }

  /** Shows the scene's name above the tree (as text). */
  setTitle(name: string): void {
    this.title.textContent = name;
    this.title.title = name;
  }

  /** Replaces the tree. */
  setObjects(items: readonly OutlinerItem[]): void {
    this.rows = items.map((item, i) => this.row(item, i));
    const children = items.map(() => [] as number[]);
    const roots: number[] = [];
    items.forEach((item, i) => (isValidParent(items, i) ? children[item.parent].push(i) : roots.push(i)));
    const attach = (into: HTMLElement, indices: number[]) => {
      for (const i of indices) {
        into.appendChild(this.rows[i]);
        if (children[i].length > 0) {
          const group = el('ul', { attrs: { role: 'group' } });
          attach(group, children[i]);
          this.rows[i].appendChild(group);
          this.rows[i].setAttribute('aria-expanded', 'true');
        }
      }
    };
    this.tree.replaceChildren();
    attach(this.tree, roots);
    this.selected = -1;
    if (items.length === 0) this.tree.appendChild(el('li', { class: 'empty', text: 'No objects', attrs: { role: 'none' } }));
  }

  /** Marks `index` (or nothing, -1) as selected. */
  setSelected(index: number): void {
    const old = this.rows[this.selected];
    if (old) {
      old.setAttribute('aria-selected', 'false');
      old.tabIndex = -1;
    }
    this.selected = index;
    const row = this.rows[index];
    if (!row) return;
    row.setAttribute('aria-selected', 'true');
    row.tabIndex = 0;
    (row.firstElementChild as HTMLElement).scrollIntoView({ block: 'nearest' });
  }

  private row(item: OutlinerItem, index: number): HTMLElement {
    const label = el('div', { class: 'row' }, [el('span', { class: 'name', text: item.name })]);
    if (item.hint) label.appendChild(el('span', { class: 'hint', text: item.hint }));
    const li = el('li', {
      testid: 'object-item',
      attrs: { role: 'treeitem', 'data-name': item.name, 'data-index': String(index), 'aria-selected': 'false', tabindex: '-1' },
    }, [label]);
    return li;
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

/** True when following `parent` links from i reaches a root without a cycle. */
function isValidParent(items: readonly OutlinerItem[], i: number): boolean {
  const p = items[i].parent;
  if (p < 0 || p >= items.length || p === i) return false;
  let steps = 0;
  for (let j = p; j >= 0 && j < items.length; j = items[j].parent) {
    if (j === i || ++steps > items.length) return false;
  }
  return true;
}
