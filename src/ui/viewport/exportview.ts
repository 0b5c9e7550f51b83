// Export frames: the scene drawn offscreen at an export size, one frame at a
// time, exactly as the studio's live pane draws it but without grid,
// selection outline, manipulator or overlays.
// Invariants: `begin` takes a deep copy of the scene with its own engine and
// fixes the camera (the current view's, at the export aspect), so edits,
// orbiting or playback during an export change nothing in it; a frame is
// chosen by setting the copy's engine frame, never by a clock, so the same
// scene gives the same pixels; the renderer's meshes are the live scene's
// (the export controller cancels when another scene is loaded).
// Cost: begin O(scene); render one engine update (O(nodes)) plus the
// renderer's offscreen draw and a width x height x 4 byte read-back.
import type { Scene } from '../../scene';
import { cloneScene, createEngine } from '../../scene/runtime';
import type { Renderer } from '../../render';
import { DrawList } from './drawlist';

/** Fills a camera's view and projection for an aspect ratio (CameraRig.matricesFn). */
export type CameraFn = (view: Float64Array, proj: Float64Array, aspect: number) => void;

/** Draws a fixed copy of a scene offscreen, frame by frame. */
export class ExportView {
  private list: DrawList | null = null;
  private readonly view = new Float64Array(16);
  private readonly proj = new Float64Array(16);
  private readonly fixed: CameraFn = (view, proj) => {
    view.set(this.view);
    proj.set(this.proj);
  };
  private engine: ReturnType<typeof createEngine> | null = null;
  private width = 0;
  private height = 0;
  private stamp = 0;

  /** `camera` is read once per `begin`. */
  constructor(private readonly renderer: Renderer, private readonly camera: CameraFn) {}

  /** Starts a job: copies `scene`, fixes the camera for width / height (and loads the offscreen target's code once). */
  async begin(scene: Scene, width: number, height: number): Promise<void> {
    const copy = cloneScene(scene);
    this.engine = createEngine(copy);
    this.list = new DrawList();
    this.list.setScene(copy, this.engine);
    this.camera(this.view, this.proj, width / height);
    this.width = width;
    this.height = height;
    await this.renderer.loadOffscreen();
  }

  /** Draws `frame` (any real frame) and returns its RGBA pixels, top row first, in `out` when given. */
  render(frame: number, out?: Uint8Array): Uint8Array {
    const engine = this.engine, list = this.list;
    if (!engine || !list) throw new Error('ExportView.render before begin');
    engine.setFrame(frame);
    engine.update();
    const desc = list.build(this.width, this.height, ++this.stamp, false, this.fixed, null, [], -1);
    return this.renderer.renderOffscreen(desc, this.width, this.height, out);
  }

  /** Ends the job and lets go of the copy. */
  end(): void {
    this.engine = null;
    this.list = null;
  }
}
