// Loading: defaults for optional parts, the implicit keyframe, the engine
// bridge and mesh resolution.
import { describe, expect, it } from 'vitest';
import { createEngine, parseScene, resolveMesh, type Scene } from '../../src/scene';
import { I, base, tr } from './fixtures';

function load(doc: unknown, file = 'scene.json'): Scene {
  const r = parseScene(JSON.stringify(doc), file);
  if (!r.ok) throw new Error(JSON.stringify(r.errors));
  return r.scene;
}

describe('parseScene', () => {
  it('fills defaults for every optional part', () => {
    const s = load({ format: 'inbetween-scene', version: 1, objects: [{ name: 'A', parent: null, mesh: 'Cube', matrix: tr(1, 2, 3) }] }, 'dir/my walk.json');
    expect(s.name).toBe('my walk');
    expect(s.timeline).toEqual({ fps: 24, start: 0, end: 100, interpolation: 'polar-slerp', loop: 'loop', speed: 1, playRange: null });
    expect(s.background).toEqual([0.1, 0.1, 0.12]);
    expect([s.meshes, s.materials, s.cameras, s.lights]).toEqual([[], [], [], []]);
    expect(s.objects[0].material).toBeNull();
    expect(s.objects[0].interpolation).toBeNull();
  });

  it('gives an object without keyframes one key at timeline.start holding its matrix', () => {
    const d = base();
    d.timeline.start = -5;
    const s = load(d);
    expect(s.objects[1].timeline.frames()).toEqual([-5]);
    expect(Array.from(s.objects[1].timeline.matrixAt(-5) as Float64Array)).toEqual(tr(0, 1, 0));
    const empty = base();
    empty.objects[1].keyframes = [];
    expect(load(empty).objects[1].timeline.frames()).toEqual([0]);
  });

  it('sorts keyframes given out of order', () => {
    const d = base();
    d.objects[0].keyframes = [{ frame: 30, matrix: I }, { frame: -2, matrix: tr(1, 1, 1) }, { frame: 7, matrix: I }];
    expect(load(d).objects[0].timeline.frames()).toEqual([-2, 7, 30]);
  });

  it('lets parents come after their children in the file', () => {
    const d = base();
    d.objects.reverse();
    const s = load(d);
    const e = createEngine(s);
    e.update();
    expect(e.parentOf(0)).toBe(1);
    expect(Array.from(e.world(0).slice(12, 15))).toEqual([0, 1, 0]);
  });

  it('builds the engine in scene order with modes and range', () => {
    const s = load(base());
    const e = createEngine(s);
    expect([e.size, e.start, e.end, e.fps, e.mode]).toEqual([3, 0, 48, 24, 'polar-slerp']);
    expect([e.parentOf(0), e.parentOf(1), e.parentOf(2)]).toEqual([-1, 0, 1]);
    expect(e.modeOf(1)).toBe('catmull-rom');
    expect(e.timelineOf(0)).toBe(s.objects[0].timeline);
  });

  it('resolves meshes: declared first, then built-ins', () => {
    const d = base();
    d.meshes.push({ name: 'Cube', primitive: 'torus' });
    const s = load(d);
    expect(resolveMesh(s, 'Cube')).toEqual({ kind: 'primitive', primitive: 'torus' });
    expect(resolveMesh(s, 'Sphere')).toEqual({ kind: 'primitive', primitive: 'sphere' });
    expect(resolveMesh(s, 'Ball')).toEqual({ kind: 'primitive', primitive: 'sphere' });
    const tri = resolveMesh(s, 'Tri');
    expect(tri?.kind === 'obj' && Array.from(tri.data.indices)).toEqual([0, 1, 2]);
    expect(resolveMesh(s, 'Nope')).toBeNull();
  });

  it('reads version 2: eases onto the keys, loop, speed and play range onto the timeline', () => {
    const d = base();
    d.version = 2;
    Object.assign(d.timeline, { loop: 'once', speed: -2, playRange: [0, 48] });
    d.objects[0].keyframes[0].ease = 'ease-out';
    d.objects[0].keyframes[1].ease = [0.1, -1, 0.9, 2];
    const s = load(d);
    expect(s.timeline).toEqual({ fps: 24, start: 0, end: 48, interpolation: 'polar-slerp', loop: 'once', speed: -2, playRange: [0, 48] });
    const t = s.objects[0].timeline;
    expect([t.easeAt(0), t.easeAt(24)]).toEqual(['ease-out', [0.1, -1, 0.9, 2]]);
    expect(s.objects[1].timeline.easeAt(0)).toBe('linear');
    // ease-out at u = 1/2 (exact: 0.68464318742746069574), on the x translation 0 -> 1
    expect(Math.abs(t.evaluate(new Float64Array(16), 12, 'polar-slerp')[12] - 0.68464318742746069574)).toBeLessThan(1e-12);
  });

  it('a version 2 file without timing fields reads like version 1', () => {
    const d = base();
    d.version = 2;
    const s = load(d);
    expect(s.timeline).toEqual(load(base()).timeline);
    expect(s.objects.every((o) => !o.timeline.eased)).toBe(true);
  });

  it('returns nothing but errors for a bad file', () => {
    const d = base();
    d.objects[0].mesh = 'Nope';
    const r = parseScene(JSON.stringify(d), 'x.json');
    expect(Object.keys(r)).toEqual(['ok', 'errors']);
  });
});

