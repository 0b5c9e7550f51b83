// Key-set operations of the dope sheet: move, scale about a frame, delete,
// paste, collisions, and the edit built from them (applied, undone, redone).
import { describe, expect, it } from 'vitest';
import { Timeline, Engine } from '../../../src/anim';
import type { Ease } from '../../../src/anim/ease';
import { applyEdit, keyEdit } from '../../../src/ui/session/edits';
import { deleteKeys, keyChanges, moveKeys, pasteKeys, scaleKeys, type KeyData, type KeySnapshot } from '../../../src/ui/session/keyops';

const m = (x: number) => [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, 0, 0, 1];
const k = (frame: number, x = frame, ease: Ease = 'linear'): KeyData => ({ frame, matrix: m(x), ease });
const frames = (keys: readonly KeyData[] | undefined) => keys?.map((key) => key.frame);
const xs = (keys: readonly KeyData[] | undefined) => keys?.map((key) => key.matrix[12]);
const sel = (entries: [number, number[]][]) => new Map(entries.map(([i, f]) => [i, new Set(f)]));
const snap: KeySnapshot = new Map([
  [0, [k(0), k(10), k(20), k(30)]],
  [1, [k(0), k(12, 12, 'hold')]],
]);

describe('moveKeys', () => {
  it('moves the selected keys of every object by whole frames and keeps the others', () => {
    const r = moveKeys(snap, sel([[0, [10, 20]], [1, [12]]]), 3);
    expect(frames(r.keys.get(0))).toEqual([0, 13, 23, 30]);
    expect(xs(r.keys.get(0))).toEqual([0, 10, 20, 30]);
    expect(frames(r.keys.get(1))).toEqual([0, 15]);
    expect(r.keys.get(1)![1].ease).toBe('hold');
    expect([...r.selection.get(0)!]).toEqual([13, 23]);
    expect(r.replaced).toBe(0);
  });

  it('a moved key replaces an unselected key at its landing frame and counts it', () => {
    const r = moveKeys(snap, sel([[0, [10, 20]]]), 10);
    expect(frames(r.keys.get(0))).toEqual([0, 20, 30]);
    expect(xs(r.keys.get(0))).toEqual([0, 10, 20]); // 20 <- the key from 10, 30 <- the key from 20
    expect(r.replaced).toBe(1);
  });

  it('moving selected keys over one another (a chain) replaces nothing', () => {
    const r = moveKeys(snap, sel([[0, [0, 10, 20, 30]]]), 10);
    expect(frames(r.keys.get(0))).toEqual([10, 20, 30, 40]);
    expect(r.replaced).toBe(0);
  });

  it('ignores selected frames that hold no key and objects without a selection', () => {
    const r = moveKeys(snap, sel([[0, [5, 10]]]), -2);
    expect(frames(r.keys.get(0))).toEqual([0, 8, 20, 30]);
    expect(r.keys.has(1)).toBe(false);
  });
});

describe('scaleKeys', () => {
  it('scales about the pivot with frames rounded', () => {
    const r = scaleKeys(snap, sel([[0, [0, 10, 20, 30]]]), 10, 1.5);
    expect(frames(r.keys.get(0))).toEqual([-5, 10, 25, 40]);
  });

  it('halving merges keys that round onto one frame (the later wins)', () => {
    const r = scaleKeys(new Map([[0, [k(0), k(1), k(2), k(3)]]]), sel([[0, [0, 1, 2, 3]]]), 0, 0.5);
    // 0 -> 0, 1 -> round(0.5) = 1, 2 -> 1, 3 -> round(1.5) = 2
    expect(frames(r.keys.get(0))).toEqual([0, 1, 2]);
    expect(xs(r.keys.get(0))).toEqual([0, 2, 3]);
    expect(r.merged).toBe(1);
  });

  it('a negative factor mirrors about the pivot; zero is refused', () => {
    expect(frames(scaleKeys(snap, sel([[0, [0, 10]]]), 10, -1).keys.get(0))).toEqual([10, 20, 30]);
    expect(xs(scaleKeys(snap, sel([[0, [0, 10]]]), 10, -1).keys.get(0))).toEqual([10, 0, 30]);
    expect(() => scaleKeys(snap, sel([[0, [0]]]), 0, 0)).toThrow(RangeError);
  });

  it('scaled keys replace unselected keys where they land', () => {
    const r = scaleKeys(snap, sel([[0, [10]]]), 0, 2);
    expect(frames(r.keys.get(0))).toEqual([0, 20, 30]);
    expect(xs(r.keys.get(0))).toEqual([0, 10, 30]);
    expect(r.replaced).toBe(1);
  });
});

