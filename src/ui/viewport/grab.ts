// The pointer half of the manipulator tool, loaded with the studio's first
// idle moment rather than its first load: hit testing a handle and turning
// pointer positions into a drag (render/handlehit.ts, render/handledrag.ts).
// Invariants: one Grab per tool; its buffers are reused, so a drag allocates
// nothing per pointer move. Cost: O(1) per call.
import type { Manipulator, ManipulatorKind, Mat4Like } from '../../render/frame';
import { beginDrag, createDrag, dragTo } from '../../render/handledrag';
import { hitManipulator } from '../../render/handlehit';
import type { ManipulateSpace } from '../../render/manipulate';
import { pointerRay } from '../../render/ray';

/** A pane's camera, as the tool needs it for rays. */
export interface PaneView {
  readonly view: Mat4Like;
  readonly proj: Mat4Like;
  readonly width: number;
  readonly height: number;
}

/** Hit testing and drag state for one manipulator tool. */
export class Grab {
  private readonly drag = createDrag();
  private readonly rayO = new Float64Array(3);
  private readonly rayD = new Float64Array(3);

  /** The axis handle of `m` under (x, y) in `pane`, or -1. */
  hit(m: Manipulator, pane: PaneView, x: number, y: number): number {
    return hitManipulator(m, pane.view, pane.proj, pane.width, pane.height, x, y);
  }

  /** Starts dragging handle `axis` from (x, y); false when the start cannot be measured. */
  begin(kind: ManipulatorKind, axis: number, space: ManipulateSpace, local: Mat4Like, parentWorld: Mat4Like, pane: PaneView, x: number, y: number): boolean {
    return this.ray(pane, x, y) && beginDrag(this.drag, kind, axis, space, local, parentWorld, this.rayO, this.rayD);
  }

  /** Writes the dragged object's local matrix for the pointer at (x, y) into `out`; false keeps the last pose. */
  to(out: Float64Array, pane: PaneView, x: number, y: number): boolean {
    return this.ray(pane, x, y) && dragTo(out, this.drag, this.rayO, this.rayD);
  }

  private ray(pane: PaneView, x: number, y: number): boolean {
    return pointerRay(this.rayO, this.rayD, pane.view, pane.proj, x, y, pane.width, pane.height);
  }
}
