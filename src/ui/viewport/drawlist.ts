// Builds the renderer's FrameDesc for the studio: one pane per entry of the
// pane layout (normally one; the compare view makes one per interpolation
// mode), each with the scene's draw items, lights, grid, the selection's
// manipulator, and whatever the overlay providers (ghosts, motion paths)
// contribute.
// Invariants: draw items are built once per scene (their `world` is a live
// view of the engine's world buffer, or of the pane's own buffer for a pane
// with a mode override), so a frame change rewrites no item; item k of every
// pane is object objectOf[k]; building a frame allocates nothing in steady
// state (overlay arrays are cleared and refilled, pane objects reused).
// Cost: O(1) per pane (a selection change: O(panes) writes) plus, for a mode-override pane, one evaluateAll (O(n))
// when the frame or the scene changed.
import type { Engine, Mode } from '../../anim';
import type { Scene } from '../../scene';
import type { DrawItem, Dots, FrameDesc, Ghost, Light, Manipulator, MovedItems, Pane, Polyline, Rect } from '../../render/frame';

/** The material for objects without one. */
export const DEFAULT_MATERIAL = { color: [0.72, 0.72, 0.75] as const, shininess: 32 };

/** A pane as the studio keeps it: the renderer's Pane with mutable overlay lists. */
export interface StudioPane extends Pane {
  viewport: Rect;
  view: Float64Array;
  proj: Float64Array;
  items: DrawItem[];
  ghosts: Ghost[];
  lines: Polyline[];
  dots: Dots[];
  manipulator: Manipulator | null;
  grid: boolean;
  /** The pane's interpolation mode override, or null for the live engine (poses included). */
  readonly mode: Mode | null;
  itemsVersion: number;
}

/** What an overlay provider is told about the pane it draws into. */
export interface OverlayContext {
  readonly scene: Scene;
  readonly engine: Engine;
  /** Selected object index, or -1. */
  readonly selected: number;
  /** Index of the pane in the layout. */
  readonly paneIndex: number;
}

/**
 * Something that draws extra things into panes (issue 5's ghosts and motion
 * paths). `contribute` is called only when a frame is redrawn; it pushes onto
 * `pane.ghosts`, `pane.lines` and `pane.dots` (emptied before each frame) and
 * should reuse its own objects rather than allocate.
 */
export interface OverlayProvider {
  contribute(pane: StudioPane, ctx: OverlayContext): void;
}

/** The frame description and the buffers behind it. */
export class DrawList {
  readonly frame: { panes: StudioPane[] } = { panes: [] };
  /** Object index of draw item k. */
  objectOf: number[] = [];
  /** Draw item of object i (-1: none, a group): objectOf's inverse. */
  itemOf = new Int32Array(0);
  /** The draw item setSelected last marked, or -1. */
  private marked = -1;
  private scene: Scene | null = null;
  private engine: Engine | null = null;
  private lights: Light[] = [];
  private readonly paneWorlds: (Float64Array | null)[] = [];
  private readonly paneLocals: (Float64Array | null)[] = [];
  private readonly paneStamp: number[] = [];
  private modes: (Mode | null)[] = [null];
  private readonly ctx = { scene: null as unknown as Scene, engine: null as unknown as Engine, selected: -1, paneIndex: 0 };

  /** Rebuilds items and panes for a new scene. */
  setScene(scene: Scene, engine: Engine): void {
    this.scene = scene;
    this.engine = engine;
    this.lights = scene.lights.map((l) => ({ position: l.position, color: l.color, intensity: l.intensity }));
    this.objectOf = [];
    this.marked = -1;
    this.itemOf = new Int32Array(scene.objects.length).fill(-1);
    scene.objects.forEach((o, i) => {
      if (o.mesh !== null) this.itemOf[i] = this.objectOf.push(i) - 1;
    });
    this.layout(this.modes);
  }

  /** Sets the pane layout: one pane per entry, null = the live engine, a Mode = that mode's interpolation. */
  layout(modes: readonly (Mode | null)[]): void {
    this.modes = modes.length > 0 ? modes.slice() : [null];
    const panes: StudioPane[] = [];
    this.paneWorlds.length = this.paneLocals.length = this.paneStamp.length = 0;
    for (const mode of this.modes) {
      const n = this.engine?.size ?? 0;
      this.paneWorlds.push(mode === null ? null : new Float64Array(16 * n));
      this.paneLocals.push(mode === null ? null : new Float64Array(16 * n));
      this.paneStamp.push(NaN);
      panes.push(this.pane(mode, this.paneWorlds[this.paneWorlds.length - 1]));
    }
    this.frame.panes = panes;
  }

