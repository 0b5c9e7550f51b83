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
import type { ActionHost, ViewControl } from './ui/actions/host';
import { FileFeatures } from './ui/files/filefeatures';
import { DropZone } from './ui/files/files';
import type { EarlyOpen } from './ui/files/early';
import { DEFAULT_SCENE, listExamples } from './ui/files/loader';
import type { SceneFiles } from './ui/files/open';
import { FlyKeys } from './ui/input/fly';
import { attachKeyboard } from './ui/input/keyboard';
import type { Action } from './ui/input/keys';
import { DopeSheetDock } from './ui/panels/dopesheet/dock';
import { HelpOverlay } from './ui/panels/help';
import { Inspector } from './ui/panels/inspector/inspector';
import { Layout } from './ui/panels/layout';
import { ErrorArea, StatusLine } from './ui/panels/messages';
import { Outliner } from './ui/panels/outliner';
import { PanelSync } from './ui/panels/sync';
import { TimelineStrip } from './ui/panels/timeline/timeline';
import { Toolbar } from './ui/panels/toolbar';
import { AutosaveView } from './ui/panels/autosave';
import { poseObject, setObjectMode, setSceneMode } from './ui/session/edits';
import { Transport } from './ui/session/playback';
import { SessionStore, type SceneChange } from './ui/session/store';
import { WorkKeeper } from './ui/storage/keeper';
import { CameraRig } from './ui/viewport/camerarig';
import { DrawList, type OverlayProvider } from './ui/viewport/drawlist';
import { markDrawn } from './ui/viewport/drawnstate';
import { MovedItemsTracker } from './ui/viewport/moveditems';
import { fillTangentsAtIdle } from './ui/session/tangentfill';
import { atIdle } from './ui/session/idle';
import { LazyExportFrames } from './ui/viewport/exportframes';
import { Framer } from './ui/viewport/framer';
import { ManipulatorTool } from './ui/viewport/manipulator';
import { buildMeshes } from './ui/viewport/meshes';
import { ViewBar } from './ui/viewport/viewbar';
import { ViewportInput } from './ui/viewport/viewport';
import { Viz } from './ui/viz/viz';
import { GraphDock } from './ui/panels/graph/dock';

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
  /** Frames and playback by the scene's loop mode, speed and play range. */
  readonly transport = new Transport(this.store);
  readonly view: ViewControl = { grid: true, frame: (target) => this.framer.frameView(target) };
  /** Scene files, glTF / XML interchange, notes, pictures and video (src/ui/files). */
  readonly fileFeatures: FileFeatures;
  /** Issue 9's dope sheet (its panel loads on first use) and the play range, loop and speed. */
  readonly dopesheet: DopeSheetDock;
  /** Extra drawing (ghosts, motion paths) contributed to each redrawn frame. */
  readonly overlays: OverlayProvider[] = [];
  /** Issue 5's views: ghosts, motion path, compare view, speed plot (src/ui/viz). */
  readonly viz: Viz;
  /** Issue 10's graph editor (src/ui/panels/graph, loaded on first toggle). */
  readonly graph: GraphDock;
  private readonly renderer: Renderer;
  private readonly draw = new DrawList();
  private readonly fly = new FlyKeys();
  private readonly keyState = createKeyState();
  private readonly autosaveView = new AutosaveView(() => this.save());
  private readonly panels: PanelSync;
  private keeper: WorkKeeper | null = null;
  private dirty = true;
  private stamp = 0;
  /** The engine's updates that moved a node (whoever ran them) and which items they moved: the live pane's itemsVersion and movedItems, so a redraw that moved nothing (a selection, a key set in place) keeps the renderer's pack and one that moved an object (a pose, an undo) re-packs that object's items alone. */
  private readonly moved = new MovedItemsTracker();
  private shownFrame = Number.NaN;
  private rigVersion = -1;
  private lastTime = 0;
  private width = 0;
  private height = 0;
  private readonly tickFn = (now: number) => this.tick(now);
  private readonly keySink = (code: string, down: boolean) => void setKey(this.keyState, code, down);
  private flying = false;
  private readonly framer: Framer;

  /** Builds the studio into `root`; `canvas`: the viewport canvas when the page made it (and its context) already. */
  constructor(root: HTMLElement, canvas?: HTMLCanvasElement) {
    const act = (a: Action) => runAction(this, a);
    const store = this.store;
    const editSelected = <T>(f: (i: number, v: T) => ReturnType<typeof setObjectMode>) => (v: T) => {
      if (store.session && store.selected >= 0) store.commit(f(store.selected, v));
    };
    const messages = { error: (l: string | readonly string[]) => this.errors.show(l), status: (m: string, ms?: number) => this.status.show(m, ms) };
    this.toolbar = new Toolbar({
      onAction: act,
      onFiles: (f) => void this.openFiles(f),
      onExample: (url) => void this.files.openUrl(url),
      onMode: (m) => store.commit(store.session && setSceneMode(store.session, m)),
      onFps: (fps) => this.dopesheet.changeFps(fps),
    });
    this.timeline = new TimelineStrip({ onScrub: (f) => this.goTo(f), store });
    this.outliner = new Outliner({ onSelect: (i) => store.select(i) });
    this.inspector = new Inspector({
      onMatrix: editSelected((i, m: ArrayLike<number>) => poseObject(store.session!, i, m)),
      onMode: editSelected((i, m: Mode | null) => setObjectMode(store.session!, i, m)),
      onKey: () => act('key'),
      onUnkey: () => act('unkey'),
    });
    this.viewBar = new ViewBar(act);
    const drop = new DropZone(document.body, (f) => void this.openFiles(f));
    this.dopesheet = new DopeSheetDock({ store, goTo: (f) => this.goTo(f), status: (m) => this.status.show(m, 6000), stage: () => this.layout.stage });
    this.toolbar.viewSlot.append(this.dopesheet.toggleButton);
    this.layout = new Layout(root, {
      toolbar: this.toolbar.element, outliner: this.outliner.element, inspector: this.inspector.element,
      viewbar: this.viewBar.element, timeline: this.timeline.element, errors: this.errors.element,
      status: this.status.element, help: this.help.element, drop: drop.element, dock: this.dopesheet.element, canvas,
    });
    this.renderer = new Renderer(this.layout.canvas, { onContextRestored: () => this.requestDraw() });
    this.fileFeatures = new FileFeatures({
      store, messages, fileSlot: this.toolbar.fileSlot, viewSlot: this.toolbar.viewSlot, stage: this.layout.stage,
      frames: new LazyExportFrames(this.renderer, this.rig.matricesFn), autosave: this.autosaveView,
      viewportSize: () => ({ width: this.layout.canvas.width, height: this.layout.canvas.height }),
    });
    attachKeyboard(this.fly, act, () => this.dopesheet.contexts());
    window.addEventListener('keydown', (e) => {
      if (e.key === 'Escape' && this.help.open) this.help.close();
    });
    new ViewportInput(this.layout.canvas, this, this.draw, this.renderer);
    this.framer = new Framer(store, this.rig, this.draw, this.layout.canvas);
    this.panels = new PanelSync(store, this);
    this.transport.playingChanged.subscribe((on) => this.toolbar.setPlaying(on));
    store.changed.subscribe((c) => this.sceneChanged(c));
    store.selection.subscribe((i) => {
      this.draw.setSelected(i);
      this.dirty = true;
    });
    this.syncTools();
    this.viz = new Viz(this);
    this.graph = new GraphDock(this);
    this.dopesheet.keySelection.subscribe(() => this.requestDraw());
  }

  /**
   * Opens the start scene (`?scene=`, else this tab's autosave, else the
   * default example) and starts the loop. `early`: the `?scene=` URL's
   * load on the parse worker, when the page entry began it before building
   * the studio (early.ts).
   */
  async start(search: string, early?: EarlyOpen): Promise<void> {
    const url = new URLSearchParams(search).get('scene');
    const ready = url && early ? this.files.prepareEarly(early) : undefined; // the worker fetches and parses while the rest starts
    // The drawing buffer gets its size now, while the scene downloads: allocating it (multisampled) made
    // the first frame after a big open wait 100-270 ms in SwiftShader. The frame loop re-measures each frame.
    this.renderer.resize();
    void listExamples().then((list) => this.toolbar.setExamples(list));
    void this.tool.load().then(() => this.requestDraw()); this.inspector.preload(); // pointer half now, inspector fields at idle
    this.keeper = await WorkKeeper.open(this.store, (st) => this.autosaveView.show(st));
    const errors: string[] = [];
    if (url) errors.push(...(await (ready ? this.files.loadEarly(url, ready) : this.files.loadUrl(url))) ?? []);
    else {
      const r = await this.keeper.restore((text, name) => this.files.parseOffPage(text, name)); // big bases parse on the worker
      if (r.kind === 'restored') this.status.show([r.message, ...r.warnings].join(' '), 6000);
      else if (r.kind === 'failed') errors.push(r.message);
      else if (r.kind === 'legacy' && (await this.files.loadText(r.text, r.source, { frame: r.frame, selection: r.selection })) === null) {
        this.keeper.dropLegacy();
        this.status.show('Restored your autosaved session; Examples… opens a fresh scene.', 6000);
      }
    }
    if (!this.store.session) errors.push(...(await this.files.loadUrl(DEFAULT_SCENE)) ?? []);
    if (errors.length > 0) this.errors.show(errors);
    requestAnimationFrame(this.tickFn);
    // After the first frame has sized the canvas: the first selection's drawing code, run at idle.
    requestAnimationFrame(() => atIdle(() => this.renderer.warm()));
  }

  /** The dope sheet's selected keys (object index -> frames), or null: what the graph editor's presets apply to. */
  selectedKeys(): ReadonlyMap<number, ReadonlySet<number>> | null {
    return this.dopesheet.selectedKeys();
  }

  /** Asks the frame loop to redraw (an overlay or a pane changed). */
  requestDraw(): void {
    this.dirty = true;
  }

  /** Sets the pane layout: one pane per entry (null: the live scene; a Mode: that interpolation). */
  setPaneModes(modes: readonly (Mode | null)[]): void {
    const was = this.draw.paneModes.length > 1;
    this.draw.layout(modes);
    this.draw.setSelected(this.store.selected);
    this.layout.setPanes(modes);
    this.dirty = true;
    this.framer.panesChanged(was);
  }

  /** Scene files (open, load, save). */
  get files(): SceneFiles {
    return this.fileFeatures.files;
  }

  // ---- frames and playback (ui/session/playback.ts) ----
  readonly goTo = (frame: number) => this.transport.goTo(frame);
  readonly step = (delta: number) => this.transport.step(delta);
  readonly playBounds = () => this.transport.bounds();
  readonly pause = () => this.transport.stop();
  readonly togglePlay = () => this.transport.toggle();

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

  /** Opens chosen or dropped files (glTF / XML through io, else a scene .json). */
  openFiles(files: readonly File[]): Promise<void> {
    return this.fileFeatures.openFiles(files);
  }

  save(): void {
    void this.fileFeatures.save();
  }

  // ---- reacting to the store ----

  private sceneChanged(change: SceneChange): void {
    if (change.kind === 'load') this.installed();
    this.stamp++;
    this.dirty = true;
    // No version bump here: an edit moves worlds only through the engine, whose update says so (onChange),
    // so a key set where the object already is (`n`) moves nothing and its redraw keeps the renderer's
    // pack; a load brings new draw items (repacked) and a new engine, whose first update moves all.
  }

  /** A new scene: everything that depends on the scene's structure. */
  private installed(): void {
    const { scene, engine } = this.store.session!;
    this.tool.cancel();
    const meshes = buildMeshes(scene);
    this.renderer.setMeshes(meshes);
    this.draw.setScene(scene, engine);
    // Whoever runs the update (the frame loop, an edit, an undo). The old engine goes with its session;
    // should anything still update it, its listener only costs a repack.
    const itemOf = this.draw.itemOf;
    engine.onChange((nodes) => this.moved.nodesMoved(nodes, itemOf));
    this.rig.setCameras(scene.cameras);
    this.framer.installed(meshes);
    fillTangentsAtIdle(scene.objects.map((o) => o.timeline)); // a worker-packed scene's catmull-rom fields, before anyone asks
    this.shownFrame = Number.NaN;
    this.syncTools();
  }

  // ---- frame loop ----

  private tick(now: number): void {
    requestAnimationFrame(this.tickFn);
    const dt = Math.min(0.1, Math.max(0, (now - this.lastTime) / 1000));
    this.lastTime = now;
    const s = this.store.session;
    if (!s) return;
    const e = s.engine;
    // Measure the canvas first (needsRedraw does), while the layout is clean: the panels below write to the DOM.
    const r = this.renderer;
    if (r.needsRedraw() || r.measuredWidth !== this.width || r.measuredHeight !== this.height) {
      this.width = r.measuredWidth;
      this.height = r.measuredHeight;
      this.dirty = true;
    }
    this.transport.advance();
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
    this.panels.live();
    if (this.dirty) this.redraw();
  }

  private frameChanged(): void {
    const e = this.store.session!.engine;
    this.shownFrame = e.frame;
    this.stamp++;
    this.dirty = true;
    this.panels.frameChanged(Math.round(e.frame));
    this.keeper?.saver?.viewChanged();
  }

  private redraw(): void {
    const s = this.store.session!;
    const sel = this.store.selected;
    const manip = sel >= 0 ? this.tool.describe(s.engine, sel) : null;
    const frame = this.draw.build(this.width, this.height, this.stamp, this.view.grid, this.rig.matricesFn, manip, this.overlays, sel, this.moved.version, this.moved.moved);
    this.renderer.render(frame);
    this.moved.drawn();
    this.dirty = false;
    markDrawn(this.layout.canvas, Math.round(s.engine.frame), this.tool.loaded);
  }
}
