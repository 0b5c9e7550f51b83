import { describe, expect, it } from 'vitest';
import { parseScene, serializeScene } from '../../src/scene';
import { fromWire, toWire } from '../../src/scene/wire';
import { parseReply } from '../../src/scene/reply';
import { MODES } from '../../src/anim';
import { STRIDE } from '../../src/anim/keys';

const m = (x: number, y = 0) => [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, y, 0, 1];

/** A version 2 scene: parents, per-key eases (preset and curve), an object mode, a play range. */
const text = JSON.stringify({
  format: 'inbetween-scene', version: 2, name: 'Wire',
  timeline: { fps: 30, start: 0, end: 40, interpolation: 'catmull-rom', loop: 'ping-pong', speed: 2, playRange: [5, 30] },
  materials: [{ name: 'Red', color: [1, 0, 0], shininess: 8 }],
  objects: [
    { name: 'A', parent: null, mesh: 'Cube', material: 'Red', matrix: m(0),
      keyframes: [{ frame: 0, matrix: m(0), ease: 'ease-in' }, { frame: 10, matrix: m(1, 2) }, { frame: 30, matrix: m(3), ease: [0.1, -0.5, 0.9, 1.5] }] },
    { name: 'B', parent: 'A', mesh: null, matrix: m(5), interpolation: 'step' },
  ],
  cameras: [{ name: 'C', matrix: m(0, 5), fovY: 40, near: 0.5, far: 50 }],
});

describe('scene wire', () => {
  it('round-trips a scene through structured clone (keys, eases, fields, order)', async () => {
    const r = parseScene(text, 'wire.json');
    if (!r.ok) throw new Error(JSON.stringify(r.errors));
    const { wire, transfer } = toWire(r.scene);
    expect(transfer.length).toBe(5);
    expect(wire.keyFrames).toEqual(new Int32Array([0, 10, 30, 0]));
    let pauses = 0;
    const back = await fromWire(structuredClone(wire), async () => void pauses++, 1);
    expect(pauses).toBe(1); // two objects in slices of one
    expect(serializeScene(back)).toBe(serializeScene(r.scene));
    expect(back.objects[0].timeline.easeAt(30)).toEqual([0.1, -0.5, 0.9, 1.5]);
    expect(back.objects[0].timeline.easeAt(0)).toBe('ease-in');
    expect(Array.from(wire.keyBlocks[0].matrices.subarray(16, 32))).toEqual(m(1, 2));
    expect(Array.from(back.objects[0].timeline.matrixAt(10)!)).toEqual(m(1, 2));
    expect(Array.from(back.objects[1].matrix)).toEqual(m(5));
    expect(back.objects[1].parent).toBe('A');
    expect(back.objects[1].interpolation).toBe('step');
    expect(back.timeline).toEqual({ fps: 30, start: 0, end: 40, interpolation: 'catmull-rom', loop: 'ping-pong', speed: 2, playRange: [5, 30] });
    expect(Array.from(back.cameras[0].matrix)).toEqual(m(0, 5));
    // The adopted packed data evaluates bit for bit like the original, in every mode, and edits still work.
    const x = new Float64Array(16), y = new Float64Array(16);
    for (const mode of MODES) {
      for (let f = -1; f <= 41; f += 0.7) {
        for (let i = 0; i < 2; i++) {
          r.scene.objects[i].timeline.evaluate(x, f, mode);
          back.objects[i].timeline.evaluate(y, f, mode);
          expect(Array.from(y)).toEqual(Array.from(x));
        }
      }
    }
    back.objects[0].timeline.set(20, m(9));
    r.scene.objects[0].timeline.set(20, m(9));
    back.objects[0].timeline.evaluate(y, 15.5, 'catmull-rom');
    r.scene.objects[0].timeline.evaluate(x, 15.5, 'catmull-rom');
    expect(Array.from(y)).toEqual(Array.from(x));
  });
  it('parseReply answers like parseScene: the packed scene with its buffers, or the errors', () => {
    const good = parseReply(text, 'wire.json');
    expect(good.reply.ok).toBe(true);
    expect(good.transfer.map((b) => b.byteLength)).toEqual([3 * 4, 4 * 4, 4 * 16 * 8, 4 * STRIDE * 8, 4]);
    const bad = parseReply(text.replace('"fovY":40', '"fovY":400'), 'wire.json');
    expect(bad).toEqual({ reply: { ok: false, errors: [{ path: 'cameras[0].fovY', message: 'expected degrees between 0 and 180 (exclusive), got the number 400' }] }, transfer: [] });
  });
  it('sends no eases for a scene whose keys are all linear', () => {
    const r = parseScene(text.replace(/,"ease":("ease-in"|\[[^\]]*\])/g, ''), 'plain.json');
    if (!r.ok) throw new Error(JSON.stringify(r.errors));
    expect(toWire(r.scene).wire.keyEases).toBeNull();
  });
});
