// The studio's composition root: builds the widgets, the session store, the
// file code and the renderer, wires them together and runs the frame loop.
// State lives in ui/session/store.ts; what keys and buttons do lives in
// ui/actions/; this file only connects parts and draws.
// Invariants: every scene change reaches the widgets through the store's
// `changed` signal (one path for load, edit, undo and redo); the frame loop
// draws only when something changed (engine output, camera, size, pane
// layout, overlays asking for it) and allocates nothing in steady state.
// Cost per frame: engine.update() (O(changed nodes)) plus, when drawing, one
// FrameDesc build (O(panes)) and the renderer's work.
import type { Mode } from './anim';
import { Renderer, createKeyState, setKey } from './render';
import { runAction } from './ui/actions/actions';
import type { ActionHost } from './ui/actions/host';
import { DropZone } from './ui/files/files';
import { DEFAULT_SCENE, listExamples } from './ui/files/loader';
import { SceneFiles } from './ui/files/open';
import { FlyKeys } from './ui/input/fly';
import { attachKeyboard } from './ui/input/keyboard';
import type { Action } from './ui/input/keys';
import { HelpOverlay } from './ui/panels/help';
import { Inspector } from './ui/panels/inspector/inspector';
import { Layout } from './ui/panels/layout';
import { ErrorArea, StatusLine } from './ui/panels/messages';
import { Outliner } from './ui/panels/outliner';
import { TimelineStrip } from './ui/panels/timeline/timeline';
import { Toolbar } from './ui/panels/toolbar';
import { AutosaveView } from './ui/panels/autosave';
import { poseObject, setFps, setObjectMode, setSceneMode } from './ui/session/edits';
import { PlayClock, clampFrame, stepInBounds } from './ui/session/playback';
import { playBounds, readPlayback } from './ui/session/playfields';
import type { DopeSheetFeature } from './ui/panels/dopesheet/feature';
import { button, el, setPressed } from './ui/widgets/dom';
import type { BindingContext } from './ui/input/keys';
import type { DopeSheetControl } from './ui/actions/host';
import { isTypingTarget } from './ui/widgets/dom';
import { SessionStore, type SceneChange } from './ui/session/store';
import { WorkKeeper } from './ui/storage/keeper';
import { CameraRig } from './ui/viewport/camerarig';
import { DrawList, type OverlayProvider } from './ui/viewport/drawlist';
import { ManipulatorTool } from './ui/viewport/manipulator';
import { buildMeshes } from './ui/viewport/meshes';
import { ViewBar } from './ui/viewport/viewbar';
import { ViewportInput } from './ui/viewport/viewport';
import { Viz } from './ui/viz/viz';

export type { OverlayProvider, OverlayContext, StudioPane } from './ui/viewport/drawlist';

/** The studio page. */
export class Studio implements ActionHost {
  readonly store = new SessionStore();
  readonly toolbar: Toolbar;
  readonly layout: Layout;
  readonly timeline: TimelineStrip;
  readonly outliner: Outliner;
  readonly inspector: Inspector;
  readonly viewBar: ViewBar;
  readonly errors = new ErrorArea();
  readonly status = new StatusLine();
  readonly help = new HelpOverlay();
  readonly rig = new CameraRig();
  readonly tool = new ManipulatorTool();
  readonly clock = new PlayClock();
  readonly files: SceneFiles;
  readonly view = { grid: true };
  /** Extra drawing (ghosts, motion paths) contributed to each redrawn frame. */
  readonly overlays: OverlayProvider[] = [];
  /** Issue 5's views: ghosts, motion path, compare view, speed plot (src/ui/viz). */
  readonly viz: Viz;
  /** Issue 9's dope sheet (src/ui/panels/dopesheet), loaded on first use; null until then. */
  dopesheetFeature: DopeSheetFeature | null = null;
  readonly dopesheet: DopeSheetControl;
  private readonly dopesheetToggle: HTMLButtonElement;
  private readonly dock = el('div', { class: 'dock' });
  private dopesheetLoading: Promise<DopeSheetFeature> | null = null;
  private readonly renderer: Renderer;
  private readonly draw = new DrawList();
  private readonly fly = new FlyKeys();
  private readonly keyState = createKeyState();
  private readonly autosaveView: AutosaveView;
  private keeper: WorkKeeper | null = null;
  private dirty = true;
  private stamp = 0;
  private shownFrame = Number.NaN;
  private rigVersion = -1;
  private lastTime = 0;
  private width = 0;
  private height = 0;
  private readonly tickFn = (now: number) => this.tick(now);
  private readonly keySink = (code: string, down: boolean) => void setKey(this.keyState, code, down);
  private flying = false;
  private fpsOffer: HTMLElement | null = null;

