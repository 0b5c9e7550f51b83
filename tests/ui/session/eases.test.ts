// Setting eases as an edit (src/ui/session/eases.ts): a preset or a curve on
// one key or a selection of keys of several objects, one undoable edit,
// matrices untouched, nothing for keys that already have the ease or do not
// exist, and the saved file carries the eases (version 2) until undone.
import { describe, expect, it } from 'vitest';
import { parseScene, serializeScene } from '../../../src/scene';
import { easeKeys, easeName, targetKeys } from '../../../src/ui/session/eases';
import { SessionStore } from '../../../src/ui/session/store';
import { Engine, Timeline, type Ease } from '../../../src/anim';
import { applyEdit } from '../../../src/ui/session/edits';

const T = (x: number) => [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, 0, 0, 1];

function store(): SessionStore {
  const text = JSON.stringify({
    format: 'inbetween-scene', version: 1, name: 'Bounce',
    timeline: { fps: 24, start: 0, end: 20, interpolation: 'polar-slerp' },
    objects: [
      { name: 'Ball', parent: null, mesh: 'Sphere', matrix: T(0), keyframes: [{ frame: 0, matrix: T(4) }, { frame: 10, matrix: T(0) }, { frame: 20, matrix: T(4) }] },
      { name: 'Box', parent: null, mesh: 'Cube', matrix: T(1), keyframes: [{ frame: 0, matrix: T(1) }, { frame: 20, matrix: T(2) }] },
    ],
  });
  const r = parseScene(text, 'bounce.json');
  if (!r.ok) throw new Error(JSON.stringify(r.errors));
  const st = new SessionStore();
  st.install(r.scene, 'bounce.json');
  return st;
}

const eases = (st: SessionStore, i: number) => st.session!.engine.timelineOf(i).keys().map((k) => k.ease);

describe('easeKeys', () => {
  it('ease-in on the fall, ease-out on the rise: two edits, each undone in turn', () => {
    const st = store();
    const s = st.session!;
    st.commit(easeKeys(s, targetKeys(0, [0]), 'ease-in'));
    st.commit(easeKeys(s, targetKeys(0, [10]), 'ease-out'));
    expect(eases(st, 0)).toEqual(['ease-in', 'ease-out', 'linear']);
    expect(st.history.undoLabel).toContain('ease ease-out on Ball at 10');
    const saved = JSON.parse(serializeScene(s.scene));
    expect(saved.version).toBe(2);
    expect(saved.objects[0].keyframes.map((k: { ease?: unknown }) => k.ease)).toEqual(['ease-in', 'ease-out', undefined]);
    st.undo();
    expect(eases(st, 0)).toEqual(['ease-in', 'linear', 'linear']);
    st.undo();
    expect(eases(st, 0)).toEqual(['linear', 'linear', 'linear']);
    expect(JSON.parse(serializeScene(s.scene)).version).toBe(1);
    st.redo();
    expect(eases(st, 0)).toEqual(['ease-in', 'linear', 'linear']);
  });

  it('a selection over two objects is one edit; matrices stay; keys that do not exist are skipped', () => {
    const st = store();
    const s = st.session!;
    const before = [0, 1].map((i) => s.engine.timelineOf(i).keys().map((k) => Array.from(k.matrix)));
    const edit = easeKeys(s, new Map([[0, new Set([0, 10, 5])], [1, new Set([0])], [7, new Set([0])]]), [0.3, -0.4, 0.6, 1.5]);
    expect(edit).not.toBeNull();
    expect(edit!.label).toBe('ease cubic-bezier(0.3, -0.4, 0.6, 1.5) on 3 keys');
    expect(edit!.changes.map((c) => (c.kind === 'keys' ? [c.object, c.slots.map((sl) => sl.frame)] : null))).toEqual([[0, [0, 10]], [1, [0]]]);
    st.commit(edit);
    expect(eases(st, 0)).toEqual([[0.3, -0.4, 0.6, 1.5], [0.3, -0.4, 0.6, 1.5], 'linear']);
    expect(eases(st, 1)).toEqual([[0.3, -0.4, 0.6, 1.5], 'linear']);
    expect([0, 1].map((i) => s.engine.timelineOf(i).keys().map((k) => Array.from(k.matrix)))).toEqual(before);
    st.undo();
    expect(eases(st, 0)).toEqual(['linear', 'linear', 'linear']);
    expect(eases(st, 1)).toEqual(['linear', 'linear']);
  });

  it('null when every key already has the ease, or no key is there', () => {
    const st = store();
    const s = st.session!;
    expect(easeKeys(s, targetKeys(0, [0, 10]), 'linear')).toBeNull();
    expect(easeKeys(s, targetKeys(0, [3]), 'ease')).toBeNull();
    st.commit(easeKeys(s, targetKeys(0, [0]), 'hold'));
    expect(easeKeys(s, targetKeys(0, [0]), 'hold')).toBeNull();
    expect(st.history.canUndo).toBe(true);
  });

  it('a bad curve throws before anything changes', () => {
    const st = store();
    const s = st.session!;
    expect(() => easeKeys(s, targetKeys(0, [0]), [1.5, 0, 0.5, 1])).toThrow(/x1 \(element 0\) must be between 0 and 1/);
    expect(eases(st, 0)).toEqual(['linear', 'linear', 'linear']);
  });

  it('the edit changes how the key evaluates: ease-in at the middle of the fall', () => {
    const st = store();
    const s = st.session!;
    st.commit(easeKeys(s, targetKeys(0, [0]), 'ease-in'));
    const m = s.engine.timelineOf(0).evaluate(new Float64Array(16), 5, 'polar-slerp');
    // x from 4 to 0: 4 - 4 x ease-in(0.5) = 4 - 4 x 0.31535681257253945
    expect(m[12]).toBeCloseTo(4 - 4 * 0.31535681257253945, 9);
  });

  it('names eases: presets by name, curves rounded', () => {
    expect(easeName('ease-in-out')).toBe('ease-in-out');
    expect(easeName([1 / 3, 0, 2 / 3, 1])).toBe('cubic-bezier(0.333, 0, 0.667, 1)');
  });
});

