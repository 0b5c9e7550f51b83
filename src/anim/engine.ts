// The animation engine: the frame range and current frame, wrapping steps,
// playback, unkeyed poses, and the update step that recomputes only what
// changed (local then world matrices) and tells listeners which nodes changed
// (the original framework's transformation event).
// Invariants: local(i)/world(i) are stable views into two flat buffers
// (local(i) brings its view up to date first: see below);
// nodes are processed parents-first in a precomputed order (no recursion);
// matrices are affine. update() and the evaluate* methods allocate nothing
// (frames reach the timelines by reference, see FrameRef).
// Playback: a node whose frame is still strictly inside the segment of its
// last evaluation (Timeline.playbackSpan, kept per node until its timeline,
// pose or mode changes) skips the timeline's search and checks; in
// polar-slerp its kernel and world product run fused (kernels.ts
// polarSlerpInto) from the node's record, a copy of the segment's inputs
// made when the span is found, so a frame reads one array in order. Same
// numbers as Timeline.evaluate, bit for bit (tests/anim/playback.test.ts).
// The fused step writes the upper three rows of the world matrix only: every
// matrix the engine holds ends in 0 0 0 1 (the kernels, key copies and
// affine products write it, and a recorded node's matrices were last written
// by them). It leaves the local matrix behind (only a selected object's is
// read per frame) and keeps its fraction: local(i) and the engine's own
// readers of a local matrix make it from the record first (catchUp).
// Idle updates (no frame change, no flag set, no timeline edited anywhere:
// Timeline.edits) return at once.
// Cost: update is a flag check per node plus one kernel and one affine
// product per changed node (~58 ns per animated object in polar-slerp on
// the 2-core test machine, see bench/engine.bench.ts); evaluateAll O(n);
// evaluateWorld O(depth). Memory: three 16-number matrices (local, world,
// pose) and a 38-number playback record per node (about 6.9 MB at 10,000
// nodes) and a few flags, besides the timelines.
import type { Mode } from './mode';
import { type FrameRef, Timeline } from './timeline';
import { copyMatrix, graphOrder, multiplyAffine, sameMatrix } from './graph';
import { LOCAL_ONLY, SLERP_FIELDS, SLERP_FIELDS_B, type Segment, polarSlerpInto, runKernel } from './kernels';
import { STRIDE } from './keys';
import { LINEAR_CURVE } from './ease';
import { bezierEaseAt } from '../math';

/** One animated node: its name, parent index (-1 for a root), timeline and mode override. */
export interface EngineNode {
  name: string;
  parent: number;
  timeline: Timeline;
  /** Null follows the engine's scene-wide mode. */
  mode: Mode | null;
}

/** Frame range (integers, start < end), playback rate and scene-wide mode. */
export interface EngineOptions {
  start: number;
  end: number;
  fps: number;
  mode: Mode;
}

/** Called after update() with the indices whose world matrix changed (parents first). */
export type ChangeListener = (changed: Int32Array) => void;

const scratch = new Float64Array(16);
/** Bound once: each call through an import binding costs a getter call under Node's CommonJS transform. */
const mulAffine = multiplyAffine;
const copy = copyMatrix;
const same = (a: Float64Array, o: number, b: Float64Array) => sameMatrix(a, o, b, 0);
const polarSlerp = polarSlerpInto;
const run = runKernel;
const ease = bezierEaseAt;
/**
 * A node's record in Engine.records: the span's first and last frame and
 * length (0, 1, 2), what polarSlerpInto reads of its first key (at KEY_A) and
 * of its second (at KEY_B), and the fraction of the last fused step (LAST_T).
 */
const KEY_A = 3;
const KEY_B = KEY_A + SLERP_FIELDS;
const LAST_T = KEY_B + SLERP_FIELDS_B;
const RECORD = LAST_T + 1;
/** The segment of the playback path's kernel calls (the timeline's own is module-private there). */
const seg: Segment = { a: 0, b: 0, h: 0, t: 0 };