  constructor(root: HTMLElement) {
    const act = (a: Action) => runAction(this, a);
    const store = this.store;
    const editSelected = <T>(f: (i: number, v: T) => ReturnType<typeof setObjectMode>) => (v: T) => {
      if (store.session && store.selected >= 0) store.commit(f(store.selected, v));
    };
    this.files = new SceneFiles(store, { error: (l) => this.errors.show(l), status: (m, ms) => this.status.show(m, ms) });
    this.toolbar = new Toolbar({
      onAction: act,
      onFile: (f) => void this.files.openFile(f),
      onExample: (url) => void this.files.openUrl(url),
      onMode: (m) => store.commit(store.session && setSceneMode(store.session, m)),
      onFps: (fps) => this.changeFps(fps),
    });
    this.timeline = new TimelineStrip({ onScrub: (f) => this.goTo(f) });
    this.outliner = new Outliner({ onSelect: (i) => store.select(i) });
    this.inspector = new Inspector({
      onMatrix: editSelected((i, m: ArrayLike<number>) => poseObject(store.session!, i, m)),
      onMode: editSelected((i, m: Mode | null) => setObjectMode(store.session!, i, m)),
      onKey: () => act('key'),
      onUnkey: () => act('unkey'),
    });
    this.viewBar = new ViewBar(act);
    this.dopesheetToggle = button('Dope sheet', 'Dope sheet: every key of every object (u)', () => this.dopesheet.toggle(), { testid: 'dopesheet-toggle' });
    setPressed(this.dopesheetToggle, false);
    this.dopesheet = this.dopesheetControl();
    const drop = new DropZone(document.body, (f) => void this.files.openFile(f));
    this.layout = new Layout(root, {
      toolbar: this.toolbar.element, outliner: this.outliner.element, inspector: this.inspector.element,
      viewbar: this.viewBar.element, timeline: this.timeline.element, errors: this.errors.element,
      status: this.status.element, help: this.help.element, drop: drop.element, dock: this.dock,
    });
    this.renderer = new Renderer(this.layout.canvas, { onContextRestored: () => this.requestDraw() });
    this.autosaveView = new AutosaveView(() => this.save());
    this.toolbar.fileSlot.append(this.autosaveView.indicator);
    this.layout.stage.append(this.autosaveView.warning);
    const inDopeSheet: ReadonlySet<BindingContext> = new Set(['dopesheet']), nowhere: ReadonlySet<BindingContext> = new Set();
    attachKeyboard(this.fly, act, () => (this.dopesheetFeature?.panel.open ? inDopeSheet : nowhere));
    this.toolbar.viewSlot.append(this.dopesheetToggle);
    this.listenClipboard();
    window.addEventListener('keydown', (e) => {
      if (e.key === 'Escape' && this.help.open) this.help.close();
    });
    new ViewportInput(this.layout.canvas, this, this.draw, this.renderer);
    store.changed.subscribe((c) => this.sceneChanged(c));
    store.selection.subscribe(() => this.selectionChanged());
    store.historyChanged.subscribe(() => this.syncHistory());
    this.syncTools();
    this.syncHistory();
    this.viz = new Viz(this);
  }