// ported from the dope sheet's former twin (session/keyops.ts easeKeys): the dope sheet's
// selection over two objects, on a bare engine session, undone back to each key's own ease
describe('easeKeys on a dope-sheet selection', () => {
  const m = (x: number) => [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, 0, 0, 1];
  const keys = (list: [number, Ease][]) => new Timeline(list.map(([frame, ease]) => ({ frame, matrix: m(frame), ease })));

  it('gives the selected keys the preset and leaves the others, as one undoable edit', () => {
    const engine = new Engine([
      { name: 'o0', parent: -1, timeline: keys([[0, 'linear'], [10, 'linear'], [20, 'linear'], [30, 'linear']]), mode: null },
      { name: 'o1', parent: -1, timeline: keys([[0, 'linear'], [12, 'hold']]), mode: null },
    ], { start: 0, end: 40, fps: 24, mode: 'polar-slerp' });
    const s = { scene: null as never, engine };
    const edit = easeKeys(s, new Map([[0, new Set([10, 30])], [1, new Set([12])]]), 'ease-out')!;
    expect(edit.changes.map((c) => (c.kind === 'keys' ? c.slots.map((slot) => slot.frame) : []))).toEqual([[10, 30], [12]]);
    expect(engine.timelineOf(0).keys().map((k) => k.ease)).toEqual(['linear', 'ease-out', 'linear', 'ease-out']);
    expect(engine.timelineOf(1).keys().map((k) => k.ease)).toEqual(['linear', 'ease-out']);
    expect(engine.timelineOf(0).frames()).toEqual([0, 10, 20, 30]);
    expect(Array.from(engine.timelineOf(0).matrixAt(10)!)).toEqual(m(10));
    applyEdit(s, edit, 'undo');
    expect(engine.timelineOf(0).easeAt(10)).toBe('linear');
    expect(engine.timelineOf(1).easeAt(12)).toBe('hold');
    expect(easeKeys(s, new Map([[1, new Set([12])]]), 'hold')).toBeNull(); // already so: no edit
  });
});
