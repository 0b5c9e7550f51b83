// Ghosts (onion skin) and the motion path, as an overlay provider of the
// studio's draw list: for the selected object, translucent copies at its
// nearest key frames and at a spacing around the current frame (cool blue before, warm
// orange after, fading with distance), and the world-space path of its origin
// across the frame range with a dot per frame and a marker per keyframe. In the
// compare view each pane shows them in its own mode.
// Invariants: reads motion through MotionSource (so a pose being dragged shows
// live as if keyed); ghosts cover the selected object and its descendants with
// meshes (at most MAX_GHOST_NODES of them); the path of a mode is re-sampled
// only when the motion version, mode or frame range changed; ghost and path
// objects are pooled, so a steady frame allocates nothing.
// Cost: path O(frames × SAMPLES_PER_FRAME × depth) on a change; ghosts
// O(ghost frames × subtree) per pane per redraw.
import { multiplyAffine, type Engine, type Mode } from '../../anim';
import { pathSampleCount, samplePath, selectGhostFrames } from '../../anim/motion';
import type { Dots, Ghost, Polyline } from '../../render/frame';
import type { OverlayContext, OverlayProvider, StudioPane } from '../viewport/drawlist';
import { MotionSource } from './vizsource';

/** Path samples per frame (the polyline's smoothness). */
export const SAMPLES_PER_FRAME = 4;
/** Ghosts either side of the current frame, and their spacing in frames. */
export const GHOST_COUNT = 3;
export const GHOST_SPACING = 4;
/** Key ghosts on each side of the current frame (the nearest keys; the path marks them all). */
export const KEY_GHOSTS_EACH_SIDE = 3;
/** The most objects (the selection and its descendants) a ghost copies. */
export const MAX_GHOST_NODES = 32;

/** Ghost tints (linear RGB): before and after the current frame. */
export const GHOST_BEFORE: readonly number[] = [0.3, 0.55, 1.0];
export const GHOST_AFTER: readonly number[] = [1.0, 0.5, 0.2];
const PATH_COLOURS: Readonly<Record<Mode, readonly number[]>> = {
  'step': [0.65, 0.68, 0.73],
  'linear-matrix': [1.0, 0.55, 0.2],
  'polar-slerp': [0.25, 0.72, 1.0],
  'catmull-rom': [0.45, 0.88, 0.45],
};
const KEY_COLOUR: readonly number[] = [0.94, 0.76, 0.23];
const DOT_COLOUR: readonly number[] = [0.92, 0.94, 0.98];

/** One mode's sampled path and its dots. */
interface PathCache {
  version: number;
  start: number;
  end: number;
  samples: Float64Array;
  frameDots: Float64Array;
  keyDots: Float64Array;
  line: Polyline;
  dots: Dots;
  keys: Dots;
}

/** The ghosts-and-path overlay; flip `ghosts` / `path` to show them. */
export class MotionOverlay implements OverlayProvider {
  ghosts = false;
  path = false;
  readonly source = new MotionSource();
  private readonly paths = new Map<Mode, PathCache>();
  private readonly pool: Ghost[] = [];
  private readonly worlds: Float64Array[] = [];
  private frames = new Int32Array(64);
  private subtree: number[] = [];
  private subtreeParent: number[] = [];
  private subtreeFor: { engine: Engine | null; node: number } = { engine: null, node: -1 };
  private readonly local = new Float64Array(16);

  /** Adds ghosts and the path of the selection to `pane` (called per pane when a frame is drawn). */
  contribute(pane: StudioPane, ctx: OverlayContext): void {
    const { engine, selected } = ctx;
    if ((!this.ghosts && !this.path) || selected < 0) return;
    this.source.check(engine, selected);
    const mode = pane.mode ?? engine.modeOf(selected);
    if (this.path) this.addPath(pane, engine, selected, mode);
    if (this.ghosts) this.addGhosts(pane, ctx, mode);
  }

  private addPath(pane: StudioPane, engine: Engine, node: number, mode: Mode): void {
    const cache = this.pathFor(mode, engine.start, engine.end);
    if (cache.version !== this.source.version || cache.start !== engine.start || cache.end !== engine.end) {
      this.samplePathInto(cache, engine, node, mode);
    }
    pane.lines.push(cache.line);
    pane.dots.push(cache.dots, cache.keys);
  }

  private pathFor(mode: Mode, start: number, end: number): PathCache {
    let cache = this.paths.get(mode);
    const n = pathSampleCount(start, end, SAMPLES_PER_FRAME);
    if (!cache || cache.samples.length < 3 * n) {
      const frames = end - start + 1;
      const samples = new Float64Array(3 * n);
      const frameDots = new Float64Array(3 * frames);
      const keyDots = new Float64Array(3 * Math.max(frames, cache ? cache.keyDots.length / 3 : 0));
      cache = {
        version: NaN, start, end, samples, frameDots, keyDots,
        line: { points: samples, count: 0, color: PATH_COLOURS[mode], alpha: 0.95, onTop: true },
        dots: { points: frameDots, count: 0, color: DOT_COLOUR, alpha: 0.75, size: 4, onTop: true },
        keys: { points: keyDots, count: 0, color: KEY_COLOUR, alpha: 1, size: 9, onTop: true },
      };
      this.paths.set(mode, cache);
    }
    return cache;
  }

