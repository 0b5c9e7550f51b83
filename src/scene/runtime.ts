// Bridges from the scene model to the rest of the studio: an Engine over the
// scene's objects, a deep copy of a scene (for undo snapshots and the
// compare view), and the resolution of an object's mesh name.
// Invariants: engine node i is scene.objects[i]; the engine shares the
// objects' Timeline instances (edit a timeline, and the engine sees its new
// version on the next update). Cost: O(objects) (+ OBJ parsing in resolveMesh).
import { Engine } from '../anim/engine';
import { Timeline } from '../anim/timeline';
import { type Primitive, type Scene, type SceneTimeline, BUILTIN_MESHES } from './model';
import { type MeshData, parseObj } from './obj';

/**
 * Builds the engine for a scene, node order = scene.objects order. Throws
 * RangeError only for a scene that breaks model.ts's invariants (unknown
 * parent, cycle, bad range); a scene from parseScene never does.
 */
export function createEngine(scene: Scene): Engine {
  const index = new Map<string, number>();
  scene.objects.forEach((o, i) => index.set(o.name, i));
  const nodes = scene.objects.map((o) => ({
    name: o.name,
    parent: o.parent === null ? -1 : (index.get(o.parent) ?? -2),
    timeline: o.timeline,
    mode: o.interpolation,
  }));
  const t = scene.timeline;
  return new Engine(nodes, { start: t.start, end: t.end, fps: t.fps, mode: t.interpolation });
}

/** A deep copy: new arrays, matrices and timelines (same keys); shares nothing mutable. */
export function cloneScene(scene: Scene): Scene {
  return {
    name: scene.name,
    timeline: cloneSceneTimeline(scene.timeline),
    background: [...scene.background],
    meshes: scene.meshes.map((m) => ({ ...m })),
    materials: scene.materials.map((m) => ({ ...m, color: [...m.color] })),
    objects: scene.objects.map((o) => ({
      ...o,
      matrix: new Float64Array(o.matrix),
      timeline: cloneTimeline(o.timeline),
    })),
    cameras: scene.cameras.map((c) => ({ ...c, matrix: new Float64Array(c.matrix) })),
    lights: scene.lights.map((l) => ({ ...l, position: [...l.position], color: [...l.color] })),
  };
}

/** A new Timeline holding the same keys (matrices and eases). */
export function cloneTimeline(timeline: Timeline): Timeline {
  return new Timeline(timeline.keys());
}

/** A copy of the scene's timeline settings (the play range array copied too). */
function cloneSceneTimeline(t: SceneTimeline): SceneTimeline {
  const copy = { ...t };
  if (t.playRange) copy.playRange = [t.playRange[0], t.playRange[1]];
  return copy;
}

/** Where a mesh name's geometry comes from: a primitive to generate, or parsed OBJ data. */
export type MeshSource = { kind: 'primitive'; primitive: Primitive } | { kind: 'obj'; data: MeshData };

/** Resolves a mesh name (declared meshes first, then built-ins), or null when unknown or the OBJ is bad. */
export function resolveMesh(scene: Scene, name: string): MeshSource | null {
  const decl = scene.meshes.find((m) => m.name === name);
  if (decl?.primitive) return { kind: 'primitive', primitive: decl.primitive };
  if (decl?.obj != null) {
    const parsed = parseObj(decl.obj);
    return parsed.ok ? { kind: 'obj', data: parsed.mesh } : null;
  }
  const builtin = BUILTIN_MESHES.find((b) => b === name);
  return builtin ? { kind: 'primitive', primitive: builtin.toLowerCase() as Primitive } : null;
}
