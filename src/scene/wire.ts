// A parsed scene in a form that crosses a worker boundary cheaply: every
// key's frame, matrix and packed data in a few typed arrays (the matrices
// and data in blocks of whole objects; transferred, not copied), the rest
// as small plain records (structured-cloned). The scene
// parse worker sends it; the page rebuilds the Scene, timelines in slices.
// Invariants: fromWire(toWire(s)) holds the same keys (eases included), fields
// and order as s, and its timelines evaluate bit for bit as s's (a wire
// without tangents, `tangents: false`, gets them filled in when needed);
// toWire never reads a Timeline's internals, only its public API; the typed
// arrays of a wire are owned by whoever receives them (transfer list).
// The worker's reply is built in reply.ts (parseReply).
// Cost: O(keys) both ways; rebuilding runs in slices so the caller can yield.
import type { Ease } from '../anim/ease';
import { STRIDE } from '../anim/keys';
import { Timeline } from '../anim/timeline';
import type { Scene, SceneObject } from './model';

/** An object without its timeline (which travels in the wire's arrays). */
export type WireObject = Omit<SceneObject, 'timeline'>;

/**
 * Keys first .. first + count - 1, each key's matrix and packed data: the
 * sender may split the keys into several blocks (the parse worker fills
 * blocks as a file arrives), never an object's keys.
 */
export interface KeyBlock {
  readonly first: number;
  readonly count: number;
  /** 16 numbers per key, column-major (key k at 16 * (k - first)). */
  readonly matrices: Float64Array;
  /** Every key's packed data (anim/keys.ts layout, STRIDE numbers per key), computed by the sender. */
  readonly data: Float64Array;
  /**
   * Per key, 1 where the packing negated its quaternion to align it with the
   * previous key's (Timeline.packedFlips): with it an adopted timeline's
   * first edit re-decomposes only the keys it changed.
   */
  readonly flips: Uint8Array;
}

/** A Scene with every timeline packed into typed arrays. */
export interface SceneWire {
  readonly scene: Omit<Scene, 'objects'> & { objects: WireObject[] };
  /** Object i's keys are keyStart[i] .. keyStart[i + 1] - 1. */
  readonly keyStart: Int32Array;
  readonly keyFrames: Int32Array;
  /** Every key's ease, or null when every key is linear (the common case costs nothing). */
  readonly keyEases: Ease[] | null;
  /** The keys' matrices and packed data, blocks in key order covering every key. */
  readonly keyBlocks: KeyBlock[];
  /**
   * false: the packed data leaves out the Catmull-Rom and squad fields
   * (anim/keys.ts packKeys' `tangents`; the parse worker's fast path), which
   * each timeline fills in when first evaluated in catmull-rom. Absent: the
   * data holds every field.
   */
  readonly tangents?: false;
}

/** The buffers of a wire to hand to postMessage. */
export function wireTransfer(wire: SceneWire): ArrayBuffer[] {
  const out = [wire.keyStart.buffer, wire.keyFrames.buffer];
  for (const b of wire.keyBlocks) out.push(b.matrices.buffer, b.data.buffer, b.flips.buffer);
  return out as ArrayBuffer[];
}

/** Packs a scene; `transfer` lists the buffers to hand to postMessage. */
export function toWire(scene: Scene): { wire: SceneWire; transfer: ArrayBuffer[] } {
  const n = scene.objects.length;
  const keyStart = new Int32Array(n + 1);
  for (let i = 0; i < n; i++) keyStart[i + 1] = keyStart[i] + scene.objects[i].timeline.size;
  const total = keyStart[n];
  const keyFrames = new Int32Array(total);
  const keyMatrices = new Float64Array(16 * total);
  const keyData = new Float64Array(STRIDE * total);
  const keyFlips = new Uint8Array(total);
  const objects: WireObject[] = new Array(n);
  const eased = scene.objects.some((o) => o.timeline.eased);
  const keyEases: Ease[] | null = eased ? new Array<Ease>(total) : null;
  for (let i = 0; i < n; i++) {
    const { timeline, ...rest } = scene.objects[i];
    objects[i] = rest;
    let k = keyStart[i];
    keyData.set(timeline.packedData(), STRIDE * k);
    keyFlips.set(timeline.packedFlips(), k);
    for (const key of timeline.keys()) {
      keyFrames[k] = key.frame;
      keyMatrices.set(key.matrix, 16 * k);
      if (keyEases) keyEases[k] = key.ease;
      k++;
    }
  }
  const wire: SceneWire = { scene: { ...scene, objects }, keyStart, keyFrames, keyEases, keyBlocks: [{ first: 0, count: total, matrices: keyMatrices, data: keyData, flips: keyFlips }] };
  return { wire, transfer: wireTransfer(wire) };
}

/**
 * Rebuilds the scene from a wire in slices of `slice` objects, awaiting
 * `pause()` between slices (to keep the page responsive). The timelines
 * adopt views of the wire's arrays, packed data included, so nothing is
 * copied or decomposed again here.
 */
export async function fromWire(wire: SceneWire, pause: () => Promise<void>, slice = 500): Promise<Scene> {
  const { keyStart, keyFrames, keyEases, keyBlocks } = wire;
  const tangents = wire.tangents !== false;
  const objects = wire.scene.objects;
  const out: SceneObject[] = new Array(objects.length);
  let block = 0;
  for (let first = 0; first < objects.length; first += slice) {
    if (first > 0) await pause();
    const last = Math.min(objects.length, first + slice);
    for (let i = first; i < last; i++) {
      const a = keyStart[i], b = keyStart[i + 1];
      while (a >= keyBlocks[block].first + keyBlocks[block].count) block++;
      const { matrices: m, data, flips, first: base } = keyBlocks[block];
      const frames: number[] = new Array(b - a);
      const matrices: Float64Array[] = new Array(b - a);
      const eases: Ease[] = new Array(b - a);
      for (let k = a; k < b; k++) {
        frames[k - a] = keyFrames[k];
        matrices[k - a] = m.subarray(16 * (k - base), 16 * (k - base) + 16);
        eases[k - a] = keyEases ? keyEases[k] : 'linear';
      }
      out[i] = { ...objects[i], timeline: Timeline.adopt(frames, matrices, eases, data.subarray(STRIDE * (a - base), STRIDE * (b - base)), flips.subarray(a - base, b - base), tangents) };
    }
  }
  return { ...wire.scene, objects: out };
}