describe('deleteKeys', () => {
  it('removes the selected keys', () => {
    const r = deleteKeys(snap, sel([[0, [10, 30]]]));
    expect(frames(r.keys.get(0))).toEqual([0, 20]);
    expect(r.kept).toEqual([]);
  });

  it('an object asked to lose every key keeps its first and is named', () => {
    const r = deleteKeys(snap, sel([[0, [10]], [1, [0, 12]]]));
    expect(frames(r.keys.get(0))).toEqual([0, 20, 30]);
    expect(frames(r.keys.get(1))).toEqual([0]);
    expect(r.kept).toEqual([1]);
  });
});

describe('pasteKeys', () => {
  it('pastes at the frame, replacing keys there, and selects the pasted keys', () => {
    const clip = new Map([[1, [k(0, 100), k(8, 108, 'ease-in')]]]);
    const r = pasteKeys(snap, clip, 4);
    expect(frames(r.keys.get(1))).toEqual([0, 4, 12]);
    expect(xs(r.keys.get(1))).toEqual([0, 100, 108]);
    expect(r.keys.get(1)![2].ease).toBe('ease-in');
    expect(r.replaced).toBe(1);
    expect([...r.selection.get(1)!].sort((a, b) => a - b)).toEqual([4, 12]);
  });
});

describe('keyChanges and keyEdit', () => {
  it('turns a result into one undoable edit over real timelines', () => {
    const t0 = new Timeline(snap.get(0)!);
    const t1 = new Timeline(snap.get(1)!);
    const engine = new Engine([
      { name: 'A', parent: -1, timeline: t0, mode: null },
      { name: 'B', parent: -1, timeline: t1, mode: null },
    ], { start: 0, end: 40, fps: 24, mode: 'polar-slerp' });
    const s = { scene: {} as never, engine };
    const r = moveKeys(snap, sel([[0, [10, 20]], [1, [12]]]), 10);
    const changes = keyChanges(snap, r.keys);
    expect(changes).toHaveLength(2);
    const before = t0.version;
    const edit = keyEdit(s, 'move', null, changes)!;
    expect(t0.version).toBe(before + 1); // one bulk write
    expect(t0.frames()).toEqual([0, 20, 30]);
    expect(t1.frames()).toEqual([0, 22]);
    expect(t1.easeAt(22)).toBe('hold');
    applyEdit(s, edit, 'undo');
    expect(t0.frames()).toEqual([0, 10, 20, 30]);
    expect(Array.from(t0.matrixAt(30)!)).toEqual(m(30));
    expect(t1.frames()).toEqual([0, 12]);
    expect(t1.easeAt(12)).toBe('hold');
    applyEdit(s, edit, 'redo');
    expect(t0.frames()).toEqual([0, 20, 30]);
    expect(Array.from(t0.matrixAt(30)!)).toEqual(m(20));
  });

  it('a key moved to a later frame of a one-key object: the removal waits for the set', () => {
    const t = new Timeline([k(0)]);
    const engine = new Engine([{ name: 'A', parent: -1, timeline: t, mode: null }], { start: 0, end: 40, fps: 24, mode: 'polar-slerp' });
    const one: KeySnapshot = new Map([[0, [k(0)]]]);
    const edit = keyEdit({ scene: {} as never, engine }, 'move', null, keyChanges(one, moveKeys(one, sel([[0, [0]]]), 15).keys))!;
    expect(t.frames()).toEqual([15]);
    applyEdit({ scene: {} as never, engine }, edit, 'undo');
    expect(t.frames()).toEqual([0]);
  });

  it('no change gives no edit', () => {
    expect(keyChanges(snap, moveKeys(snap, sel([[0, [10]]]), 0).keys)).toEqual([]);
  });
});