  private samplePathInto(cache: PathCache, engine: Engine, node: number, mode: Mode): void {
    const { start, end } = engine;
    const n = samplePath(cache.samples, this.source, node, start, end, SAMPLES_PER_FRAME, mode);
    cache.line.count = n;
    let dots = 0;
    for (let k = 0; k < n; k += SAMPLES_PER_FRAME) {
      cache.frameDots.set(cache.samples.subarray(3 * k, 3 * k + 3), 3 * dots++);
    }
    cache.dots.count = dots;
    let keys = 0;
    const frames = this.source.keys();
    for (let k = 0; k < frames.length && 3 * keys < cache.keyDots.length; k++) {
      const f = frames[k];
      if (f < start || f > end) continue;
      const at = 3 * (f - start) * SAMPLES_PER_FRAME;
      cache.keyDots.set(cache.samples.subarray(at, at + 3), 3 * keys++);
    }
    cache.keys.count = keys;
    cache.version = this.source.version;
    cache.start = start;
    cache.end = end;
  }

  private addGhosts(pane: StudioPane, ctx: OverlayContext, mode: Mode): void {
    const { engine, scene, selected } = ctx;
    this.refreshSubtree(engine, selected);
    const keys = this.source.keys();
    if (this.frames.length < keys.length + 2 * GHOST_COUNT) this.frames = new Int32Array(keys.length + 2 * GHOST_COUNT);
    const count = selectGhostFrames(this.frames, engine.frame, keys, engine.start, engine.end, GHOST_SPACING, GHOST_COUNT,
      KEY_GHOSTS_EACH_SIDE);
    let used = 0;
    for (let g = 0; g < count; g++) {
      const f = this.frames[g];
      const base = used;
      for (let s = 0; s < this.subtree.length; s++) {
        const world = this.worldSlot(used);
        this.subtreeWorld(world, engine, s, base, f, mode);
        const d = this.subtree[s];
        const mesh = scene.objects[d].mesh;
        used++;
        if (mesh === null) continue;
        pane.ghosts.push(this.ghostSlot(used - 1, mesh, world, f, engine.frame, isKey(keys, f)));
      }
    }
  }

  /** World matrix of subtree entry s at frame f; entries before s of this ghost start at `base`. */
  private subtreeWorld(out: Float64Array, engine: Engine, s: number, base: number, f: number, mode: Mode): void {
    if (s === 0) {
      this.source.evaluateWorld(out, this.subtree[0], f, mode);
      return;
    }
    engine.timelineOf(this.subtree[s]).evaluate(this.local, f, mode);
    multiplyAffine(out, 0, this.worlds[base + this.subtreeParent[s]], 0, this.local, 0);
  }

  private worldSlot(k: number): Float64Array {
    while (this.worlds.length <= k) this.worlds.push(new Float64Array(16));
    return this.worlds[k];
  }

  private ghostSlot(k: number, mesh: string, world: Float64Array, f: number, current: number, isKey: boolean): Ghost {
    while (this.pool.length <= k) this.pool.push({ mesh: '', world: this.worlds[this.pool.length], color: [0, 0, 0, 0] });
    const ghost = this.pool[k];
    ghost.mesh = mesh;
    ghost.world = world;
    const tint = f < current ? GHOST_BEFORE : GHOST_AFTER;
    const reach = GHOST_SPACING * GHOST_COUNT;
    const near = Math.max(0, 1 - Math.abs(f - current) / (reach + GHOST_SPACING));
    const colour = ghost.color as number[];
    colour[0] = tint[0]; colour[1] = tint[1]; colour[2] = tint[2];
    colour[3] = isKey ? 0.38 : 0.12 + 0.2 * near;
    return ghost;
  }

  /** The selection and its descendants with a parent-in-subtree index, parents first. */
  private refreshSubtree(engine: Engine, node: number): void {
    if (this.subtreeFor.engine === engine && this.subtreeFor.node === node) return;
    this.subtreeFor = { engine, node };
    this.subtree = [node];
    this.subtreeParent = [-1];
    for (let k = 0; k < this.subtree.length && this.subtree.length < MAX_GHOST_NODES; k++) {
      for (const c of engine.childrenOf(this.subtree[k])) {
        if (this.subtree.length >= MAX_GHOST_NODES) break;
        this.subtree.push(c);
        this.subtreeParent.push(k);
      }
    }
  }
}

/** Whether f is one of the (ascending) key frames. */
function isKey(keys: readonly number[], f: number): boolean {
  let lo = 0, hi = keys.length;
  while (lo < hi) {
    const mid = (lo + hi) >>> 1;
    if (keys[mid] < f) lo = mid + 1; else hi = mid;
  }
  return lo < keys.length && keys[lo] === f;
}