/** Evaluates a scene graph of timelines frame by frame. */
export class Engine {
  /** Number of nodes. */
  readonly size: number;
  /** Playback rate in frames per second (used by tick). */
  fps: number;
  /** Whether tick() advances the frame. */
  playing = false;
  private startFrame: number;
  private endFrame: number;
  /** The current frame, in an object so hot loops read it without boxing (see FrameRef). */
  private readonly clock: FrameRef = { frame: 0 };
  /** The frame evaluateAll / evaluateWorld are asked for. */
  private readonly probe: FrameRef = { frame: 0 };
  private sceneMode: Mode;
  private readonly nodes: EngineNode[];
  private readonly timelines: Timeline[];
  private readonly modes: (Mode | null)[];
  private readonly parents: Int32Array;
  private readonly order: Int32Array;
  private readonly children: number[][];
  private readonly localBuf: Float64Array;
  private readonly worldBuf: Float64Array;
  private readonly poseBuf: Float64Array;
  private readonly localViews: Float64Array[];
  private readonly worldViews: Float64Array[];
  private readonly posed: Uint8Array;
  private readonly dirty: Uint8Array;
  private readonly worldChanged: Uint8Array;
  private readonly versions: Int32Array;
  private readonly held: Int32Array;
  private readonly changedBuf: Int32Array;
  /**
   * Per node, the segment its last evaluation was inside (Timeline.playbackSpan):
   * first and last frame, length and packed offset at spans[4i..], its ease
   * curve, and its timeline's packed data (null: no span, evaluate in full).
   */
  private readonly spans: Float64Array;
  private readonly spanCurves: Float64Array[];
  private readonly spanData: (Float64Array | null)[];
  /**
   * Per node in polar-slerp with a span (recorded[i] = 1), its record at
   * records[RECORD·i..]: the span's first and last frame and length, then the
   * fields of its two keys that the polar-slerp kernel reads, so the default
   * mode's playback reads one array in order. Copied from the timeline's
   * packed data when the span is found; dropped (recorded[i] = 0) with it.
   */
  private readonly records: Float64Array;
  private readonly recorded: Uint8Array;
  /**
   * 1 where node i's local matrix is behind its world matrix: the fused step
   * writes the world matrix only, and keeps its fraction in the record
   * (LAST_T); local(i) and every reader of the local buffer here make it
   * from the record first (catchUp), with the same numbers.
   */
  private readonly behind: Uint8Array;
  /** changedBuf.subarray(0, count), made once per count: update() returns them without allocating. */
  private readonly changedViews: (Int32Array | null)[];
  /** The empty change list. */
  private readonly noChange: Int32Array;
  private listeners: ChangeListener[] = [];
  private posedCount = 0;
  private frameDirty = false;
  private allDirty = true;
  /** Whether some node's dirty flag may be set (cleared by a full update). */
  private anyDirty = true;
  /** Timeline.edits when the last full update began: an idle update with no edit since returns at once. */
  private seenEdits = -1;

  /** Throws RangeError for a bad parent index, a parent cycle or a bad range. */
  constructor(nodes: readonly EngineNode[], options: EngineOptions) {
    const n = nodes.length;
    this.size = n;
    this.nodes = nodes.map((node) => ({ ...node }));
    this.timelines = nodes.map((node) => node.timeline);
    this.modes = nodes.map((node) => node.mode);
    this.parents = Int32Array.from(nodes, (node) => node.parent);
    ({ order: this.order, children: this.children } = graphOrder(nodes.map((node) => node.parent)));
    checkRange(options.start, options.end);
    this.startFrame = options.start;
    this.endFrame = options.end;
    this.clock.frame = options.start;
    this.fps = options.fps;
    this.sceneMode = options.mode;
    this.localBuf = new Float64Array(16 * n);
    this.worldBuf = new Float64Array(16 * n);
    this.poseBuf = new Float64Array(16 * n);
    this.localViews = nodes.map((_, i) => this.localBuf.subarray(16 * i, 16 * i + 16));
    this.worldViews = nodes.map((_, i) => this.worldBuf.subarray(16 * i, 16 * i + 16));
    this.posed = new Uint8Array(n);
    this.dirty = new Uint8Array(n);
    this.worldChanged = new Uint8Array(n);
    this.versions = Int32Array.from(nodes, (node) => node.timeline.version);
    this.held = new Int32Array(n).fill(-2);
    this.changedBuf = new Int32Array(n);
    this.spans = new Float64Array(4 * n);
    this.spanCurves = new Array<Float64Array>(n).fill(LINEAR_CURVE);
    this.spanData = new Array<Float64Array | null>(n).fill(null);
    this.records = new Float64Array(RECORD * n);
    this.recorded = new Uint8Array(n);
    this.behind = new Uint8Array(n);
    this.changedViews = new Array<Int32Array | null>(n + 1).fill(null);
    this.noChange = this.changedViews[0] = this.changedBuf.subarray(0, 0);
  }

  /** First frame of the range. */
  get start(): number {
    return this.startFrame;
  }

