// The viewport's pointer input, wired to the studio: picking (right-click,
// Ctrl+click) through the renderer's id pass, manipulator hover and drags
// (one undoable edit per drag), orbit / look, pan and zoom of the view camera.
// Coordinates are CSS pixels of the canvas; in a multi-pane layout each
// gesture works in the pane under the pointer.
// Invariants: a drag poses the object live (engine.setPose) and records one
// edit on release; nothing here allocates per pointer move.
// Cost: O(1) per event; a pick is one id pass of one pane.
import type { Renderer } from '../../render';
import type { CameraRig } from './camerarig';
import type { DrawList } from './drawlist';
import { poseObject } from '../session/edits';
import type { SessionStore } from '../session/store';
import type { ManipulatorTool, PaneView } from './manipulator';
import { attachPointer } from '../input/pointer';

/** What the viewport needs from the studio. */
export interface ViewportHost {
  readonly store: SessionStore;
  readonly tool: ManipulatorTool;
  readonly rig: CameraRig;
  requestDraw(): void;
  /** Stops playback (a drag poses the frame it started on). */
  pause(): void;
}

/** Attaches the viewport gestures of `canvas` to the studio. */
export class ViewportInput {
  private readonly pane = { view: new Float64Array(16), proj: new Float64Array(16), width: 1, height: 1 };

  constructor(
    private readonly canvas: HTMLCanvasElement,
    private readonly host: ViewportHost,
    private readonly draw: DrawList,
    private readonly renderer: Renderer,
  ) {
    const h = host;
    attachPointer(canvas, {
      onPick: (x, y) => this.pick(x, y),
      onPress: (x, y) => {
        const grabbed = !!h.store.session && h.tool.press(h.store.session.engine, h.store.selected, this.paneFor(x), this.localX(x), y);
        if (grabbed) h.pause();
        return grabbed;
      },
      onHandleDrag: (x, y) => {
        const m = h.tool.move(this.paneFor(x), this.localX(x), y);
        if (m && h.store.session && h.store.selected >= 0) h.store.session.engine.setPose(h.store.selected, m);
      },
      onHandleRelease: () => {
        const s = h.store.session;
        const r = s && h.tool.release(s.engine);
        if (s && r) h.store.commit(poseObject(s, r.index, r.after, 'drag', { matrix: r.before, posed: r.posed }));
      },
      onOrbit: (dx, dy) => h.rig.drag(dx, dy),
      onPan: (dx, dy) => h.rig.pan(dx, dy, canvas.clientHeight),
      onZoom: (steps) => h.rig.zoom(steps),
      onHover: (x, y) => {
        const s = h.store.session;
        if (s && h.store.selected >= 0 && h.tool.hover(s.engine, h.store.selected, this.paneFor(x), this.localX(x), y)) h.requestDraw();
      },
    });
  }

  /** The camera of the pane under x (all panes share the view camera; only their width differs). */
  private paneFor(x: number): PaneView {
    const viewport = this.viewportAt(x);
    const v = this.pane;
    v.width = viewport.width;
    v.height = viewport.height;
    this.host.rig.matrices(v.view, v.proj, v.width / Math.max(1, v.height));
    return v;
  }

  private localX(x: number): number {
    return x - this.viewportAt(x).x;
  }

  private viewportAt(x: number) {
    return this.draw.frame.panes[this.draw.paneAt(x, this.canvas.clientWidth)].viewport;
  }

  private pick(x: number, y: number): void {
    const { item } = this.renderer.pick(this.draw.frame, x, y);
    this.host.store.select(item >= 0 ? this.draw.objectOf[item] ?? -1 : -1);
  }
}
