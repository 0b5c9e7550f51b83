// serializeScene: the canonical version 1 text of a scene. Keys are written
// in one fixed order, every optional field explicitly, keyframes sorted by
// frame, numbers in their shortest round-trip form (-0 kept as -0), two-space
// indentation with each matrix, colour and keyframe on one line, and a
// trailing newline.
// Invariants: parseScene(serializeScene(s)) describes the same scene as s
// (for a scene satisfying model.ts's invariants), and serialising that again
// gives identical bytes. Cost: O(scene size).
import type { Camera, Light, Material, MeshDecl, Scene, SceneObject } from './model';
import { FORMAT, SUPPORTED_VERSIONS } from './model';

/** Writes the scene as canonical version 1 JSON text. */
export function serializeScene(scene: Scene): string {
  const t = scene.timeline;
  const lines = [
    '{',
    `  "format": ${str(FORMAT)},`,
    `  "version": ${SUPPORTED_VERSIONS[SUPPORTED_VERSIONS.length - 1]},`,
    `  "name": ${str(scene.name)},`,
    `  "timeline": { "fps": ${num(t.fps)}, "start": ${num(t.start)}, "end": ${num(t.end)}, "interpolation": ${str(t.interpolation)} },`,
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

function mesh(m: MeshDecl): string {
  return m.obj !== null ? `{ "name": ${str(m.name)}, "obj": ${str(m.obj)} }` : `{ "name": ${str(m.name)}, "primitive": ${str(m.primitive)} }`;
}

function material(m: Material): string {
  return `{ "name": ${str(m.name)}, "color": ${numbers(m.color)}, "shininess": ${num(m.shininess)} }`;
}

function object(o: SceneObject): string {
  const keys = o.timeline.frames().map((f) => `{ "frame": ${num(f)}, "matrix": ${numbers(o.timeline.matrixAt(f) as Float64Array)} }`);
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
