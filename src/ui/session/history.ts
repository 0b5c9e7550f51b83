// Undo / redo of edits as a pair of stacks. The caller applies an edit, then
// records it; undo() and redo() replay it through the `replay` function given
// at construction (edits are data: see edits.ts).
// Invariants: recording a new edit clears the redo stack; at most `limit`
// edits are kept (the oldest fall off); a replay never records.
// Cost: O(1) per operation (the oldest falling off is O(limit), rarely).

/** What the history keeps: anything with a label. */
export interface Labelled {
  readonly label: string;
}

/** The undo and redo stacks of edits E. */
export class History<E extends Labelled = Labelled> {
  private readonly done: E[] = [];
  private readonly undone: E[] = [];
  private replaying = false;

  /**
   * @param replay applies an edit backwards ('undo') or forwards ('redo')
   * @param limit how many edits undo can reach back
   * @param onChange called after every change
   */
  constructor(
    private readonly replayEdit: (edit: E, direction: 'undo' | 'redo') => void,
    private readonly limit = 500,
    private readonly onChange: () => void = () => {},
  ) {}

  /** Records an edit that was just applied. Ignored while an undo/redo replays. */
  record(edit: E): void {
    if (this.replaying) return;
    this.done.push(edit);
    if (this.done.length > this.limit) this.done.shift();
    this.undone.length = 0;
    this.onChange();
  }

  /** Reverts the latest edit; returns it, or null when there is none. */
  undo(): E | null {
    const edit = this.done.pop();
    if (!edit) return null;
    this.replay(() => this.replayEdit(edit, 'undo'));
    this.undone.push(edit);
    this.onChange();
    return edit;
  }

  /** Reapplies the latest undone edit; returns it, or null. */
  redo(): E | null {
    const edit = this.undone.pop();
    if (!edit) return null;
    this.replay(() => this.replayEdit(edit, 'redo'));
    this.done.push(edit);
    this.onChange();
    return edit;
  }

  /** The stacks, oldest first: `done` undo reverts from its end, `undone` redo reapplies from its end. */
  entries(): { readonly done: readonly E[]; readonly undone: readonly E[] } {
    return { done: this.done, undone: this.undone };
  }

  /** Replaces both stacks (an autosave being restored); nothing is replayed. */
  restore(done: readonly E[], undone: readonly E[]): void {
    this.done.splice(0, this.done.length, ...done.slice(-this.limit));
    this.undone.splice(0, this.undone.length, ...undone);
    this.onChange();
  }

  /** Forgets everything (a new scene was loaded). */
  clear(): void {
    this.done.length = 0;
    this.undone.length = 0;
    this.onChange();
  }

  get canUndo(): boolean {
    return this.done.length > 0;
  }

  get canRedo(): boolean {
    return this.undone.length > 0;
  }

  /** Label of the edit undo would revert, for tooltips. */
  get undoLabel(): string | null {
    return this.done.at(-1)?.label ?? null;
  }

  /** Label of the edit redo would reapply. */
  get redoLabel(): string | null {
    return this.undone.at(-1)?.label ?? null;
  }

  private replay(step: () => void): void {
    this.replaying = true;
    try {
      step();
    } finally {
      this.replaying = false;
    }
  }
}
