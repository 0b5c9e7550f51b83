import { describe, expect, it } from 'vitest';
import { History } from '../../../src/ui/session/history';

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
    const h = new History();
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
    const h = new History();
    state.value = 1; h.record(edit(0, 1));
    h.undo();
    expect(h.canRedo).toBe(true);
    state.value = 5; h.record(edit(0, 5));
    expect(h.canRedo).toBe(false);
    expect(h.undoLabel).toBe('set 5');
  });

  it('ignores records made while replaying and keeps at most limit edits', () => {
    const h = new History(2);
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
    const h = new History(10, () => changes++);
    h.record({ label: 'a', undo() {}, redo() {} });
    h.undo();
    h.redo();
    h.clear();
    expect(changes).toBe(4);
  });
});
