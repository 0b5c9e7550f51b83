// The studio's composition root: owns the session (scene + engine), the
// selection, the undo history and the view state, wires the widgets (ui),
// the engine (anim, scene) and the renderer (render), and runs the frame loop.
// Invariants: every edit of the scene goes through `commit`, so it is undoable
// and autosaved; a failed load never touches the current session; the frame
// loop draws only when something changed (engine output, camera, size, pane
// layout, overlays asking for it) and allocates nothing in steady state.
// Cost per frame: engine.update() (O(changed nodes)) plus, when drawing, one
// FrameDesc build (O(panes)) and the renderer's work.
import type { Mode } from './anim';
import { createEngine, formatErrors, parseScene, serializeScene, type Scene } from './scene';
import { Renderer, createKeyState, setKey } from './render';
import { buildMeshes } from './ui/meshes';
import { Autosaver, clearAutosave, readAutosave, type StorageLike } from './ui/autosave';
import { CameraRig } from './ui/camerarig';
import { DrawList, type OverlayProvider } from './ui/drawlist';
import { poseObject, setFps, setObjectMode, setSceneMode, type Session } from './ui/edits';
import { DropZone, downloadText } from './ui/files';
import { FlyKeys } from './ui/fly';
import { sceneFileName } from './ui/format';
import { HelpOverlay } from './ui/help';
import { History, type Edit } from './ui/history';
import { Inspector } from './ui/inspector';
import { attachKeyboard } from './ui/keyboard';
import type { Action } from './ui/keys';
import { Layout } from './ui/layout';
import { baseName, DEFAULT_SCENE, fetchText, listExamples } from './ui/loader';
import { ManipulatorTool } from './ui/manipulator';
import { ErrorArea, StatusLine } from './ui/messages';
import { Outliner } from './ui/outliner';
import { PlayClock, clampFrame, wrapFrame } from './ui/playback';
import { TimelineStrip } from './ui/timeline';
import { Toolbar } from './ui/toolbar';
import { ViewBar } from './ui/viewbar';
import { StudioActions } from './ui/actions';
import { ViewportInput } from './ui/viewport';
import { Viz } from './ui/viz';

export type { OverlayProvider, OverlayContext, StudioPane } from './ui/drawlist';

/** Options for loading scene text into the studio. */
interface LoadOptions {
  frame?: number;
  selection?: string | null;
}

/** The studio page. */
export class Studio {
  readonly toolbar: Toolbar;
  readonly layout: Layout;
  readonly timeline: TimelineStrip;
  readonly outliner: Outliner;
  readonly inspector: Inspector;
  readonly viewBar: ViewBar;
  readonly errors = new ErrorArea();
  readonly status = new StatusLine();
  readonly help = new HelpOverlay();
  readonly history: History;
  readonly rig = new CameraRig();
  readonly tool = new ManipulatorTool();
  readonly clock = new PlayClock();
  /** Extra drawing (ghosts, motion paths) contributed to each redrawn frame. */
  readonly overlays: OverlayProvider[] = [];
  /** Issue 5's views: ghosts, motion path, compare view, speed plot (src/ui/viz.ts). */
  readonly viz: Viz;
  private readonly renderer: Renderer;
  private readonly draw = new DrawList();
  private readonly fly = new FlyKeys();
  private readonly keyState = createKeyState();
  private readonly autosaver: Autosaver;
  private readonly actions: StudioActions;
  private readonly listeners: (() => void)[] = [];
  private session: Session | null = null;
  private source = '';
  private text: string | null = null;
  private selectedIndex = -1;
  private gridOn = true;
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

  constructor(root: HTMLElement, private readonly storage: StorageLike | null) {
    this.history = new History(500, () => this.syncHistory());
    this.actions = new StudioActions(this);
    const act = (a: Action) => this.actions.run(a);
    this.toolbar = new Toolbar({
      onAction: act,
      onFile: (f) => void this.openFile(f),
      onExample: (url) => void this.openUrl(url),
      onMode: (m) => this.commit(this.session && setSceneMode(this.session, m)),
      onFps: (fps) => this.commit(this.session && setFps(this.session, fps)),
    });
    this.timeline = new TimelineStrip({ onScrub: (f) => this.goTo(f) });
    this.outliner = new Outliner({ onSelect: (i) => this.select(i) });
    this.inspector = new Inspector({
      onMatrix: (m) => this.commit(this.session && this.selectedIndex >= 0 ? poseObject(this.session, this.selectedIndex, m) : null),
      onMode: (m) => this.commit(this.session && this.selectedIndex >= 0 ? setObjectMode(this.session, this.selectedIndex, m) : null),
      onKey: () => act('key'),
      onUnkey: () => act('unkey'),
    });
    this.viewBar = new ViewBar(act);
    const drop = new DropZone(document.body, (f) => void this.openFile(f));
    this.layout = new Layout(root, {
      toolbar: this.toolbar.element, outliner: this.outliner.element, inspector: this.inspector.element,
      viewbar: this.viewBar.element, timeline: this.timeline.element, errors: this.errors.element,
      status: this.status.element, help: this.help.element, drop: drop.element,
    });
    this.renderer = new Renderer(this.layout.canvas, { onContextRestored: () => this.requestDraw() });
    this.autosaver = new Autosaver(storage, () => this.snapshot(), (m) => this.status.show(m));
    attachKeyboard(this.fly, act);
    window.addEventListener('keydown', (e) => {
      if (e.key === 'Escape' && this.help.open) this.help.close();
    });
    window.addEventListener('pagehide', () => this.autosaver.flush());
    new ViewportInput(this.layout.canvas, this, this.draw, this.renderer);
    this.syncTools();
    this.syncHistory();
    this.viz = new Viz(this);
  }

