// The motion source of ghosts, paths and plots: keyed motion, and the live
// preview of an unkeyed pose as if it were keyed at the current frame.
import { describe, expect, it } from 'vitest';
import { Engine } from '../../../src/anim/engine';
import { Timeline } from '../../../src/anim/timeline';
import { samplePath } from '../../../src/anim/motion';
import { MotionSource } from '../../../src/ui/viz/vizsource';

const I = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
const tr = (x: number, y: number, z: number) => [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, y, z, 1];

function engine(): Engine {
  const parent = new Timeline([{ frame: 0, matrix: tr(0, 1, 0) }]);
  const child = new Timeline([{ frame: 0, matrix: I }, { frame: 10, matrix: tr(10, 0, 0) }]);
  return new Engine([
    { name: 'P', parent: -1, timeline: parent, mode: null },
    { name: 'C', parent: 0, timeline: child, mode: null },
  ], { start: 0, end: 10, fps: 24, mode: 'polar-slerp' });
}
const pathX = (source: MotionSource) => {
  const out = new Float64Array(33);
  samplePath(out, source, 1, 0, 10, 1);
  return [0, 5, 10].map((f) => [out[3 * f], out[3 * f + 1]]);
};

describe('MotionSource', () => {
  it('reads keyed world motion and bumps its version only on change', () => {
    const e = engine();
    const source = new MotionSource();
    const v = source.check(e, 1);
    expect(source.check(e, 1)).toBe(v);
    expect(pathX(source)).toEqual([[0, 1], [5, 1], [10, 1]]);
    expect(source.keys()).toEqual([0, 10]);
    e.timelineOf(0).set(0, tr(0, 2, 0));
    expect(source.check(e, 1)).toBe(v + 1);
    expect(source.check(e, 0)).toBe(v + 2);
  });
  it('previews an unkeyed pose as a key at the current frame, live as it changes', () => {
    const e = engine();
    const source = new MotionSource();
    e.setFrame(5);
    e.setPose(1, tr(5, 3, 0));
    e.update();
    const v = source.check(e, 1);
    expect(source.previewing).toBe(true);
    expect(pathX(source)).toEqual([[0, 1], [5, 4], [10, 1]]);
    expect(source.keys()).toEqual([0, 5, 10]);
    e.setPose(1, tr(5, 5, 0));
    e.update();
    expect(source.check(e, 1)).toBe(v + 1);
    expect(pathX(source)[1]).toEqual([5, 6]);
    expect(e.timelineOf(1).frames()).toEqual([0, 10]);
    e.setFrame(6);
    e.update();
    expect(source.check(e, 1)).toBe(v + 2);
    expect(source.previewing).toBe(false);
    expect(pathX(source)[1]).toEqual([5, 1]);
  });
  it('the preview keeps the keys\' eases (a posed, eased object shows eased timing)', () => {
    const e = engine();
    e.timelineOf(1).setEase(0, 'ease-in');
    e.setFrame(8);
    e.update();
    e.setPose(1, tr(8, 0, 0));
    e.update();
    const source = new MotionSource();
    source.check(e, 1);
    expect(source.previewing).toBe(true);
    const out = new Float64Array(16);
    // the segment 0..8 (new key at 8) leaves key 0, still ease-in: x = 8 x ease-in(0.5)
    source.evaluateWorld(out, 1, 4);
    expect(out[12]).toBeCloseTo(8 * 0.31535681257253945, 9);
  });
});
