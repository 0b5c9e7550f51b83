import { describe, expect, it } from 'vitest';
import { History } from '../../../src/ui/session/history';

/** Test edits carry their own undo and redo. */
interface Step { label: string; undo(): void; redo(): void }
const make = (limit?: number, onChange?: () => void) =>
  new History<Step>((e, direction) => (direction === 'undo' ? e.undo() : e.redo()), limit, onChange);

function counter() {
  const state = { value: 0 };
  const edit = (from: number, to: number) => ({
    label: `set ${to}`,
    undo: () => { state.value = from; },
    redo: () => { state.value = to; },
  });
  return { state, edit };
}

describe('History', () => {
  it('undoes and redoes in order', () => {
    const { state, edit } = counter();
    const h = make();
    state.value = 1; h.record(edit(0, 1));
    state.value = 2; h.record(edit(1, 2));
    expect(h.undo()?.label).toBe('set 2');
    expect(state.value).toBe(1);
    expect(h.undo()?.label).toBe('set 1');
    expect(state.value).toBe(0);
    expect(h.undo()).toBeNull();
    expect(h.redo()?.label).toBe('set 1');
    expect(h.redo()?.label).toBe('set 2');
    expect(state.value).toBe(2);
    expect(h.redo()).toBeNull();
  });

  it('a new edit clears the redo stack', () => {
    const { state, edit } = counter();
    const h = make();
    state.value = 1; h.record(edit(0, 1));
    h.undo();
    expect(h.canRedo).toBe(true);
    state.value = 5; h.record(edit(0, 5));
    expect(h.canRedo).toBe(false);
    expect(h.undoLabel).toBe('set 5');
  });

  it('ignores records made while replaying and keeps at most limit edits', () => {
    const h = make(2);
    const noisy = { label: 'noisy', undo: () => h.record({ label: 'inner', undo() {}, redo() {} }), redo() {} };
    h.record(noisy);
    h.undo();
    expect(h.canUndo).toBe(false);
    for (let i = 0; i < 5; i++) h.record({ label: String(i), undo() {}, redo() {} });
    expect(h.undo()?.label).toBe('4');
    expect(h.undo()?.label).toBe('3');
    expect(h.undo()).toBeNull();
  });

  it('reports changes', () => {
    let changes = 0;
    const h = make(10, () => changes++);
    h.record({ label: 'a', undo() {}, redo() {} });
    h.undo();
    h.redo();
    h.clear();
    expect(changes).toBe(4);
  });
});

describe('History entries', () => {
  it('lists both stacks oldest first and restores them without replaying', () => {
    let replays = 0;
    const h = new History<{ label: string }>(() => { replays++; });
    for (const label of ['a', 'b', 'c']) h.record({ label });
    h.undo();
    expect(replays).toBe(1);
    const { done, undone } = h.entries();
    expect(done.map((e) => e.label)).toEqual(['a', 'b']);
    expect(undone.map((e) => e.label)).toEqual(['c']);
    const other = new History<{ label: string }>(() => { replays++; }, 2);
    other.restore([{ label: 'x' }, ...done], undone);
    expect(replays).toBe(1);
    expect(other.entries().done.map((e) => e.label)).toEqual(['a', 'b']); // the limit keeps the newest
    expect(other.redoLabel).toBe('c');
    expect(other.redo()?.label).toBe('c');
    expect(replays).toBe(2);
  });
});