  /** Opens the start scene (`?scene=`, else the autosave, else the default example) and starts the loop. */
  async start(search: string): Promise<void> {
    void listExamples().then((list) => this.toolbar.setExamples(list));
    const url = new URLSearchParams(search).get('scene');
    const saved = url ? null : readAutosave(this.storage);
    let error: string[] | null = null;
    if (url) error = await this.loadUrl(url);
    else if (saved && this.loadText(saved.scene, saved.source, { frame: saved.frame, selection: saved.selection }) === null) {
      this.status.show(`Restored your autosaved session (${baseName(saved.source)}); Examples… opens a fresh scene.`, 6000);
    }
    if (!this.session) {
      if (saved) clearAutosave(this.storage);
      const fallback = await this.loadUrl(DEFAULT_SCENE);
      error ??= fallback;
    }
    if (error) this.errors.show(error);
    requestAnimationFrame(this.tickFn);
  }

  // ---- state the actions and plug-ins read ----

  get scene(): Scene | null {
    return this.session?.scene ?? null;
  }

  get current(): Session | null {
    return this.session;
  }

  get selected(): number {
    return this.selectedIndex;
  }

  get grid(): boolean {
    return this.gridOn;
  }

  /** Asks the frame loop to redraw (an overlay or a pane changed). */
  requestDraw(): void {
    this.dirty = true;
  }

  /** Called after every scene load, edit, undo and redo (issue 5's panels refresh here). */
  onSceneChange(listener: () => void): void {
    this.listeners.push(listener);
  }

  /** Sets the pane layout: one pane per entry (null: the live scene; a Mode: that interpolation). */
  setPaneModes(modes: readonly (Mode | null)[]): void {
    this.draw.layout(modes);
    this.draw.setSelected(this.selectedIndex);
    this.layout.setPanes(modes);
    this.dirty = true;
  }

  // ---- edits ----

  /** Records an edit that was just applied (null: nothing changed) and refreshes everything it touches. */
  commit(edit: Edit | null): void {
    if (!edit) return;
    this.history.record(edit);
    this.edited();
  }

  /** After any change of the scene: autosave, markers, inspector, toolbar. */
  edited(): void {
    this.text = null;
    this.stamp++;
    this.dirty = true;
    this.refreshSelection();
    const s = this.session;
    if (s) {
      this.toolbar.setMode(s.scene.timeline.interpolation);
      this.toolbar.setFps(s.scene.timeline.fps);
      if (this.clock.playing) this.clock.start(performance.now(), Math.round(s.engine.frame));
    }
    this.autosaver.schedule();
    for (const l of this.listeners) l();
  }

  /** Moves to an integer frame (clamped), re-anchoring playback. */
  goTo(frame: number): void {
    const s = this.session;
    if (!s) return;
    const f = clampFrame(frame, s.engine.start, s.engine.end);
    s.engine.setFrame(f);
    if (this.clock.playing) this.clock.start(performance.now(), f);
  }

  /** Steps the frame by delta with wrap-around. */
  step(delta: number): void {
    const s = this.session;
    if (s) this.goTo(wrapFrame(Math.round(s.engine.frame), delta, s.engine.start, s.engine.end));
  }

  /** Stops playback if it runs. */
  pause(): void {
    if (this.clock.playing) this.togglePlay();
  }

  togglePlay(): void {
    const s = this.session;
    if (!s) return;
    if (this.clock.playing) this.clock.stop();
    else this.clock.start(performance.now(), Math.round(s.engine.frame));
    this.toolbar.setPlaying(this.clock.playing);
  }

  /** Selects object i (-1: nothing). */
  select(i: number): void {
    const s = this.session;
    this.selectedIndex = s && i >= 0 && i < s.engine.size ? i : -1;
    this.outliner.setSelected(this.selectedIndex);
    this.draw.setSelected(this.selectedIndex);
    this.refreshSelection();
    this.dirty = true;
    this.autosaver.schedule();
  }

  setGrid(on: boolean): void {
    this.gridOn = on;
    this.syncTools();
  }

  /** Refreshes the tool bar buttons and the manipulator after a tool change. */
  syncTools(): void {
    this.viewBar.setManipulator(this.tool.kind);
    this.viewBar.setParentSpace(this.tool.space === 'parent');
    this.viewBar.setGrid(this.gridOn);
    this.viewBar.setNav(this.rig.navMode);
    this.viewBar.setCamera(this.rig.cameraName);
    this.dirty = true;
  }