  /** Last frame of the range (inclusive). */
  get end(): number {
    return this.endFrame;
  }

  /** The current (real-valued) frame. */
  get frame(): number {
    return this.clock.frame;
  }

  /** The scene-wide mode. */
  get mode(): Mode {
    return this.sceneMode;
  }

  /** Sets the frame range (integers, start < end); the current frame is kept. */
  setRange(start: number, end: number): void {
    checkRange(start, end);
    this.startFrame = start;
    this.endFrame = end;
  }

  /** Moves to any finite frame (not clamped); clears unkeyed poses when the frame changes. */
  setFrame(frame: number): void {
    if (!Number.isFinite(frame)) throw new RangeError(`frame must be finite, got ${frame}`);
    if (frame === this.clock.frame) return;
    this.clock.frame = frame;
    this.frameDirty = true;
    if (this.posedCount > 0) this.clearPoses();
  }

  /** Steps n frames forward, wrapping past the end to the start (the `]` key). */
  advance(n = 1): void {
    this.setFrame(this.wrap(this.clock.frame + n));
  }

  /** Steps n frames back, wrapping before the start to the end (the `[` key). */
  rewind(n = 1): void {
    this.setFrame(this.wrap(this.clock.frame - n));
  }

  /** While playing, advances by `seconds × fps` frames, wrapping like advance(). */
  tick(seconds: number): void {
    if (this.playing && seconds > 0) this.setFrame(this.wrap(this.clock.frame + seconds * this.fps));
  }

  /** Maps a frame into [start, end + 1): one period of end - start + 1 frames. */
  wrap(frame: number): number {
    const count = this.endFrame - this.startFrame + 1;
    const offset = frame - this.startFrame;
    return this.startFrame + (offset - count * Math.floor(offset / count));
  }

  /** Sets the scene-wide mode; nodes without their own mode re-evaluate. */
  setMode(mode: Mode): void {
    if (mode === this.sceneMode) return;
    this.sceneMode = mode;
    for (let i = 0; i < this.size; i++) if (this.modes[i] === null) this.markDirty(i);
  }

  /** Sets one node's mode override (null follows the scene). */
  setNodeMode(i: number, mode: Mode | null): void {
    this.nodes[i].mode = mode;
    this.modes[i] = mode;
    this.markDirty(i);
  }

  /** The mode node i is evaluated in. */
  modeOf(i: number): Mode {
    return this.modes[i] ?? this.sceneMode;
  }

  /** Holds node i at an unkeyed local matrix until the frame changes or its keys change. */
  setPose(i: number, m: ArrayLike<number>): void {
    this.poseBuf.set(m, 16 * i);
    if (!this.posed[i]) this.posedCount++;
    this.posed[i] = 1;
    this.markDirty(i);
  }

  /** Whether node i currently holds an unkeyed pose. */
  isPosed(i: number): boolean {
    return this.posed[i] === 1;
  }

  /** Node i's unkeyed pose (a live view), or null when it holds none. */
  poseOf(i: number): Float64Array | null {
    return this.posed[i] === 1 ? this.poseBuf.subarray(16 * i, 16 * i + 16) : null;
  }

  /** Marks node i for re-evaluation (its timeline changed); drops its pose. */
  invalidate(i: number): void {
    this.dropPose(i);
    this.markDirty(i);
  }

  /** Subscribes to changes; returns the unsubscribe function. */
  onChange(listener: ChangeListener): () => void {
    this.listeners = [...this.listeners, listener];
    return () => {
      this.listeners = this.listeners.filter((l) => l !== listener);
    };
  }

