// The viewport's framing controller: "frame selected" / "frame all" on
// request, and the compare view's own framing: when the compare panes open
// (or the scene or the selection changes while they are open) the view is
// fitted for one pane's aspect; closing them gives the earlier view back.
// Invariants: the view saved when compare opened is restored once, when it
// closes; framing never edits the scene (it moves the view camera only).
// Cost: one subject box per framing (see framing.ts: up to 240 sampled frames
// of the framed objects per pane mode).
import type { MeshData } from '../../render';
import type { SessionStore } from '../session/store';
import type { CameraRig, RigSnapshot } from './camerarig';
import type { DrawList } from './drawlist';
import { animatedObjects, frameBox, subjectBox, subtree } from './framing';

/** Frames the view camera around objects of the session. */
export class Framer {
  private beforeCompare: RigSnapshot | null = null;
  private meshes: ReadonlyMap<string, MeshData> = new Map();

  constructor(
    private readonly store: SessionStore,
    private readonly rig: CameraRig,
    private readonly draw: DrawList,
    private readonly canvas: HTMLCanvasElement,
  ) {
    store.selection.subscribe(() => {
      if (this.comparing) this.frameSubject();
    });
  }

  private get comparing(): boolean {
    return this.draw.paneModes.length > 1;
  }

  /** A new scene with these meshes (call after the rig took the scene's cameras). */
  installed(meshes: ReadonlyMap<string, MeshData>): void {
    this.meshes = meshes;
    if (this.comparing) {
      this.beforeCompare = this.rig.snapshot();
      this.frameSubject();
    }
  }

  /** The pane layout changed from `wasComparing` to the current one. */
  panesChanged(wasComparing: boolean): void {
    if (this.comparing && !wasComparing) {
      this.beforeCompare = this.rig.snapshot();
      this.frameSubject();
    } else if (!this.comparing && wasComparing && this.beforeCompare) {
      this.rig.restore(this.beforeCompare);
      this.beforeCompare = null;
    }
  }

  /** Fits the selection (and its children) or every object, over the animation in each pane's mode, into the panes. */
  frameView(target: 'selected' | 'all'): boolean {
    const s = this.store.session;
    if (!s || (target === 'selected' && this.store.selected < 0)) return false;
    const nodes = target === 'all' ? Array.from({ length: s.engine.size }, (_, i) => i) : subtree(s.engine, this.store.selected);
    return this.frameNodes(nodes);
  }

  /** Compare view: frames the selection, or with none the objects that move, into every pane. */
  private frameSubject(): void {
    const s = this.store.session;
    if (s) this.frameNodes(this.store.selected >= 0 ? subtree(s.engine, this.store.selected) : animatedObjects(s.engine));
  }

  private frameNodes(nodes: readonly number[]): boolean {
    const s = this.store.session!;
    const modes = this.draw.paneModes;
    const aspect = this.canvas.clientWidth / modes.length / Math.max(1, this.canvas.clientHeight);
    return frameBox(this.rig, subjectBox(s.engine, s.scene, this.meshes, nodes, modes), aspect);
  }
}