  // ---- files ----

  /** Downloads the scene as `<name>.json`. */
  save(): void {
    const s = this.session;
    if (!s) return;
    const name = sceneFileName(s.scene.name);
    downloadText(name, this.sceneText());
    this.status.show(`Saved ${name}`);
  }

  async openFile(file: File): Promise<void> {
    let text: string;
    try {
      text = await file.text();
    } catch (err) {
      this.errors.show(`${file.name}: could not read the file (${err instanceof Error ? err.message : String(err)})`);
      return;
    }
    this.report(this.loadText(text, file.name));
  }

  async openUrl(url: string): Promise<void> {
    this.report(await this.loadUrl(url));
  }

  private report(errors: string[] | null): void {
    if (errors) this.errors.show(errors);
    else this.status.show(`Opened ${baseName(this.source)}`);
  }

  private async loadUrl(url: string): Promise<string[] | null> {
    const r = await fetchText(url);
    return r.ok ? this.loadText(r.text, url) : [r.message];
  }

  /** Validates and installs scene text; returns the error lines, or null on success. */
  loadText(text: string, source: string, options: LoadOptions = {}): string[] | null {
    const name = baseName(source);
    const r = parseScene(text, name);
    if (!r.ok) return formatErrors(name, r.errors);
    this.install(r.scene, source, options);
    return null;
  }

  private install(scene: Scene, source: string, options: LoadOptions): void {
    const engine = createEngine(scene);
    this.session = { scene, engine };
    this.source = source;
    this.text = null;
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
    document.title = `${scene.name} — Inbetween`;
    this.errors.clear();
    this.history.clear();
    const frame = options.frame;
    engine.setFrame(frame !== undefined && Number.isFinite(frame) ? clampFrame(frame, t.start, t.end) : t.start);
    engine.update();
    this.shownFrame = Number.NaN;
    this.select(options.selection ? engine.indexOf(options.selection) : -1);
    this.syncTools();
    this.edited();
  }

  private sceneText(): string {
    if (this.text === null && this.session) this.text = serializeScene(this.session.scene);
    return this.text ?? '';
  }

  private snapshot() {
    const s = this.session;
    if (!s) return null;
    const selection = this.selectedIndex >= 0 ? s.engine.nameOf(this.selectedIndex) : null;
    return { scene: this.sceneText(), source: this.source, frame: Math.round(s.engine.frame), selection };
  }

  // ---- frame loop ----

  private tick(now: number): void {
    requestAnimationFrame(this.tickFn);
    const dt = Math.min(0.1, Math.max(0, (now - this.lastTime) / 1000));
    this.lastTime = now;
    const s = this.session;
    if (!s) return;
    const e = s.engine;
    if (this.clock.playing) {
      const f = this.clock.frameAt(now, e.fps, e.start, e.end);
      if (f !== e.frame) e.setFrame(f);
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
    if (this.selectedIndex >= 0) this.inspector.setMatrix(e.local(this.selectedIndex));
    if (this.dirty) this.redraw();
  }

  private frameChanged(): void {
    const e = this.session!.engine;
    this.shownFrame = e.frame;
    this.stamp++;
    this.dirty = true;
    const f = Math.round(e.frame);
    this.toolbar.setFrame(f);
    this.timeline.setFrame(f);
    this.refreshKeyState();
    this.autosaver.schedule();
  }

  private redraw(): void {
    const s = this.session!;
    const manip = this.selectedIndex >= 0 ? this.tool.describe(s.engine, this.selectedIndex) : null;
    const frame = this.draw.build(this.width, this.height, this.stamp, this.gridOn, this.rig.matricesFn, manip, this.overlays, this.selectedIndex);
    this.renderer.render(frame);
    this.dirty = false;
    document.body.dataset.ready = 'true';
  }

  /** Markers, inspector facts and key state of the selection (after a selection change or an edit). */
  private refreshSelection(): void {
    const s = this.session;
    const i = this.selectedIndex;
    this.timeline.setKeys(s && i >= 0 ? s.engine.timelineOf(i).frames() : []);
    const o = s && i >= 0 ? s.scene.objects[i] : null;
    this.inspector.show(o && s ? {
      name: o.name, mesh: o.mesh ?? '(group)', material: o.material ?? '(default)', parent: o.parent ?? '(none)',
      mode: o.interpolation, sceneMode: s.scene.timeline.interpolation,
    } : null);
    this.refreshKeyState();
  }

  private refreshKeyState(): void {
    const s = this.session;
    const i = this.selectedIndex;
    if (!s || i < 0) return;
    const t = s.engine.timelineOf(i);
    const f = Math.round(s.engine.frame);
    this.inspector.setKeyState(f, t.has(f), t.size, s.engine.isPosed(i));
  }

  private syncHistory(): void {
    const h = this.history;
    this.toolbar?.setHistory(h.canUndo, h.canRedo, h.undoLabel, h.redoLabel);
  }
}
