// Keeps the panels (toolbar, outliner, timeline strip, inspector, dope sheet
// dock) in step with the session store: a new scene fills them, an edit or
// undo refreshes what shows the scene, a selection change refreshes the
// selection's rows, markers and fields, the dope sheet's selected keys show
// on the timeline strip's markers, and the frame loop reports frame changes here.
// Invariants: panels hear the store only through this module, so every path
// (load, edit, undo, redo, restore) refreshes them the same way.
// Cost: O(objects) for a new scene; O(keys of the selected object) per edit,
// selection or frame change.
import type { SessionStore } from '../session/store';
import type { Inspector } from './inspector/inspector';
import type { DopeSheetDock } from './dopesheet/dock';
import type { ErrorArea } from './messages';
import type { Outliner } from './outliner';
import type { TimelineStrip } from './timeline/timeline';
import type { Toolbar } from './toolbar';

/** The panels kept in step. */
export interface SyncedPanels {
  readonly toolbar: Toolbar;
  readonly outliner: Outliner;
  readonly timeline: TimelineStrip;
  readonly inspector: Inspector;
  readonly errors: ErrorArea;
  readonly dopesheet: DopeSheetDock;
}

/** Subscribes the panels to a store. */
export class PanelSync {
  constructor(private readonly store: SessionStore, private readonly p: SyncedPanels) {
    store.changed.subscribe((c) => {
      if (c.kind === 'load') this.installed();
      const t = store.session!.scene.timeline;
      p.toolbar.setMode(t.interpolation);
      p.toolbar.setFps(t.fps);
      p.toolbar.setRange(t.end);
      p.timeline.setRange(t.start, t.end);
      this.refreshSelection();
    });
    p.dopesheet.keySelection.subscribe(() => this.markSelectedKeys());
    store.selection.subscribe((i) => {
      p.outliner.setSelected(i);
      this.refreshSelection();
      this.live(); // the fields now, so the selection costs one layout, not one here and one in the next frame
    });
    store.historyChanged.subscribe(() => this.syncHistory());
    this.syncHistory();
  }

  /** The shown frame changed (playback, stepping, scrubbing). */
  frameChanged(frame: number): void {
    this.p.toolbar.setFrame(frame);
    this.p.timeline.setFrame(frame);
    this.p.dopesheet.frameChanged();
    this.refreshKeyState();
  }

  /** Once per drawn frame: the inspector follows the selection's live matrix. */
  live(): void {
    const s = this.store.session;
    if (s && this.store.selected >= 0) this.p.inspector.setMatrix(s.engine.local(this.store.selected));
  }

  private installed(): void {
    const { scene, engine } = this.store.session!;
    this.p.outliner.setObjects(scene.objects.map((o) => ({
      name: o.name, parent: o.parent === null ? -1 : engine.indexOf(o.parent), hint: o.mesh ?? 'group',
    })));
    this.p.outliner.setTitle(scene.name);
    document.title = `${scene.name} — Inbetween`;
    this.p.errors.clear();
  }

  /** Markers, inspector facts and key state of the selection. */
  private refreshSelection(): void {
    const s = this.store.session;
    const i = this.store.selected;
    this.p.timeline.setKeys(s && i >= 0 ? s.engine.timelineOf(i).frames() : []);
    this.markSelectedKeys();
    const o = s && i >= 0 ? s.scene.objects[i] : null;
    this.p.inspector.show(o && s ? {
      name: o.name, mesh: o.mesh ?? '(group)', material: o.material ?? '(default)', parent: o.parent ?? '(none)',
      mode: o.interpolation, sceneMode: s.scene.timeline.interpolation,
    } : null);
    this.refreshKeyState();
  }

  /** The timeline strip marks the selected object's keys that are selected in the dope sheet. */
  private markSelectedKeys(): void {
    const i = this.store.selected;
    this.p.timeline.setSelectedKeys(i >= 0 ? this.p.dopesheet.selectedKeys()?.get(i) : undefined);
  }

  private refreshKeyState(): void {
    const s = this.store.session;
    const i = this.store.selected;
    if (!s || i < 0) return;
    const t = s.engine.timelineOf(i);
    const f = Math.round(s.engine.frame);
    this.p.inspector.setKeyState(f, t.has(f), t.size, s.engine.isPosed(i));
  }

  private syncHistory(): void {
    const h = this.store.history;
    this.p.toolbar.setHistory(h.canUndo, h.canRedo, h.undoLabel, h.redoLabel);
  }
}