  /** The pane modes of the layout. */
  get paneModes(): readonly (Mode | null)[] {
    return this.modes;
  }

  /**
   * Marks which object is selected (-1: none): unmarks the item marked last
   * and marks this object's (one indexOf, no write per item). After layout()
   * call it again: new panes start unmarked.
   */
  setSelected(index: number): void {
    const item = this.objectOf.indexOf(index); // -1 for none or a group
    for (const pane of this.frame.panes) {
      if (this.marked >= 0) pane.items[this.marked].selected = false;
      if (item >= 0) pane.items[item].selected = true;
    }
    this.marked = item;
  }

  /**
   * Fills the panes for this frame: viewports side by side across `width` x
   * `height` CSS pixels, the camera from `camera`, the grid flag, the
   * manipulator (live panes only), mode-override worlds (when `stamp`, a
   * number that changes whenever the frame or the scene does, moved) and the
   * overlays. `worlds` becomes the live panes' itemsVersion: a number the
   * caller changes whenever a live world may have moved (a load, a frame
   * change, an engine update that moved a node); NaN (the default) has every
   * frame repack, as mode-override panes always do. `moved`: the live items
   * that moved since an earlier `worlds` (Pane.movedItems), or null.
   */
  build(
    width: number, height: number, stamp: number, grid: boolean,
    camera: (view: Float64Array, proj: Float64Array, aspect: number) => void,
    manipulator: Manipulator | null, overlays: readonly OverlayProvider[], selected: number, worlds = NaN, moved: MovedItems | null = null,
  ): FrameDesc {
    const panes = this.frame.panes;
    const w = width / panes.length;
    for (let p = 0; p < panes.length; p++) {
      const pane = panes[p];
      const left = Math.round(p * w);
      pane.viewport.x = left;
      pane.viewport.y = 0;
      pane.viewport.width = Math.round((p + 1) * w) - left;
      pane.viewport.height = height;
      camera(pane.view, pane.proj, pane.viewport.width / Math.max(1, height));
      pane.grid = grid;
      pane.manipulator = pane.mode === null ? manipulator : null;
      this.evaluatePane(p, stamp);
      pane.itemsVersion = pane.mode === null ? worlds : NaN; // a mode pane's worlds follow `stamp`: repacked
      pane.movedItems = pane.mode === null ? moved : null;
      pane.ghosts.length = pane.lines.length = pane.dots.length = 0;
    }
    if (overlays.length > 0 && this.scene && this.engine) {
      const ctx = this.ctx;
      ctx.scene = this.scene;
      ctx.engine = this.engine;
      ctx.selected = selected;
      for (let p = 0; p < panes.length; p++) {
        ctx.paneIndex = p;
        for (let k = 0; k < overlays.length; k++) overlays[k].contribute(panes[p], ctx);
      }
    }
    return this.frame;
  }

  /** Index of the pane under x (CSS pixels), given the canvas width. */
  paneAt(x: number, width: number): number {
    const n = this.frame.panes.length;
    return Math.max(0, Math.min(n - 1, Math.floor((x / Math.max(1, width)) * n)));
  }

  private evaluatePane(p: number, stamp: number): void {
    const mode = this.modes[p];
    const world = this.paneWorlds[p];
    if (mode === null || !world || !this.engine || this.paneStamp[p] === stamp) return;
    this.engine.evaluateAll(this.engine.frame, this.paneLocals[p]!, world, mode);
    this.paneStamp[p] = stamp;
  }

  private pane(mode: Mode | null, world: Float64Array | null): StudioPane {
    const scene = this.scene;
    const engine = this.engine;
    const items: DrawItem[] = [];
    if (scene && engine) {
      for (const i of this.objectOf) {
        const o = scene.objects[i];
        const material = scene.materials.find((m) => m.name === o.material);
        items.push({
          mesh: o.mesh!,
          world: world ?? engine.world(i),
          offset: world ? 16 * i : 0,
          color: material?.color ?? DEFAULT_MATERIAL.color,
          shininess: material?.shininess ?? DEFAULT_MATERIAL.shininess,
          selected: false,
        });
      }
    }
    return {
      viewport: { x: 0, y: 0, width: 1, height: 1 },
      view: new Float64Array(16),
      proj: new Float64Array(16),
      background: scene?.background ?? [0.1, 0.1, 0.12],
      lights: this.lights,
      items,
      grid: true,
      ghosts: [],
      lines: [],
      dots: [],
      manipulator: null,
      mode,
      itemsVersion: NaN,
    };
  }
}