  /** Opens the start scene (`?scene=`, else this tab's autosave, else the default example) and starts the loop. */
  async start(search: string): Promise<void> {
    void listExamples().then((list) => this.toolbar.setExamples(list));
    this.keeper = await WorkKeeper.open(this.store, (st) => this.autosaveView.show(st));
    const url = new URLSearchParams(search).get('scene');
    const errors: string[] = [];
    if (url) errors.push(...(await this.files.loadUrl(url)) ?? []);
    else {
      const r = await this.keeper.restore();
      if (r.kind === 'restored') this.status.show([r.message, ...r.warnings].join(' '), 6000);
      else if (r.kind === 'failed') errors.push(r.message);
      else if (r.kind === 'legacy' && this.files.loadText(r.text, r.source, { frame: r.frame, selection: r.selection }) === null) {
        this.keeper.dropLegacy();
        this.status.show('Restored your autosaved session; Examples… opens a fresh scene.', 6000);
      }
    }
    if (!this.store.session) errors.push(...(await this.files.loadUrl(DEFAULT_SCENE)) ?? []);
    if (errors.length > 0) this.errors.show(errors);
    requestAnimationFrame(this.tickFn);
  }

  /** Asks the frame loop to redraw (an overlay or a pane changed). */
  requestDraw(): void {
    this.dirty = true;
  }

  /** Sets the pane layout: one pane per entry (null: the live scene; a Mode: that interpolation). */
  setPaneModes(modes: readonly (Mode | null)[]): void {
    this.draw.layout(modes);
    this.draw.setSelected(this.store.selected);
    this.layout.setPanes(modes);
    this.dirty = true;
  }

  /** Moves to an integer frame (clamped), re-anchoring playback. */
  goTo(frame: number): void {
    const s = this.store.session;
    if (!s) return;
    const f = clampFrame(frame, s.engine.start, s.engine.end);
    s.engine.setFrame(f);
    if (this.clock.playing) this.clock.start(readPlayback(s.scene), s.engine.fps, f);
  }

  /** Steps the frame by delta with wrap-around inside the play range. */
  step(delta: number): void {
    const s = this.store.session;
    if (s) this.goTo(stepInBounds(readPlayback(s.scene), s.engine.frame, delta));
  }

  /** The play range, else the timeline's start..end. */
  playBounds(): [number, number] {
    const s = this.store.session;
    return s ? playBounds(readPlayback(s.scene)) : [0, 0];
  }

  /** Stops playback if it runs. */
  pause(): void {
    if (this.clock.playing) this.togglePlay();
  }

  togglePlay(): void {
    const s = this.store.session;
    if (!s) return;
    if (this.clock.playing) this.clock.stop();
    else this.clock.start(readPlayback(s.scene), s.engine.fps, s.engine.frame);
    this.toolbar.setPlaying(this.clock.playing);
  }

  /** Refreshes the tool bar buttons and the manipulator after a tool change. */
  syncTools(): void {
    this.viewBar.setManipulator(this.tool.kind);
    this.viewBar.setParentSpace(this.tool.space === 'parent');
    this.viewBar.setGrid(this.view.grid);
    this.viewBar.setNav(this.rig.navMode);
    this.viewBar.setCamera(this.rig.cameraName);
    this.dirty = true;
  }

  chooseFile(): void {
    this.toolbar.chooseFile();
  }

  save(): void {
    if (this.files.save()) this.autosaveView.saved();
  }

  // ---- reacting to the store ----

  private sceneChanged(change: SceneChange): void {
    const s = this.store.session!;
    if (change.kind === 'load') this.installed();
    this.stamp++;
    this.dirty = true;
    this.refreshSelection();
    this.toolbar.setMode(s.scene.timeline.interpolation);
    this.toolbar.setFps(s.scene.timeline.fps);
    this.toolbar.setRange(s.engine.end);
    this.timeline.setRange(s.engine.start, s.engine.end);
    this.clock.retime(readPlayback(s.scene), s.engine.fps);
    if ((change.kind === 'undo' || change.kind === 'redo') && change.edit) this.dopesheetFeature?.reselect(change.edit.changes, change.kind === 'undo');
    this.dopesheetFeature?.panel.invalidate();
  }

