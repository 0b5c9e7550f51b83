// Which draw items of the live pane moved since the last redraw, so the
// renderer re-packs just those (render/instances.ts packItems): the engine
// reports the nodes whose world changed on every update (whoever ran it),
// this keeps them as item indices until the next redraw takes them.
// Invariants: `version` grows with every update that moved a node (the live
// pane's itemsVersion); `moved` lists every item that moved since the
// version of the last redraw, or is null (unknown: after a burst of more
// than LIMIT, e.g. a frame change that moves the whole crowd); listing an
// item that did not move costs a rewrite, never a wrong picture.
// Cost: O(moved nodes) per update, no allocation.
import type { MovedItems } from '../../render/frame';

/** Moved items kept between two redraws at most (beyond, the renderer packs everything anyway). */
const LIMIT = 512;

/** The live pane's moved items between redraws. */
export class MovedItemsTracker {
  /** Counts engine updates that moved a node. */
  version = 0;
  private readonly list: MovedItems & { items: Int32Array } = { since: Number.NaN, items: new Int32Array(LIMIT), count: 0 };
  private overflow = true; // nothing drawn yet: unknown

  /** An engine update moved `nodes`; `itemOf` maps a node to its draw item (-1: none). */
  nodesMoved(nodes: ArrayLike<number>, itemOf: ArrayLike<number>): void {
    this.version++;
    if (this.overflow) return;
    const list = this.list;
    if (list.count + nodes.length > LIMIT) {
      this.overflow = true;
      return;
    }
    for (let k = 0; k < nodes.length; k++) {
      const item = itemOf[nodes[k]];
      if (item >= 0) list.items[list.count++] = item;
    }
  }

  /** The items moved since the last redraw, or null when that is not known. */
  get moved(): MovedItems | null {
    return this.overflow ? null : this.list;
  }

  /** A redraw drew the items as they are at `version`: start the next list from there. */
  drawn(): void {
    this.list.since = this.version;
    this.list.count = 0;
    this.overflow = false;
  }
}
