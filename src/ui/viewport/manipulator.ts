// The manipulator tool: which kind (translate / rotate / scale) and space
// (world / parent) is active, the handle description the renderer draws on
// the selection, hover highlighting, and a drag from press to release that
// turns pointer positions into the selected object's new local matrix (the
// math is render's; this is the bookkeeping around it).
// Invariants: `describe` and `move` reuse preallocated buffers (no
// allocation while dragging); a drag remembers the object's state at the
// press so the whole drag becomes one undoable edit. Until `load()` has
// brought the pointer half (grab.ts), the handles are drawn but not hit.
// Cost: O(1) per event (hit testing samples the rings).
import type { Engine } from '../../anim';
import type { Manipulator, ManipulatorKind, Mat4Like } from '../../render/frame';
import { manipulatorBasis, type ManipulateSpace } from '../../render/manipulate';
import type { Grab, PaneView } from './grab';

export type { PaneView } from './grab';

const IDENTITY = Float64Array.from([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);

/** Handle length in CSS pixels. */
export const MANIPULATOR_SIZE = 96;

/** What a finished drag changed. */
export interface DragResult {
  readonly index: number;
  readonly before: Float64Array;
  readonly posed: boolean;
  readonly after: Float64Array;
}

/** The manipulator tool state. */
export class ManipulatorTool {
  kind: ManipulatorKind = 'translate';
  space: ManipulateSpace = 'world';
  /** The handles to draw (valid after describe()). */
  readonly handles: Manipulator = {
    kind: 'translate', origin: new Float64Array(3), basis: new Float64Array(9), size: MANIPULATOR_SIZE, hovered: -1,
  };
  private readonly before = new Float64Array(16);
  private readonly after = new Float64Array(16);
  private grab: Grab | null = null;
  private loading: Promise<void> | null = null;
  private dragging = -1;
  private posed = false;

  /** True while a handle is being dragged. */
  get active(): boolean {
    return this.dragging >= 0;
  }

  /** True once the handles can be hit and dragged. */
  get loaded(): boolean {
    return this.grab !== null;
  }

  /** Loads the hit testing and drag math (the studio calls this at start). */
  load(): Promise<void> {
    this.loading ??= import('./grab').then((m) => {
      this.grab = new m.Grab();
    });
    return this.loading;
  }

  /** Places the handles on object i (its world origin, the space's axes). */
  describe(engine: Engine, i: number): Manipulator {
    const w = engine.world(i);
    const h = this.handles;
    h.kind = this.kind;
    (h.origin as Float64Array)[0] = w[12];
    (h.origin as Float64Array)[1] = w[13];
    (h.origin as Float64Array)[2] = w[14];
    manipulatorBasis(h.basis as Float64Array, this.space, parentWorld(engine, i));
    return h;
  }

  /** Highlights the handle under (x, y); returns whether the highlight changed. */
  hover(engine: Engine, i: number, pane: PaneView, x: number, y: number): boolean {
    const axis = i < 0 || !this.grab ? -1 : this.grab.hit(this.describe(engine, i), pane, x, y);
    if (axis === this.handles.hovered) return false;
    this.handles.hovered = axis;
    return true;
  }

  /** Starts a drag when (x, y) is on a handle of object i; returns whether it did. */
  press(engine: Engine, i: number, pane: PaneView, x: number, y: number): boolean {
    const g = this.grab;
    if (i < 0 || !g) return false;
    const axis = g.hit(this.describe(engine, i), pane, x, y);
    if (axis < 0 || !g.begin(this.kind, axis, this.space, engine.local(i), parentWorld(engine, i), pane, x, y)) return false;
    this.before.set(engine.local(i));
    this.posed = engine.isPosed(i);
    this.dragging = i;
    this.handles.hovered = axis;
    return true;
  }

  /** The dragged object's new local matrix for the pointer at (x, y), or null (keep the last pose). */
  move(pane: PaneView, x: number, y: number): Float64Array | null {
    if (this.dragging < 0 || !this.grab) return null;
    return this.grab.to(this.after, pane, x, y) ? this.after : null;
  }

  /** Ends the drag; returns what it changed, or null when nothing moved. */
  release(engine: Engine): DragResult | null {
    const i = this.dragging;
    this.dragging = -1;
    if (i < 0) return null;
    const now = engine.local(i);
    let same = true;
    for (let k = 0; k < 16; k++) same &&= now[k] === this.before[k];
    if (same) return null;
    return { index: i, before: Float64Array.from(this.before), posed: this.posed, after: Float64Array.from(now) };
  }

  /** Abandons a drag (the scene was replaced). */
  cancel(): void {
    this.dragging = -1;
  }
}

function parentWorld(engine: Engine, i: number): Mat4Like {
  const p = engine.parentOf(i);
  return p >= 0 ? engine.world(p) : IDENTITY;
}