  /** A new scene: everything that depends on the scene's structure. */
  private installed(): void {
    const { scene, engine } = this.store.session!;
    this.tool.cancel();
    this.clock.stop();
    this.toolbar.setPlaying(false);
    this.renderer.setMeshes(buildMeshes(scene));
    this.draw.setScene(scene, engine);
    this.rig.setCameras(scene.cameras);
    this.outliner.setObjects(scene.objects.map((o) => ({
      name: o.name, parent: o.parent === null ? -1 : engine.indexOf(o.parent), hint: o.mesh ?? 'group',
    })));
    const t = scene.timeline;
    this.timeline.setRange(t.start, t.end);
    this.toolbar.setRange(t.end);
    this.outliner.setTitle(scene.name);
    this.dopesheetFeature?.panel.setObjects(this.parents());
    document.title = `${scene.name} — Inbetween`;
    this.errors.clear();
    this.shownFrame = Number.NaN;
    this.syncTools();
  }

  private selectionChanged(): void {
    const i = this.store.selected;
    this.outliner.setSelected(i);
    this.draw.setSelected(i);
    this.refreshSelection();
    this.dopesheetFeature?.panel.invalidate();
    this.dirty = true;
  }

  // ---- frame loop ----

  private tick(now: number): void {
    requestAnimationFrame(this.tickFn);
    const dt = Math.min(0.1, Math.max(0, (now - this.lastTime) / 1000));
    this.lastTime = now;
    const s = this.store.session;
    if (!s) return;
    const e = s.engine;
    if (this.clock.playing) {
      const f = this.clock.frame();
      if (f !== e.frame) e.setFrame(f);
      if (!this.clock.playing) this.toolbar.setPlaying(false); // `once` reached its end
    }
    if (this.fly.active() || this.flying) {
      this.flying = this.fly.apply(now, this.keySink);
      if (this.flying) this.rig.keys(this.keyState, dt);
    }
    if (e.update().length > 0) this.dirty = true;
    if (e.frame !== this.shownFrame) this.frameChanged();
    if (this.rig.version !== this.rigVersion) {
      this.rigVersion = this.rig.version;
      this.dirty = true;
      this.viewBar.setCamera(this.rig.cameraName);
    }
    const canvas = this.layout.canvas;
    if (this.renderer.needsRedraw() || canvas.clientWidth !== this.width || canvas.clientHeight !== this.height) {
      this.width = canvas.clientWidth;
      this.height = canvas.clientHeight;
      this.dirty = true;
    }
    if (this.store.selected >= 0) this.inspector.setMatrix(e.local(this.store.selected));
    if (this.dirty) this.redraw();
  }

  private frameChanged(): void {
    const e = this.store.session!.engine;
    this.shownFrame = e.frame;
    this.stamp++;
    this.dirty = true;
    const f = Math.round(e.frame);
    this.toolbar.setFrame(f);
    this.timeline.setFrame(f);
    this.dopesheetFeature?.panel.invalidate();
    this.refreshKeyState();
    this.keeper?.saver?.viewChanged();
  }

  private redraw(): void {
    const s = this.store.session!;
    const sel = this.store.selected;
    const manip = sel >= 0 ? this.tool.describe(s.engine, sel) : null;
    const frame = this.draw.build(this.width, this.height, this.stamp, this.view.grid, this.rig.matricesFn, manip, this.overlays, sel);
    this.renderer.render(frame);
    this.dirty = false;
    document.body.dataset.ready = 'true';
  }

  /** Markers, inspector facts and key state of the selection (after a selection change or an edit). */
  private refreshSelection(): void {
    const s = this.store.session;
    const i = this.store.selected;
    this.timeline.setKeys(s && i >= 0 ? s.engine.timelineOf(i).frames() : []);
    this.timeline.setSelectedKeys(i >= 0 ? this.dopesheetFeature?.selection.get(i) : undefined);
    const o = s && i >= 0 ? s.scene.objects[i] : null;
    this.inspector.show(o && s ? {
      name: o.name, mesh: o.mesh ?? '(group)', material: o.material ?? '(default)', parent: o.parent ?? '(none)',
      mode: o.interpolation, sceneMode: s.scene.timeline.interpolation,
    } : null);
    this.refreshKeyState();
  }

