// serializeScene: the canonical text of a scene. Version 1 when the scene
// uses no version 2 field (every key linear, loop "loop", speed 1, no play
// range), so version 1 files re-save byte for byte; version 2 otherwise.
// Keys are written in one fixed order, every optional field explicitly
// (version 2 adds "loop" and "speed" after "interpolation", then "playRange"
// when set; a key's "ease" after its matrix unless linear), keyframes sorted
// by frame, numbers in their shortest round-trip form (-0 kept as -0),
// two-space indentation with each matrix, colour and keyframe on one line,
// and a trailing newline.
// Invariants: parseScene(serializeScene(s)) describes the same scene as s
// (for a scene satisfying model.ts's invariants), and serialising that again
// gives identical bytes. Cost: O(scene size).
import type { Ease } from '../anim/ease';
import type { Camera, Light, Material, MeshDecl, Scene, SceneObject, SceneTimeline } from './model';
import { FORMAT } from './model';

/** The file version a scene saves as: 2 when it uses a version 2 field (design.md 3.6), else 1. */
export function sceneVersion(scene: Scene): 1 | 2 {
  const t = scene.timeline;
  const timing = (t.loop ?? 'loop') !== 'loop' || (t.speed ?? 1) !== 1 || (t.playRange ?? null) !== null;
  return timing || scene.objects.some((o) => o.timeline.eased) ? 2 : 1;
}

/** Writes the scene as canonical JSON text (version 1 or 2, see sceneVersion). */
export function serializeScene(scene: Scene): string {
  const version = sceneVersion(scene);
  const lines = [
    '{',
    `  "format": ${str(FORMAT)},`,
    `  "version": ${version},`,
    `  "name": ${str(scene.name)},`,
    `  "timeline": ${timeline(scene.timeline, version)},`,
    `  "background": ${numbers(scene.background)},`,
    `  "meshes": ${list(scene.meshes.map(mesh), '  ')},`,
    `  "materials": ${list(scene.materials.map(material), '  ')},`,
    `  "objects": ${list(scene.objects.map(object), '  ')},`,
    `  "cameras": ${list(scene.cameras.map(camera), '  ')},`,
    `  "lights": ${list(scene.lights.map(light), '  ')}`,
    '}',
  ];
  return lines.join('\n') + '\n';
}

/** A number as JSON, shortest round-trip form; -0 stays -0. */
export function num(x: number): string {
  return Object.is(x, -0) ? '-0' : String(x);
}

function str(s: string | null): string {
  return s === null ? 'null' : JSON.stringify(s);
}

function numbers(values: ArrayLike<number>): string {
  return `[${Array.from(values, num).join(', ')}]`;
}

/** Items (already text, possibly multi-line) as a JSON array indented under `indent`. */
function list(items: string[], indent: string): string {
  if (items.length === 0) return '[]';
  const inner = indent + '  ';
  return `[\n${items.map((item) => inner + item.split('\n').join('\n' + inner)).join(',\n')}\n${indent}]`;
}

function timeline(t: SceneTimeline, version: number): string {
  const fields = [`"fps": ${num(t.fps)}`, `"start": ${num(t.start)}`, `"end": ${num(t.end)}`, `"interpolation": ${str(t.interpolation)}`];
  if (version >= 2) {
    fields.push(`"loop": ${str(t.loop ?? 'loop')}`, `"speed": ${num(t.speed ?? 1)}`);
    if (t.playRange) fields.push(`"playRange": ${numbers(t.playRange)}`);
  }
  return `{ ${fields.join(', ')} }`;
}

function ease(e: Ease): string {
  return typeof e === 'string' ? str(e) : numbers(e);
}

function mesh(m: MeshDecl): string {
  return m.obj !== null ? `{ "name": ${str(m.name)}, "obj": ${str(m.obj)} }` : `{ "name": ${str(m.name)}, "primitive": ${str(m.primitive)} }`;
}

function material(m: Material): string {
  return `{ "name": ${str(m.name)}, "color": ${numbers(m.color)}, "shininess": ${num(m.shininess)} }`;
}

function object(o: SceneObject): string {
  const keys = o.timeline.keys().map((k) => {
    const eased = k.ease === 'linear' ? '' : `, "ease": ${ease(k.ease)}`;
    return `{ "frame": ${num(k.frame)}, "matrix": ${numbers(k.matrix)}${eased} }`;
  });
  return [
    '{',
    `  "name": ${str(o.name)},`,
    `  "parent": ${str(o.parent)},`,
    `  "mesh": ${str(o.mesh)},`,
    `  "material": ${str(o.material)},`,
    `  "matrix": ${numbers(o.matrix)},`,
    `  "keyframes": ${list(keys, '  ')},`,
    `  "interpolation": ${str(o.interpolation)}`,
    '}',
  ].join('\n');
}

function camera(c: Camera): string {
  return `{ "name": ${str(c.name)}, "matrix": ${numbers(c.matrix)}, "fovY": ${num(c.fovY)}, "near": ${num(c.near)}, "far": ${num(c.far)} }`;
}

function light(l: Light): string {
  return `{ "name": ${str(l.name)}, "position": ${numbers(l.position)}, "color": ${numbers(l.color)}, "intensity": ${num(l.intensity)} }`;
}
