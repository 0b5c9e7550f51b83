// MovedItemsTracker: the live pane's moved items between two redraws.
import { describe, expect, it } from 'vitest';
import { MovedItemsTracker } from '../../../src/ui/viewport/moveditems';

const itemOf = Int32Array.of(0, -1, 1, 2, 3); // object 1 is a group (no item)

describe('MovedItemsTracker', () => {
  it('knows nothing before the first redraw', () => {
    const t = new MovedItemsTracker();
    t.nodesMoved([0], itemOf);
    expect(t.moved).toBeNull();
    expect(t.version).toBe(1);
  });

  it('lists the items of the nodes moved since the last redraw, from its version', () => {
    const t = new MovedItemsTracker();
    t.drawn();
    t.nodesMoved([1, 2], itemOf);
    t.nodesMoved([4], itemOf);
    const m = t.moved!;
    expect(m.since).toBe(0);
    expect(t.version).toBe(2);
    expect(Array.from(m.items as Int32Array).slice(0, m.count)).toEqual([1, 3]);
    t.drawn();
    expect(t.moved!.since).toBe(2);
    expect(t.moved!.count).toBe(0);
  });

  it('gives up (null) after more than it keeps, until the next redraw', () => {
    const t = new MovedItemsTracker();
    t.drawn();
    const many = Int32Array.from({ length: 600 }, () => 0);
    t.nodesMoved(many, itemOf);
    expect(t.moved).toBeNull();
    t.nodesMoved([0], itemOf);
    expect(t.moved).toBeNull();
    t.drawn();
    expect(t.moved).not.toBeNull();
  });
});