describe('docs/scene-format.md', () => {
  it('its complete example and its minimal scene load', async () => {
    const { readFileSync } = await import('node:fs');
    const { join } = await import('node:path');
    const text = readFileSync(join(import.meta.dirname, '../../docs/scene-format.md'), 'utf8');
    const block = /```json\n([\s\S]*?)\n```/.exec(text)?.[1] ?? '';
    const r = parseScene(block, 'swing.json');
    expect(r.ok ? r.scene.objects.map((o) => o.name) : r.errors).toEqual(['Floor', 'Pivot', 'Bob']);
    expect(parseScene('{ "format": "inbetween-scene", "version": 1, "objects": [] }', 'min.json').ok).toBe(true);
  });

  it('its version 2 example loads, with its eases and timing, and re-saves to the same text', async () => {
    const { readFileSync } = await import('node:fs');
    const { join } = await import('node:path');
    const { serializeScene } = await import('../../src/scene');
    const text = readFileSync(join(import.meta.dirname, '../../docs/scene-format.md'), 'utf8');
    const block = [...text.matchAll(/```json\n([\s\S]*?)\n```/g)].map((m) => m[1]).find((b) => b.includes('"version": 2')) ?? '';
    const r = parseScene(block, 'bounce.json');
    if (!r.ok) throw new Error(JSON.stringify(r.errors));
    expect(r.scene.timeline).toMatchObject({ loop: 'ping-pong', speed: 1, playRange: [0, 24] });
    expect(r.scene.objects[0].timeline.keys().map((k) => k.ease)).toEqual(['ease-in', [0.2, 0, 0.3, 1.4], 'hold']);
    expect(JSON.parse(serializeScene(r.scene))).toMatchObject({ version: 2, timeline: JSON.parse(block).timeline });
  });

  it('every error line it shows for the timing fields is what the validator says', async () => {
    const { readFileSync } = await import('node:fs');
    const { join } = await import('node:path');
    const { cases } = await import('./badfiles');
    const text = readFileSync(join(import.meta.dirname, '../../docs/scene-format.md'), 'utf8');
    const shown = text.split('\n').filter((l) => l.startsWith('bounce.json: ')).map((l) => l.slice('bounce.json: '.length));
    expect(shown.length).toBeGreaterThanOrEqual(10);
    const known = new Set(cases.flatMap((c) => c.expect.map((e) => e.slice(e.indexOf(': ') + 2))));
    for (const line of shown) expect(known, line).toContain(line);
  });
});
