// Where ghosts, motion paths and speed plots read the selected object's motion
// from: the engine's timelines, or, while the object holds an unkeyed pose (it
// is being posed), a preview in which that pose is keyed at the current frame,
// so the path and plot show what pressing `n` would make, live while dragging.
// Invariants: `version` changes whenever anything the motion depends on may
// have changed (engine, selection, the timelines of the object and its
// ancestors, the preview pose, the frame a preview is keyed at), and only then;
// the preview covers the selected object's own pose (a posed ancestor shows its
// keyed motion). Cost: check() is O(depth + 16); a preview rebuild copies the
// object's keys (O(keys), on pose changes only); evaluateWorld is O(depth).
import { multiplyAffine, Timeline, type Engine, type Mode } from '../../anim';
import type { WorldSource } from '../../anim/motion';

/** The selected object's motion as a WorldSource, with a change counter. */
export class MotionSource implements WorldSource {
  /** Grows whenever the motion may have changed. */
  version = 0;
  private engine: Engine | null = null;
  private node = -1;
  private stamp = NaN;
  private preview: Timeline | null = null;
  private previewFrame = NaN;
  private readonly pose = new Float64Array(16);
  private readonly parentWorld = new Float64Array(16);
  private keyFrames: number[] = [];
  private keysVersion = NaN;

  /** The key frames of the selected node's motion (the preview's while posing); cached per version. */
  keys(): readonly number[] {
    if (this.keysVersion !== this.version) {
      this.keysVersion = this.version;
      const timeline = this.preview ?? (this.engine && this.node >= 0 ? this.engine.timelineOf(this.node) : null);
      this.keyFrames = timeline ? timeline.frames() : [];
    }
    return this.keyFrames;
  }

  /** Whether the motion shown is a preview of an unkeyed pose. */
  get previewing(): boolean {
    return this.preview !== null;
  }

  /** Follows `engine` and node `node` (-1: none); bumps `version` when anything changed. Returns version. */
  check(engine: Engine | null, node: number): number {
    const stamp = engine && node >= 0 ? versionSum(engine, node) : -1;
    const posed = engine !== null && node >= 0 && engine.isPosed(node);
    const frame = engine ? Math.round(engine.frame) : NaN;
    const changed = engine !== this.engine || node !== this.node || stamp !== this.stamp
      || posed !== (this.preview !== null)
      || (posed && (frame !== this.previewFrame || !same(this.pose, engine!.local(node))));
    if (!changed) return this.version;
    this.engine = engine;
    this.node = node;
    this.stamp = stamp;
    this.preview = posed ? this.buildPreview(engine!, node, frame) : null;
    this.version++;
    return this.version;
  }

  private buildPreview(engine: Engine, node: number, frame: number): Timeline {
    const source = engine.timelineOf(node);
    this.pose.set(engine.local(node));
    this.previewFrame = frame;
    const preview = new Timeline(source.keys()); // eases included: the preview times as the keys do
    preview.set(frame, this.pose);
    return preview;
  }

  /** Node i's world matrix at `frame`, with the preview standing in for the selected node's timeline. */
  evaluateWorld(out: Float64Array, i: number, frame: number, mode?: Mode): Float64Array {
    const engine = this.engine;
    if (!engine) throw new Error('MotionSource: no engine');
    if (i !== this.node || !this.preview) return engine.evaluateWorld(out, i, frame, mode);
    this.preview.evaluate(out, frame, mode ?? engine.modeOf(i));
    const p = engine.parentOf(i);
    if (p >= 0) multiplyAffine(out, 0, engine.evaluateWorld(this.parentWorld, p, frame, mode), 0, out, 0);
    return out;
  }
}

/** Sum of the timeline versions of node i and its ancestors (versions only grow). */
function versionSum(engine: Engine, i: number): number {
  let sum = 0;
  for (let p = i; p >= 0; p = engine.parentOf(p)) sum += engine.timelineOf(p).version + 1;
  return sum;
}

function same(a: Float64Array, b: ArrayLike<number>): boolean {
  for (let k = 0; k < 16; k++) if (a[k] !== b[k]) return false;
  return true;
}
