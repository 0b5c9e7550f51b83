// Undo / redo of edits as a pair of stacks of reversible commands. The caller
// applies an edit, then records it; undo() and redo() replay it.
// Invariants: recording a new edit clears the redo stack; at most `limit`
// edits are kept (the oldest fall off); an edit's undo/redo never records.
// Cost: O(1) per operation.

/** A reversible edit: `redo` reapplies it after `undo` reverted it. */
export interface Edit {
  readonly label: string;
  undo(): void;
  redo(): void;
}

/** The undo and redo stacks. */
export class History {
  private readonly done: Edit[] = [];
  private readonly undone: Edit[] = [];
  private replaying = false;

  /** @param limit how many edits undo can reach back. @param onChange called after every change. */
  constructor(
    private readonly limit = 500,
    private readonly onChange: () => void = () => {},
  ) {}

  /** Records an edit that was just applied. Ignored while an undo/redo replays. */
  record(edit: Edit): void {
    if (this.replaying) return;
    this.done.push(edit);
    if (this.done.length > this.limit) this.done.shift();
    this.undone.length = 0;
    this.onChange();
  }

  /** Reverts the latest edit; returns it, or null when there is none. */
  undo(): Edit | null {
    const edit = this.done.pop();
    if (!edit) return null;
    this.replay(() => edit.undo());
    this.undone.push(edit);
    this.onChange();
    return edit;
  }

  /** Reapplies the latest undone edit; returns it, or null. */
  redo(): Edit | null {
    const edit = this.undone.pop();
    if (!edit) return null;
    this.replay(() => edit.redo());
    this.done.push(edit);
    this.onChange();
    return edit;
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