  /**
   * Recomputes what changed since the last update: all animated nodes after a
   * frame change, plus posed, re-moded or edited nodes, then the world matrices
   * of those and their descendants. Returns (and reports to listeners) the
   * indices whose matrices changed, parents first. The array is a view that
   * later updates overwrite; copy it to keep it.
   */
  update(): Int32Array {
    // Idle (no frame change, flag or edit of any timeline since the last pass): nothing can have changed.
    if (!this.frameDirty && !this.anyDirty && !this.allDirty && Timeline.edits === this.seenEdits) return this.noChange;
    // Without an edit of any timeline since the last pass, no version can differ from the one it saw.
    const edited = Timeline.edits !== this.seenEdits;
    this.seenEdits = Timeline.edits;
    const changed = this.changedBuf;
    // Fields read once into locals: the loop makes calls, after which V8 would load each field again.
    const { order, parents, timelines, versions, dirty, held, modes, localViews, worldBuf, localBuf, worldChanged, clock, spans, spanCurves, spanData, records, recorded, behind } = this;
    const frame = clock.frame;
    const n = this.size;
    const sceneMode = this.sceneMode;
    const frameDirty = this.frameDirty;
    const allDirty = this.allDirty;
    let count = 0;
    for (let k = 0; k < n; k++) {
      const i = order[k];
      const p = parents[i];
      let moved: boolean;
      if (allDirty || dirty[i] === 1 || (edited && timelines[i].version !== versions[i])) moved = this.refreshLocal(i);
      else if (!frameDirty) moved = false;
      else if (recorded[i] === 1 && frame > records[RECORD * i] && frame < records[RECORD * i + 1]) {
        // The default mode, still inside the span: kernel and world product in one pass from the node's record
        // (held[i] is already -1; polar-slerp's overshoot kernel is itself).
        const r = RECORD * i;
        seg.a = r + KEY_A;
        seg.b = r + KEY_B;
        seg.t = (frame - records[r]) / records[r + 2];
        const curve = spanCurves[i];
        if (curve !== LINEAR_CURVE) ease(seg, curve, 0);
        polarSlerp(worldBuf, 16 * i, p < 0 ? -1 : 16 * p, records, seg);
        records[r + LAST_T] = seg.t;
        behind[i] = 1;
        worldChanged[i] = 1;
        changed[count++] = i;
        continue;
      } else {
        const timeline = timelines[i];
        const mode = modes[i] ?? sceneMode;
        const d = spanData[i];
        const s = 4 * i;
        if (d !== null && frame > spans[s] && frame < spans[s + 1] && mode !== 'step') {
          // Still inside the segment of the last evaluation: evaluateAt's steps without its search and checks.
          seg.a = spans[s + 3] | 0; // an integer: a double here would turn every Segment's field into a double
          seg.b = seg.a + STRIDE;
          seg.h = spans[s + 2];
          seg.t = (frame - spans[s]) / seg.h;
          const curve = spanCurves[i];
          let over = false;
          if (curve !== LINEAR_CURVE) {
            ease(seg, curve, 0);
            over = !(seg.t >= 0 && seg.t <= 1);
          }
          held[i] = -1;
          run(localViews[i], d, seg, mode, over); // never behind here: a recorded node inside its span took the fused step
          moved = true;
        } else if (timeline.size < 2) moved = false;
        else {
          // A frame change (the playback path): evaluate in place; the same key held before and after means no change.
          behind[i] = 0;
          timeline.evaluateAt(localViews[i], clock, mode);
          const key = timeline.heldKey;
          moved = !(key >= 0 && key === held[i]);
          held[i] = key;
          const data = (spanData[i] = timeline.playbackSpan(spans, s, spanCurves, i));
          if (data !== null && mode === 'polar-slerp') this.record(i, data);
          else recorded[i] = 0;
        }
      }
      if (moved || (p >= 0 && worldChanged[p] === 1)) {
        if (behind[i] === 1) this.catchUp(i);
        if (p < 0) copy(worldBuf, 16 * i, localBuf, 16 * i);
        else mulAffine(worldBuf, 16 * i, worldBuf, 16 * p, localBuf, 16 * i);
        worldChanged[i] = 1;
        changed[count++] = i;
      } else worldChanged[i] = 0;
    }
    this.frameDirty = false;
    this.allDirty = false;
    this.anyDirty = false;
    const list = this.changedViews[count] ?? (this.changedViews[count] = changed.subarray(0, count));
    if (count > 0) {
      const listeners = this.listeners;
      for (let k = 0; k < listeners.length; k++) listeners[k](list);
    }
    return list;
  }

  /** Node i's local matrix after the last update (a view, up to date when this returns; do not write). */
  local(i: number): Float64Array {
    if (this.behind[i] === 1) this.catchUp(i);
    return this.localViews[i];
  }

  /** Node i's world matrix after the last update (a live view; do not write). */
  world(i: number): Float64Array {
    return this.worldViews[i];
  }

  /** Node i's parent index, or -1. */
  parentOf(i: number): number {
    return this.parents[i];
  }

  /** Node i's children, in index order. */
  childrenOf(i: number): readonly number[] {
    return this.children[i];
  }

  /** Node i's name. */
  nameOf(i: number): string {
    return this.nodes[i].name;
  }

  /** Node i's timeline. */
  timelineOf(i: number): Timeline {
    return this.nodes[i].timeline;
  }

