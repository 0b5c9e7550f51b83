// What "frame selected", "frame all" and the compare view fit into the view:
// the world box of a set of objects over the whole animation (so the subject
// stays in view while it plays), and the camera rig moved to fit that box's
// bounding sphere for a pane's aspect, keeping the view direction.
// Invariants: an object contributes its mesh's box (computed once per mesh
// from its vertex arrays) under its world matrix at each sampled frame, in
// each mode asked for, and under the live engine (poses included); objects
// without a mesh contribute nothing but their descendants do; a set with no
// mesh at all frames the objects' origins. At most MAX_SAMPLES frames are
// sampled, evenly over start..end with both ends.
// Cost: O(samples × modes × objects) matrix products per framing (a key
// press or a layout change), plus O(vertices) the first time a mesh is seen.
import type { Engine, Mode } from '../../anim';
import type { Scene } from '../../scene';
import type { MeshData } from '../../render/mesh';
import { boxOfPositions, boxSphere, emptyBox, isEmptyBox, resetBox, unionTransformedBox } from '../../render/framing';
import type { CameraRig } from './camerarig';

/** Most frames one framing samples. */
export const MAX_SAMPLES = 240;

const boxes = new WeakMap<MeshData, Float64Array>();

/** The object-space box of a mesh, computed once per mesh. */
export function meshBox(mesh: MeshData): Float64Array {
  let box = boxes.get(mesh);
  if (!box) {
    box = boxOfPositions(new Float64Array(6), mesh.positions);
    boxes.set(mesh, box);
  }
  return box;
}

/** Object i and all its descendants. */
export function subtree(engine: Engine, i: number): number[] {
  const out = [i];
  for (let k = 0; k < out.length; k++) out.push(...engine.childrenOf(out[k]));
  return out;
}

/** Objects whose world matrix can change over time (they or an ancestor have two or more keys); all objects when none does. */
export function animatedObjects(engine: Engine): number[] {
  const out: number[] = [];
  for (let i = 0; i < engine.size; i++) {
    let p = i;
    while (p >= 0 && engine.timelineOf(p).size < 2) p = engine.parentOf(p);
    if (p >= 0) out.push(i);
  }
  return out.length > 0 ? out : Array.from({ length: engine.size }, (_, i) => i);
}

/** Integer frames from start to end (both included), at most `max` of them, evenly spread. */
export function sampleFrames(start: number, end: number, max = MAX_SAMPLES): number[] {
  const n = Math.max(0, Math.round(end) - Math.round(start));
  const count = Math.min(n, Math.max(1, max - 1));
  const out: number[] = [];
  for (let k = 0; k <= count; k++) out.push(Math.round(start + (n * k) / Math.max(1, count)));
  return out;
}

/**
 * The world box of `nodes` over the animation: at every sampled frame under
 * each of `modes` (null: each object's own mode), plus the engine's live
 * worlds. Writes out and returns it.
 */
export function animationBox(
  out: Float64Array, engine: Engine, scene: Scene, meshes: ReadonlyMap<string, MeshData>,
  nodes: readonly number[], modes: readonly (Mode | null)[],
): Float64Array {
  resetBox(out);
  const local = new Float64Array(16 * engine.size), world = new Float64Array(16 * engine.size);
  const meshOf = nodes.map((i) => {
    const mesh = scene.objects[i].mesh;
    const data = mesh === null ? undefined : meshes.get(mesh);
    return data ? meshBox(data) : null;
  });
  const anyMesh = meshOf.some((b) => b !== null);
  const point = new Float64Array(6); // a point box at the origin
  const add = (buf: Float64Array, k: number, offset: number) => {
    const box = anyMesh ? meshOf[k] : point;
    if (box) unionTransformedBox(out, box, buf, offset);
  };
  for (const frame of sampleFrames(engine.start, engine.end)) {
    for (const mode of modes) {
      engine.evaluateAll(frame, local, world, mode ?? undefined);
      nodes.forEach((i, k) => add(world, k, 16 * i));
    }
  }
  nodes.forEach((i, k) => add(engine.world(i), k, 0));
  return out;
}

/**
 * Moves the rig so the bounding sphere of `box` fits a pane of `aspect`
 * (width / height), keeping the view direction. An empty box does nothing
 * and returns false; a box of one point gets a sphere of radius 1.
 */
export function frameBox(rig: CameraRig, box: Float64Array, aspect: number): boolean {
  if (isEmptyBox(box)) return false;
  const center = new Float64Array(3);
  const r = boxSphere(center, box);
  rig.frameSphere(center, r > 1e-6 ? r : 1, aspect);
  return true;
}

/** The world box `nodes` sweep over the animation, or an empty box; a convenience over animationBox. */
export function subjectBox(
  engine: Engine, scene: Scene, meshes: ReadonlyMap<string, MeshData>, nodes: readonly number[], modes: readonly (Mode | null)[] = [null],
): Float64Array {
  return nodes.length === 0 ? emptyBox() : animationBox(emptyBox(), engine, scene, meshes, nodes, modes);
}
