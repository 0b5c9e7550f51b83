// Motion paths, speeds and ghost frames (src/anim/motion.ts), with values
// worked by hand: a 90° turn over 10 frames, a 10-unit move, a turning parent.
import { describe, expect, it } from 'vitest';
import { Engine } from '../../src/anim/engine';
import { Timeline } from '../../src/anim/timeline';
import type { Mode } from '../../src/anim/mode';
import {
  pathSampleCount, samplePath, sampleSpeeds, selectGhostFrames, speedCount, turnAngle,
} from '../../src/anim/motion';

const I = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
const tr = (x: number, y: number, z: number) => [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, y, z, 1];
function rz(deg: number): number[] {
  const c = Math.cos((deg * Math.PI) / 180), s = Math.sin((deg * Math.PI) / 180);
  return [c, s, 0, 0, -s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
}
/** One root node keyed at frame 0 and 10, over the range 0..end. */
function single(m0: number[], m10: number[], end = 10, mode: Mode = 'polar-slerp'): Engine {
  const timeline = new Timeline([{ frame: 0, matrix: m0 }, { frame: 10, matrix: m10 }]);
  return new Engine([{ name: 'A', parent: -1, timeline, mode: null }], { start: 0, end, fps: 24, mode });
}
function speeds(engine: Engine, mode?: Mode) {
  const n = speedCount(engine.start, engine.end);
  const angular = new Float64Array(n), linear = new Float64Array(n);
  expect(sampleSpeeds(angular, linear, engine, 0, engine.start, engine.end, mode)).toBe(n);
  return { angular: Array.from(angular), linear: Array.from(linear) };
}
function closeAll(actual: number[], expected: number[], digits = 4): void {
  expect(actual.length).toBe(expected.length);
  actual.forEach((v, i) => expect(v, `entry ${i}`).toBeCloseTo(expected[i], digits));
}

describe('turnAngle', () => {
  const h = Math.SQRT1_2;
  it('measures the rotation between unit quaternions, short way, sign-blind', () => {
    expect(turnAngle([0, 0, 0, 1], [0, 0, h, h])).toBeCloseTo(Math.PI / 2, 12);
    expect(turnAngle([0, 0, 0, 1], [0, 0, -h, -h])).toBeCloseTo(Math.PI / 2, 12);
    expect(turnAngle([0, 0, 0, 1], [1, 0, 0, 0])).toBeCloseTo(Math.PI, 12);
    expect(turnAngle([0, 0, h, h], [0, 0, h, h])).toBe(0);
  });
});

describe('sampleSpeeds', () => {
  it('a 90° turn over 10 frames under polar-slerp turns 9° every frame, then holds', () => {
    const { angular, linear } = speeds(single(I, rz(90), 12));
    closeAll(angular, [9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 0, 0], 9);
    closeAll(linear, new Array(12).fill(0), 12);
  });
  it('under linear-matrix the same turn is slow at the ends and fast in the middle', () => {
    // The blend (1-t)I + t·R90 turns by atan(t / (1-t)): differences at t = k/10.
    const { angular } = speeds(single(I, rz(90)), 'linear-matrix');
    closeAll(angular, [6.3402, 7.6961, 9.1623, 10.4915, 11.3099, 11.3099, 10.4915, 9.1623, 7.6961, 6.3402]);
  });
  it('the mode argument overrides the scene mode; without it the node\'s mode is used', () => {
    const engine = single(I, rz(90), 10, 'linear-matrix');
    expect(speeds(engine).angular[0]).toBeCloseTo(6.3402, 4);
    expect(speeds(engine, 'polar-slerp').angular[0]).toBeCloseTo(9, 9);
  });
  it('a lerped translation moves at constant speed: 5 units over 5 frames', () => {
    const timeline = new Timeline([{ frame: 0, matrix: I }, { frame: 5, matrix: tr(3, 4, 0) }]);
    const engine = new Engine([{ name: 'A', parent: -1, timeline, mode: null }],
      { start: 0, end: 5, fps: 24, mode: 'polar-slerp' });
    closeAll(speeds(engine).linear, [1, 1, 1, 1, 1], 12);
    closeAll(speeds(engine, 'linear-matrix').linear, [1, 1, 1, 1, 1], 12);
    closeAll(speeds(engine).angular, [0, 0, 0, 0, 0], 9);
  });
  it('catmull-rom with two keys eases in and out: x = 10(t/2 + 3t²/2 - t³)', () => {
    const { linear } = speeds(single(I, tr(10, 0, 0)), 'catmull-rom');
    closeAll(linear, [0.64, 0.88, 1.06, 1.18, 1.24, 1.24, 1.18, 1.06, 0.88, 0.64], 9);
  });
  it('step holds, then jumps the whole way in the last interval', () => {
    const { angular, linear } = speeds(single(I, tr(10, 0, 0)), 'step');
    closeAll(linear, [0, 0, 0, 0, 0, 0, 0, 0, 0, 10], 12);
    closeAll(angular, new Array(10).fill(0), 9);
  });
  it('refuses buffers that are too short', () => {
    const engine = single(I, rz(90));
    expect(() => sampleSpeeds(new Float64Array(9), new Float64Array(10), engine, 0, 0, 10)).toThrow(RangeError);
  });
});

describe('samplePath', () => {
  it('samples the world origin at sub-frames; frame f is sample (f - start)·perFrame', () => {
    const engine = single(I, tr(10, 0, 0));
    expect(pathSampleCount(0, 10, 2)).toBe(21);
    const out = new Float64Array(3 * 21);
    expect(samplePath(out, engine, 0, 0, 10, 2)).toBe(21);
    expect(Array.from(out.subarray(9, 12))).toEqual([1.5, 0, 0]);
    expect(Array.from(out.subarray(60, 63))).toEqual([10, 0, 0]);
  });
  it('follows a turning parent: an arc under polar-slerp, a chord under linear-matrix', () => {
    const parent = new Timeline([{ frame: 0, matrix: I }, { frame: 10, matrix: rz(90) }]);
    const child = new Timeline([{ frame: 0, matrix: tr(2, 0, 0) }]);
    const engine = new Engine([
      { name: 'P', parent: -1, timeline: parent, mode: null },
      { name: 'C', parent: 0, timeline: child, mode: null },
    ], { start: 0, end: 10, fps: 24, mode: 'polar-slerp' });
    const out = new Float64Array(3 * 11);
    samplePath(out, engine, 1, 0, 10, 1);
    closeAll(Array.from(out.subarray(15, 18)), [Math.SQRT2, Math.SQRT2, 0], 12);
    closeAll(Array.from(out.subarray(30, 33)), [0, 2, 0], 12);
    samplePath(out, engine, 1, 0, 10, 1, 'linear-matrix');
    closeAll(Array.from(out.subarray(15, 18)), [1, 1, 0], 12);
  });
  it('refuses a buffer that is too short', () => {
    expect(() => samplePath(new Float64Array(30), single(I, rz(90)), 0, 0, 10, 1)).toThrow(RangeError);
  });
});

describe('selectGhostFrames', () => {
  const pick = (current: number, keys: number[], spacing: number, count: number, start = 0, end = 30) => {
    const out = new Int32Array(keys.length + 2 * count);
    return Array.from(out.subarray(0, selectGhostFrames(out, current, keys, start, end, spacing, count)));
  };
  it('takes every key and the frames at a spacing around the current one, sorted', () => {
    expect(pick(12, [0, 10, 24], 3, 2)).toEqual([0, 6, 9, 10, 15, 18, 24]);
  });
  it('leaves out the frame being shown, even when a key sits there', () => {
    expect(pick(10, [0, 10, 24], 3, 2)).toEqual([0, 4, 7, 13, 16, 24]);
  });
  it('rounds a real current frame and drops duplicates', () => {
    expect(pick(12.6, [10], 3, 2)).toEqual([7, 10, 16, 19]);
  });
  it('keeps to the frame range', () => {
    expect(pick(1, [0, 30, 40], 2, 2)).toEqual([0, 3, 5, 30]);
    expect(pick(5, [], 0, 1, 0, 6)).toEqual([4, 6]);
  });
  it('can keep only the nearest keys on each side', () => {
    const keys = [0, 3, 6, 9, 12, 15, 18, 21, 24];
    const out = new Int32Array(keys.length + 2);
    const n = selectGhostFrames(out, 12, keys, 0, 30, 10, 1, 2);
    // keys 6, 9 before and 15, 18 after (12 is shown); 2 and 22 around it
    expect(Array.from(out.subarray(0, n))).toEqual([2, 6, 9, 15, 18, 22]);
    const m = selectGhostFrames(out, 13.2, keys, 0, 30, 10, 1, 1);
    expect(Array.from(out.subarray(0, m))).toEqual([3, 12, 15, 23]);
  });
  it('refuses a buffer that is too short', () => {
    expect(() => selectGhostFrames(new Int32Array(3), 0, [0, 10], 0, 30, 1, 1)).toThrow(RangeError);
  });
});
