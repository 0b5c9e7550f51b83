// Timelines adopted from a packing without tangents (the parse worker's fast
// path, scene/packscene.ts: `tangents: false`) fill the Catmull-Rom and squad
// fields in when first needed, with exactly the numbers a full packing has:
// evaluation in every mode, the engine's playback (a mode switch drops the
// node's playback span, so the engine's fast path only reads data its
// timeline has evaluated in that mode), a key edit's repack and a dope-sheet retime
// all give bit for bit what timelines built from the same keys give.
import { describe, expect, it } from 'vitest';
import { MODES, type Mode } from '../../src/anim';
import { retime, retimeBase } from '../../src/anim/retime';
import { parseScene, type Scene } from '../../src/scene';
import { packScene } from '../../src/scene/packscene';
import { createEngine } from '../../src/scene/runtime';
import { fromWire } from '../../src/scene/wire';

/** Rotation about a tilted axis by `a` radians, stretched and moved: a key with every part in play. */
function key(a: number, k: number): number[] {
  const c = Math.cos(a), s = Math.sin(a), sx = 1 + 0.2 * k, t = [k * 0.7, Math.sin(k), -0.3 * k];
  return [c * sx, s * sx, 0, 0, -s * 0.9, c * 0.9, 0.1, 0, 0, -0.1, 1.1, 0, t[0], t[1], t[2], 1];
}

const doc = {
  format: 'inbetween-scene', version: 1, name: 'Lazy',
  timeline: { fps: 24, start: 0, end: 60, interpolation: 'polar-slerp' },
  objects: [
    { name: 'A', parent: null, mesh: 'Cube', matrix: key(0, 0), keyframes: [0, 7, 15, 30, 41, 60].map((f, k) => ({ frame: f, matrix: key(0.9 * k, k) })) },
    { name: 'B', parent: 'A', mesh: 'Sphere', matrix: key(0.2, 1), keyframes: [0, 20, 40].map((f, k) => ({ frame: f, matrix: key(-1.3 * k, k + 1) })) },
    { name: 'C', parent: null, mesh: 'Cube', matrix: key(1, 2), keyframes: [{ frame: 12, matrix: key(1, 2) }] },
  ],
};
const text = JSON.stringify(doc);

/** The scene as the page gets it from the worker's fast path (timelines without tangents) and as parseScene builds it. */
async function both(): Promise<{ lazy: Scene; full: Scene }> {
  const packed = packScene(text, 'lazy.json');
  expect(packed?.wire.tangents).toBe(false);
  const lazy = await fromWire(packed!.wire, async () => undefined);
  const r = parseScene(text, 'lazy.json');
  if (!r.ok) throw new Error('the test scene is invalid');
  return { lazy, full: r.scene };
}

const FRAMES = Array.from({ length: 64 }, (_, i) => i - 1.5 + i * 0.01);

describe('timelines adopted without tangents', () => {
  it('evaluate bit for bit as full ones in every mode, catmull-rom first or last', async () => {
    for (const order of [[...MODES], [...MODES].reverse()] as Mode[][]) {
      const { lazy, full } = await both();
      for (const mode of order) {
        lazy.objects.forEach((o, i) => {
          for (const f of FRAMES) {
            expect(Array.from(o.timeline.evaluate(new Float64Array(16), f, mode)), `${o.name} ${mode} ${f}`)
              .toEqual(Array.from(full.objects[i].timeline.evaluate(new Float64Array(16), f, mode)));
          }
        });
      }
    }
  });

  it('play in the engine as full ones, switching to catmull-rom inside a segment', async () => {
    const { lazy, full } = await both();
    const a = createEngine(lazy), b = createEngine(full);
    const step = (frame: number) => {
      for (const e of [a, b]) {
        e.setFrame(frame);
        e.update();
      }
      for (let i = 0; i < a.size; i++) expect(Array.from(a.world(i)), `node ${i} at ${frame}`).toEqual(Array.from(b.world(i)));
    };
    for (let f = 0; f < 10; f += 0.5) step(f); // polar-slerp: the engine's span path, tangents never read
    a.setMode('catmull-rom');
    b.setMode('catmull-rom');
    for (let f = 10; f < 60; f += 0.75) step(f);
    a.setNodeMode(1, 'polar-slerp');
    b.setNodeMode(1, 'polar-slerp');
    step(33.3);
  });

  it('repack after a key edit as full ones do (the memo reuses the filled-in fields)', async () => {
    const { lazy, full } = await both();
    for (const s of [lazy, full]) {
      const t = s.objects[0].timeline;
      t.set(22, Float64Array.from(key(2.5, 3)));
      t.remove(41);
    }
    const t = lazy.objects[0].timeline, u = full.objects[0].timeline;
    expect(Array.from(t.packedData())).toEqual(Array.from(u.packedData()));
    for (const f of FRAMES) expect(Array.from(t.evaluate(new Float64Array(16), f, 'catmull-rom'))).toEqual(Array.from(u.evaluate(new Float64Array(16), f, 'catmull-rom')));
  });

  it('retime (a dope-sheet drag) as full ones do', async () => {
    const { lazy, full } = await both();
    for (const s of [lazy, full]) {
      const t = s.objects[0].timeline;
      retime(t, retimeBase(t), [0, 1, 2, 3, 4, 5], [0, 7, 15, 30, 41, 57], 6); // the first keys' neighbourhoods stay: their fields are copied from the base
    }
    const t = lazy.objects[0].timeline, u = full.objects[0].timeline;
    expect(Array.from(t.packedData())).toEqual(Array.from(u.packedData()));
    for (const f of FRAMES) expect(Array.from(t.evaluate(new Float64Array(16), f, 'catmull-rom'))).toEqual(Array.from(u.evaluate(new Float64Array(16), f, 'catmull-rom')));
  });
});
