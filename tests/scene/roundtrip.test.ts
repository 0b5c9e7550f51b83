// Canonical save: random valid scenes survive save -> load losslessly and
// re-save to identical bytes; random damage to valid files only ever yields
// a validation result, never an exception.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { MODES } from '../../src/anim';
import { BUILTIN_MESHES, PRIMITIVES, type Scene, cloneScene, parseScene, serializeScene } from '../../src/scene';
import { base } from './fixtures';

const finite = fc.double({ noNaN: true, noDefaultInfinity: true });
const unit = fc.double({ min: 0, max: 1, noNaN: true });
const color = fc.tuple(unit, unit, unit);
const affine = fc.array(finite, { minLength: 12, maxLength: 12 }).map((v) => [
  v[0], v[1], v[2], 0, v[3], v[4], v[5], 0, v[6], v[7], v[8], 0, v[9], v[10], v[11], 1,
]);
const name = fc.string({ minLength: 1, maxLength: 8, unit: 'grapheme' });
const mode = fc.constantFrom(...MODES);

/** A random valid scene document (plain JSON value). */
const sceneDoc = fc
  .record({
    names: fc.uniqueArray(name, { maxLength: 6 }),
    meshNames: fc.uniqueArray(name, { maxLength: 2 }),
    materialNames: fc.uniqueArray(name, { maxLength: 2 }),
    start: fc.integer({ min: -50, max: 50 }),
    length: fc.integer({ min: 1, max: 200 }),
    fps: fc.double({ min: 0.5, max: 240, noNaN: true }),
    mode,
    background: color,
    seed: fc.array(fc.nat(), { minLength: 64, maxLength: 64 }),
    matrices: fc.array(affine, { minLength: 40, maxLength: 40 }),
    frames: fc.array(fc.uniqueArray(fc.integer({ min: -100, max: 300 }), { maxLength: 5 }), { minLength: 6, maxLength: 6 }),
    colors: fc.array(color, { minLength: 4, maxLength: 4 }),
    obj: fc.boolean(),
  })
  .map((r) => {
    let n = 0;
    const pick = (k: number) => r.seed[n++ % r.seed.length] % k;
    const matrix = () => r.matrices[n++ % r.matrices.length];
    const meshes = r.meshNames.map((m, i) => (r.obj && i === 0
      ? { name: m, obj: 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' }
      : { name: m, primitive: PRIMITIVES[pick(PRIMITIVES.length)] }));
    const meshChoices = [null, ...BUILTIN_MESHES, ...r.meshNames];
    const order = r.names.map((_, i) => i).sort((a, b) => r.seed[a] - r.seed[b]);
    const objects = order.map((i) => ({
      name: r.names[i],
      parent: i > 0 && pick(3) > 0 ? r.names[pick(i)] : null,
      mesh: meshChoices[pick(meshChoices.length)],
      material: r.materialNames.length > 0 && pick(2) ? r.materialNames[pick(r.materialNames.length)] : null,
      matrix: matrix(),
      keyframes: r.frames[i].map((frame) => ({ frame, matrix: matrix() })),
      interpolation: pick(2) ? MODES[pick(MODES.length)] : null,
    }));
    return {
      format: 'inbetween-scene', version: 1, name: r.names[0] ?? 'empty',
      timeline: { fps: r.fps, start: r.start, end: r.start + r.length, interpolation: r.mode },
      background: r.background,
      meshes,
      materials: r.materialNames.map((m, i) => ({ name: m, color: r.colors[i], shininess: pick(200) })),
      objects,
      cameras: [{ name: 'Cam', matrix: matrix(), fovY: 1 + pick(170), near: 0.5, far: 0.5 + 1 + pick(1000) }],
      lights: [{ name: 'L', position: [1, -2, 3.5], color: r.colors[3], intensity: pick(5) }],
    };
  });

/** The scene as plain data, timelines as (frame, matrix) lists. */
function snapshot(scene: Scene): unknown {
  return {
    ...scene,
    objects: scene.objects.map((o) => ({
      ...o,
      matrix: Array.from(o.matrix),
      timeline: o.timeline.frames().map((f) => [f, Array.from(o.timeline.matrixAt(f) as Float64Array)]),
    })),
    cameras: scene.cameras.map((c) => ({ ...c, matrix: Array.from(c.matrix) })),
  };
}

function load(text: string): Scene {
  const r = parseScene(text, 'gen.json');
  if (!r.ok) throw new Error(r.errors.map((e) => `${e.path}: ${e.message}`).join('\n'));
  return r.scene;
}

describe('canonical save', () => {
  it('load -> save -> load is lossless and re-saving gives identical bytes', () => {
    fc.assert(fc.property(sceneDoc, (doc) => {
      const first = load(JSON.stringify(doc));
      const text = serializeScene(first);
      const second = load(text);
      expect(snapshot(second)).toEqual(snapshot(first));
      expect(serializeScene(second)).toBe(text);
      expect(text.endsWith('}\n')).toBe(true);
    }), { numRuns: 150 });
  });

  it('keeps every number exactly, including -0 and extremes', () => {
    const d = base();
    d.objects[0].keyframes[0].matrix = [-0, 5e-324, 1.7976931348623157e308, 0, 0.1, 1 / 3, -2.5e-8, 0, 1e21, 123456789.123, 0, 0, 7, 8, 9, 1];
    const text = serializeScene(load(JSON.stringify(d).replace('[0,5e-324', '[-0,5e-324')));
    expect(text).toContain('"matrix": [-0, 5e-324, 1.7976931348623157e+308, 0, 0.1, 0.3333333333333333, -2.5e-8, 0, 1e+21, 123456789.123, 0, 0, 7, 8, 9, 1]');
    const back = Array.from(load(text).objects[0].timeline.matrixAt(0) as Float64Array);
    expect(back).toEqual(d.objects[0].keyframes[0].matrix);
    expect(Object.is(back[0], -0)).toBe(true);
  });

  it('writes the documented layout: fixed key order, sorted keys, explicit defaults', () => {
    const d = base();
    d.objects[0].keyframes.reverse();
    delete d.background;
    const text = serializeScene(load(JSON.stringify(d)));
    const lines = text.split('\n');
    expect(lines.slice(0, 6)).toEqual([
      '{',
      '  "format": "inbetween-scene",',
      '  "version": 1,',
      '  "name": "Test",',
      '  "timeline": { "fps": 24, "start": 0, "end": 48, "interpolation": "polar-slerp" },',
      '  "background": [0.1, 0.1, 0.12],',
    ]);
    expect(text).toContain([
      '      "keyframes": [',
      '        { "frame": 0, "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1] },',
      '        { "frame": 24, "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 1] }',
      '      ],',
    ].join('\n'));
    expect(text).toContain('    { "name": "Main", "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 2, 10, 1], "fovY": 45, "near": 0.1, "far": 100 }');
  });

  it('saves an edited scene and a clone identically', () => {
    const scene = load(JSON.stringify(base()));
    scene.objects[1].timeline.set(12, [2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1]);
    const copy = cloneScene(scene);
    expect(serializeScene(copy)).toBe(serializeScene(scene));
    copy.objects[1].timeline.remove(12);
    expect(scene.objects[1].timeline.has(12)).toBe(true);
    expect(load(serializeScene(scene)).objects[1].timeline.frames()).toEqual([0, 12]);
  });
});

type Mutation = (text: string) => string;

const mutation: fc.Arbitrary<Mutation> = fc.oneof(
  fc.tuple(fc.nat(), fc.nat({ max: 20 })).map(([at, len]): Mutation => (t) => t.slice(0, at % t.length) + t.slice((at % t.length) + len)),
  fc.tuple(fc.nat(), fc.string({ maxLength: 4 })).map(([at, s]): Mutation => (t) => t.slice(0, at % t.length) + s + t.slice(at % t.length)),
  fc.tuple(fc.nat(), fc.jsonValue({ maxDepth: 2 })).map(([at, v]): Mutation => (t) => replaceValue(t, at, v)),
  fc.nat().map((at): Mutation => (t) => replaceValue(t, at, undefined)),
);

/** Replaces (or with undefined, deletes) the at-th value inside the JSON document. */
function replaceValue(text: string, at: number, value: unknown): string {
  const doc = JSON.parse(text);
  const slots: [Record<string, unknown> | unknown[], string | number][] = [];
  const walk = (v: unknown) => {
    if (Array.isArray(v)) v.forEach((x, i) => { slots.push([v, i]); walk(x); });
    else if (v && typeof v === 'object') for (const [k, x] of Object.entries(v)) { slots.push([v as Record<string, unknown>, k]); walk(x); }
  };
  walk(doc);
  const [holder, key] = slots[at % slots.length];
  if (value === undefined && Array.isArray(holder)) holder.splice(key as number, 1);
  else if (value === undefined) delete (holder as Record<string, unknown>)[key as string];
  else (holder as Record<string | number, unknown>)[key] = value;
  return JSON.stringify(doc);
}

describe('damaged files', () => {
  it('random mutations of valid files never throw, and any success saves cleanly', () => {
    fc.assert(fc.property(sceneDoc, fc.array(mutation, { minLength: 1, maxLength: 3 }), (doc, mutations) => {
      let text = JSON.stringify(doc, null, 1);
      for (const m of mutations) {
        try { text = m(text); } catch { text = m === mutations[0] ? text.slice(1) : text; }
      }
      const r = parseScene(text, 'm.json');
      if (r.ok) expect(parseScene(serializeScene(r.scene), 'm.json').ok).toBe(true);
      else {
        expect(r.errors.length).toBeGreaterThan(0);
        for (const e of r.errors) expect(typeof e.path === 'string' && e.message.length > 0).toBe(true);
      }
    }), { numRuns: 300 });
  });
});
