// Canonical save: random valid scenes (version 1, and version 2 with eases,
// loop, speed and play ranges) survive save -> load losslessly and re-save
// to identical bytes, writing version 1 exactly when no version 2 field is
// used; random damage to valid files only ever yields a validation result,
// never an exception.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { EASE_PRESETS, LOOP_MODES, MODES } from '../../src/anim';
import { BUILTIN_MESHES, PRIMITIVES, type Scene, cloneScene, parseScene, sceneVersion, serializeScene } from '../../src/scene';
import { base } from './fixtures';

const finite = fc.double({ noNaN: true, noDefaultInfinity: true });
const unit = fc.double({ min: 0, max: 1, noNaN: true });
const color = fc.tuple(unit, unit, unit);
const affine = fc.array(finite, { minLength: 12, maxLength: 12 }).map((v) => [
  v[0], v[1], v[2], 0, v[3], v[4], v[5], 0, v[6], v[7], v[8], 0, v[9], v[10], v[11], 1,
]);
const name = fc.string({ minLength: 1, maxLength: 8, unit: 'grapheme' });
const mode = fc.constantFrom(...MODES);
const ease = fc.oneof(
  { weight: 3, arbitrary: fc.constant('linear') },
  fc.constantFrom(...EASE_PRESETS),
  fc.tuple(unit, fc.double({ min: -1, max: 2, noNaN: true }), unit, fc.double({ min: -1, max: 2, noNaN: true })),
);
/** Version 2 timeline fields, each present or not. */
const timing = fc.record({
  loop: fc.option(fc.constantFrom(...LOOP_MODES), { nil: undefined }),
  speed: fc.option(fc.double({ min: -8, max: 8, noNaN: true }).filter((x) => x !== 0), { nil: undefined }),
  range: fc.option(fc.tuple(fc.nat(), fc.nat()), { nil: undefined }),
});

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
    v2: fc.boolean(),
    eases: fc.array(ease, { minLength: 30, maxLength: 30 }),
    timing,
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
      keyframes: r.frames[i].map((frame, k) => ({ frame, matrix: matrix(), ...(r.v2 ? { ease: r.eases[(5 * i + k) % 30] } : {}) })),
      interpolation: pick(2) ? MODES[pick(MODES.length)] : null,
    }));
    const timeline: Record<string, unknown> = { fps: r.fps, start: r.start, end: r.start + r.length, interpolation: r.mode };
    if (r.v2 && r.timing.loop !== undefined) timeline.loop = r.timing.loop;
    if (r.v2 && r.timing.speed !== undefined) timeline.speed = r.timing.speed;
    if (r.v2 && r.timing.range !== undefined) {
      const from = r.start + (r.timing.range[0] % r.length);
      timeline.playRange = [from, from + 1 + (r.timing.range[1] % (r.start + r.length - from))];
    }
    return {
      format: 'inbetween-scene', version: r.v2 ? 2 : 1, name: r.names[0] ?? 'empty',
      timeline,
      background: r.background,
      meshes,
      materials: r.materialNames.map((m, i) => ({ name: m, color: r.colors[i], shininess: pick(200) })),
      objects,
      cameras: [{ name: 'Cam', matrix: matrix(), fovY: 1 + pick(170), near: 0.5, far: 0.5 + 1 + pick(1000) }],
      lights: [{ name: 'L', position: [1, -2, 3.5], color: r.colors[3], intensity: pick(5) }],
    };
  });

/** The scene as plain data, timelines as (frame, matrix, ease) lists. */
function snapshot(scene: Scene): unknown {
  return {
    ...scene,
    objects: scene.objects.map((o) => ({
      ...o,
      matrix: Array.from(o.matrix),
      timeline: o.timeline.keys().map((k) => [k.frame, Array.from(k.matrix), k.ease]),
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
      const usesV2 = doc.objects.some((o) => o.keyframes.some((k) => 'ease' in k && k.ease !== 'linear'))
        || (doc.timeline.loop ?? 'loop') !== 'loop' || (doc.timeline.speed ?? 1) !== 1 || doc.timeline.playRange !== undefined;
      expect(JSON.parse(text).version).toBe(usesV2 ? 2 : 1);
      expect(sceneVersion(first)).toBe(usesV2 ? 2 : 1);
    }), { numRuns: 150 });
  });

  it('writes version 2 fields in the documented layout, linear eases and default timing left out', () => {
    const d = base();
    d.version = 2;
    d.timeline.loop = 'ping-pong';
    d.timeline.playRange = [4, 40];
    d.objects[0].keyframes[0].ease = [0.25, -0.5, 0.75, 1.5];
    d.objects[0].keyframes[1].ease = 'linear';
    const text = serializeScene(load(JSON.stringify(d)));
    expect(text.split('\n').slice(0, 5)).toEqual([
      '{',
      '  "format": "inbetween-scene",',
      '  "version": 2,',
      '  "name": "Test",',
      '  "timeline": { "fps": 24, "start": 0, "end": 48, "interpolation": "polar-slerp", "loop": "ping-pong", "speed": 1, "playRange": [4, 40] },',
    ]);
    expect(text).toContain([
      '      "keyframes": [',
      '        { "frame": 0, "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], "ease": [0.25, -0.5, 0.75, 1.5] },',
      '        { "frame": 24, "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 1] }',
      '      ],',
    ].join('\n'));
    expect(text).not.toContain('"linear"');
  });

  it('a version 2 file using only defaults saves as version 1; one eased key makes it version 2 again', () => {
    const d = base();
    d.version = 2;
    d.timeline.loop = 'loop';
    d.timeline.speed = 1;
    d.objects[0].keyframes[1].ease = 'linear';
    const scene = load(JSON.stringify(d));
    const v1 = base();
    expect(serializeScene(scene)).toBe(serializeScene(load(JSON.stringify(v1))));
    scene.objects[1].timeline.setEase(0, 'hold');
    expect(JSON.parse(serializeScene(scene)).version).toBe(2);
    scene.objects[1].timeline.setEase(0, 'linear');
    scene.timeline.speed = -0.5;
    expect(JSON.parse(serializeScene(scene)).timeline).toEqual({ fps: 24, start: 0, end: 48, interpolation: 'polar-slerp', loop: 'loop', speed: -0.5 });
  });

  it('a scene built without the version 2 fields (an older builder) saves as version 1', () => {
    const scene = load(JSON.stringify(base()));
    delete scene.timeline.loop;
    delete scene.timeline.speed;
    delete scene.timeline.playRange;
    expect(JSON.parse(serializeScene(scene)).version).toBe(1);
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

  it('a clone keeps eases and the timing fields and shares none of them', () => {
    const scene = load(JSON.stringify(base()));
    scene.objects[0].timeline.setEase(0, 'ease-out');
    scene.timeline.playRange = [2, 30];
    scene.timeline.loop = 'once';
    const copy = cloneScene(scene);
    expect(serializeScene(copy)).toBe(serializeScene(scene));
    (copy.timeline.playRange as [number, number])[0] = 5;
    copy.objects[0].timeline.setEase(0, 'hold');
    expect([scene.timeline.playRange, scene.objects[0].timeline.easeAt(0)]).toEqual([[2, 30], 'ease-out']);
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