  /** Index of the node with this name, or -1. */
  indexOf(name: string): number {
    return this.nodes.findIndex((node) => node.name === name);
  }

  /**
   * Evaluates every node at `frame` from its timeline (ignoring poses and the
   * engine's state) into flat buffers of 16 numbers per node; `mode` overrides
   * every node's mode. outWorld may be omitted.
   */
  evaluateAll(frame: number, outLocal: Float64Array, outWorld?: Float64Array, mode?: Mode): void {
    this.probe.frame = frame;
    for (let i = 0; i < this.size; i++) {
      this.timelines[i].evaluateAt(scratch, this.probe, mode ?? this.modeOf(i));
      copy(outLocal, 16 * i, scratch, 0);
    }
    if (!outWorld) return;
    for (let k = 0; k < this.size; k++) {
      const i = this.order[k];
      const p = this.parents[i];
      if (p < 0) copy(outWorld, 16 * i, outLocal, 16 * i);
      else mulAffine(outWorld, 16 * i, outWorld, 16 * p, outLocal, 16 * i);
    }
  }

  /** Writes node i's world matrix at `frame` (timelines only, no poses) into out; O(depth). */
  evaluateWorld(out: Float64Array, i: number, frame: number, mode?: Mode): Float64Array {
    this.probe.frame = frame;
    this.timelines[i].evaluateAt(out, this.probe, mode ?? this.modeOf(i));
    for (let p = this.parents[i]; p >= 0; p = this.parents[p]) {
      this.timelines[p].evaluateAt(scratch, this.probe, mode ?? this.modeOf(p));
      mulAffine(out, 0, scratch, 0, out, 0);
    }
    return out;
  }

  /**
   * Re-evaluates node i's local matrix after its keys, pose or mode changed
   * (or on the first update); returns whether the matrix changed. Rare, so
   * it compares: an edit which changes nothing reports nothing.
   */
  private refreshLocal(i: number): boolean {
    const timeline = this.timelines[i];
    this.spanData[i] = null;
    this.recorded[i] = 0;
    if (timeline.version !== this.versions[i]) {
      this.versions[i] = timeline.version;
      this.dropPose(i);
    }
    this.dirty[i] = 0;
    if (this.posed[i]) copy(scratch, 0, this.poseBuf, 16 * i);
    else timeline.evaluateAt(scratch, this.clock, this.modes[i] ?? this.sceneMode);
    this.held[i] = this.posed[i] ? -2 : timeline.heldKey;
    if (this.behind[i] === 1) this.catchUp(i);
    if (!this.allDirty && same(this.localBuf, 16 * i, scratch)) return false;
    copy(this.localBuf, 16 * i, scratch, 0);
    return true;
  }

  /** Fills node i's record from its span (spans[4i..]) and the timeline's packed data; marks it recorded. */
  private record(i: number, d: Float64Array): void {
    const r = RECORD * i;
    const s = 4 * i;
    const a = this.spans[s + 3] | 0;
    const records = this.records;
    records[r] = this.spans[s];
    records[r + 1] = this.spans[s + 1];
    records[r + 2] = this.spans[s + 2];
    for (let k = 0; k < SLERP_FIELDS; k++) records[r + KEY_A + k] = d[a + k];
    for (let k = 0; k < SLERP_FIELDS_B; k++) records[r + KEY_B + k] = d[a + STRIDE + k];
    this.recorded[i] = 1;
  }

  /** Makes node i's local matrix from its record and last fraction (what the fused step left out). */
  private catchUp(i: number): void {
    const r = RECORD * i;
    seg.a = r + KEY_A;
    seg.b = r + KEY_B;
    seg.t = this.records[r + LAST_T];
    polarSlerp(this.localBuf, 16 * i, LOCAL_ONLY, this.records, seg);
    this.behind[i] = 0;
  }

  private dropPose(i: number): void {
    if (!this.posed[i]) return;
    this.posed[i] = 0;
    this.posedCount--;
    this.markDirty(i);
  }

  /** Flags node i for the next update's refresh (and that update for a full pass). */
  private markDirty(i: number): void {
    this.dirty[i] = 1;
    this.anyDirty = true;
  }

  private clearPoses(): void {
    for (let i = 0; i < this.size && this.posedCount > 0; i++) this.dropPose(i);
  }
}

function checkRange(start: number, end: number): void {
  if (!Number.isInteger(start) || !Number.isInteger(end) || !(start < end)) {
    throw new RangeError(`the frame range needs integers start < end, got ${start}..${end}`);
  }
}