  private refreshKeyState(): void {
    const s = this.store.session;
    const i = this.store.selected;
    if (!s || i < 0) return;
    const t = s.engine.timelineOf(i);
    const f = Math.round(s.engine.frame);
    this.inspector.setKeyState(f, t.has(f), t.size, s.engine.isPosed(i));
  }

  // ---- dope sheet ----

  /** Sets the fps and offers to keep every key's time in seconds instead (design.md 3.9). */
  private changeFps(fps: number): void {
    const s = this.store.session;
    if (!s) return;
    const old = s.scene.timeline.fps;
    const edit = setFps(s, fps);
    if (!edit) return;
    this.store.commit(edit);
    this.fpsOffer?.remove();
    const offer = el('div', { class: 'fps-offer', testid: 'fps-offer', attrs: { role: 'group', 'aria-label': 'Keep key times' } }, [
      el('span', { text: `${old} → ${fps} fps: the keys keep their frames.` }),
      button('Keep key times in seconds', 'Scale every key (and the range) so its time in seconds stays', () => {
        offer.remove();
        void this.loadDopeSheet().then((d) => {
          if (this.store.history.undoLabel !== edit.label || !this.store.undo()) return;
          d.keepSeconds(fps);
        });
      }, { testid: 'fps-keep-seconds' }),
      button('×', 'Keep the frames', () => offer.remove(), { attrs: { 'aria-label': 'Keep the frames' } }),
    ]);
    this.fpsOffer = offer;
    this.layout.stage.append(offer);
  }

  private dopesheetControl(): DopeSheetControl {
    const withPanel = (f: (d: DopeSheetFeature) => void) => () => {
      if (this.dopesheetFeature) f(this.dopesheetFeature);
    };
    return {
      toggle: () => void this.loadDopeSheet().then((d) => {
        d.panel.toggle();
        setPressed(this.dopesheetToggle, d.panel.open);
      }),
      selectAll: withPanel((d) => d.panel.selectAll()),
      escape: withPanel((d) => d.panel.escape()),
      deleteSelected: withPanel((d) => d.deleteSelected()),
    };
  }

  /** Loads the dope sheet's code on first use (it stays out of the first page load). */
  private loadDopeSheet(): Promise<DopeSheetFeature> {
    this.dopesheetLoading ??= import('./ui/panels/dopesheet/feature').then(({ DopeSheetFeature }) => {
      const d = new DopeSheetFeature({
        store: this.store, goTo: (f) => this.goTo(f), status: (m) => this.status.show(m, 6000),
        selectionChanged: () => this.refreshSelection(),
      });
      this.dock.replaceWith(d.panel.element);
      if (this.store.session) d.panel.setObjects(this.parents());
      this.dopesheetFeature = d;
      return d;
    });
    return this.dopesheetLoading;
  }

  private parents(): number[] {
    const { scene, engine } = this.store.session!;
    return scene.objects.map((o) => (o.parent === null ? -1 : engine.indexOf(o.parent)));
  }

  /** Ctrl+C / Ctrl+V through the document's copy and paste events (JSON in the system clipboard). */
  private listenClipboard(): void {
    const active = (e: ClipboardEvent) => !!this.dopesheetFeature?.panel.open && !!this.store.session && !isTypingTarget(e.target) && !this.help.open;
    document.addEventListener('copy', (e) => {
      if (!active(e)) return;
      const text = this.dopesheetFeature!.copy();
      if (text === null) return;
      e.clipboardData?.setData('text/plain', text);
      e.preventDefault();
    });
    document.addEventListener('paste', (e) => {
      if (!active(e)) return;
      e.preventDefault();
      this.dopesheetFeature!.paste(e.clipboardData?.getData('text/plain') ?? '');
    });
  }

  private syncHistory(): void {
    const h = this.store.history;
    this.toolbar?.setHistory(h.canUndo, h.canRedo, h.undoLabel, h.redoLabel);
  }
}
