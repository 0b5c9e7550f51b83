// The studio's session state without any DOM: the scene and its engine, where
// it came from, the selected object and the undo history, with one place to
// change each and a signal per topic so panels, the autosave and the frame
// loop hear about every change the same way.
// Invariants: every change of the scene goes through commit, undo, redo or
// install, and each emits exactly one `changed` event after it is applied;
// installing a scene clears the history and never happens for a failed load
// (callers validate first); the selection is -1 or a valid object index.
// Cost: O(1) per call plus the listeners' work.
import type { Scene } from '../../scene';
import { createEngine } from '../../scene/runtime';
import { applyEdit, type Edit, type Session } from './edits';
import { History } from './history';
import { Emitter } from './signal';

/** What changed the scene: a new scene, an edit, or a replay of one. */
export type ChangeKind = 'load' | 'edit' | 'undo' | 'redo';

/** The payload of {@link SessionStore.changed}. */
export interface SceneChange {
  readonly kind: ChangeKind;
  /** The edit applied, undone or redone (absent for a load). */
  readonly edit?: Edit;
  /** For a load: the text the scene was read from (a Blob of it for big files), when there is one (the autosave keeps it). */
  readonly text?: string | Blob;
}

/** Where an installed scene starts. */
export interface InstallOptions {
  /** The frame to show (clamped; default the timeline's start). */
  readonly frame?: number;
  /** The name of the object to select. */
  readonly selection?: string | null;
  /** The file text the scene was parsed from, or a Blob of it (handed to `changed` listeners once). */
  readonly text?: string | Blob;
}

/** The session and its change signals. */
export class SessionStore {
  readonly history: History<Edit>;
  /** After every load, edit, undo and redo. */
  readonly changed = new Emitter<SceneChange>();
  /** After the selection changed (payload: the new index, -1 for none). */
  readonly selection = new Emitter<number>();
  /** After the undo or redo stack changed. */
  readonly historyChanged = new Emitter<void>();
  private currentSession: Session | null = null;
  private currentSource = '';
  private selectedIndex = -1;

  constructor(historyLimit = 500) {
    this.history = new History<Edit>((edit, direction) => {
      if (this.currentSession) applyEdit(this.currentSession, edit, direction);
    }, historyLimit, () => this.historyChanged.emit());
  }

  /** The scene and engine, or null before the first load. */
  get session(): Session | null {
    return this.currentSession;
  }

  /** The file name or URL the scene came from. */
  get source(): string {
    return this.currentSource;
  }

  /** The selected object's index, or -1. */
  get selected(): number {
    return this.selectedIndex;
  }

  /** The selected object's name, or null. */
  get selectedName(): string | null {
    const s = this.currentSession;
    return s && this.selectedIndex >= 0 ? s.engine.nameOf(this.selectedIndex) : null;
  }

  /** Makes `scene` the session (a validated scene), with a fresh engine and history. */
  install(scene: Scene, source: string, options: InstallOptions = {}): Session {
    const engine = createEngine(scene);
    const session = { scene, engine };
    this.currentSession = session;
    this.currentSource = source;
    const t = scene.timeline;
    const frame = options.frame;
    engine.setFrame(frame !== undefined && Number.isFinite(frame) ? Math.min(t.end, Math.max(t.start, Math.round(frame))) : t.start);
    engine.update();
    this.history.clear();
    this.selectedIndex = options.selection ? engine.indexOf(options.selection) : -1;
    this.changed.emit({ kind: 'load', text: options.text });
    this.selection.emit(this.selectedIndex);
    return session;
  }

  /** Records an edit that was just applied (null: nothing changed) and announces it. */
  commit(edit: Edit | null): void {
    if (!edit) return;
    this.history.record(edit);
    this.changed.emit({ kind: 'edit', edit });
  }

  /** Reverts the latest edit; returns it, or null when there is none. */
  undo(): Edit | null {
    const edit = this.history.undo();
    if (edit) this.changed.emit({ kind: 'undo', edit });
    return edit;
  }

  /** Reapplies the latest undone edit; returns it, or null. */
  redo(): Edit | null {
    const edit = this.history.redo();
    if (edit) this.changed.emit({ kind: 'redo', edit });
    return edit;
  }

  /** Selects object i (-1 or an out-of-range index: nothing). */
  select(i: number): void {
    const s = this.currentSession;
    const next = s && i >= 0 && i < s.engine.size ? i : -1;
    this.selectedIndex = next;
    this.selection.emit(next);
  }
}
