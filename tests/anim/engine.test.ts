// The engine: wrapping steps, sub-frames, change tracking and notification,
// poses, modes, world matrices (including a 5,000-deep chain).
import { describe, expect, it } from 'vitest';
import { Engine, type EngineNode, Timeline } from '../../src/anim';
import { I, RZ90, expectMatrix, rz, tr } from './helpers';

function node(name: string, parent: number, keys: [number, number[]][], mode: EngineNode['mode'] = null): EngineNode {
  return { name, parent, timeline: new Timeline(keys.map(([frame, matrix]) => ({ frame, matrix }))), mode };
}

/** Root (animated: x 0 -> 10 over frames 0..10), Child (static, offset y 1), Other (static root). */
function small(): Engine {
  return new Engine([
    node('Root', -1, [[0, tr(0, 0, 0)], [10, tr(10, 0, 0)]]),
    node('Child', 0, [[0, tr(0, 1, 0)]]),
    node('Other', -1, [[0, tr(0, 0, 5)]]),
  ], { start: 0, end: 10, fps: 24, mode: 'polar-slerp' });
}

describe('frame stepping', () => {
  it('advance wraps from the end to the start and rewind from the start to the end', () => {
    const e = small();
    expect(e.frame).toBe(0);
    e.rewind();
    expect(e.frame).toBe(10);
    e.advance();
    expect(e.frame).toBe(0);
    e.setFrame(9);
    e.advance(3);
    expect(e.frame).toBe(1);
    e.rewind(2);
    expect(e.frame).toBe(10);
  });

  it('wraps over a range that does not start at 0', () => {
    const e = new Engine([node('A', -1, [[0, I]])], { start: 5, end: 8, fps: 24, mode: 'step' });
    expect(e.frame).toBe(5);
    e.setFrame(8);
    e.advance();
    expect(e.frame).toBe(5);
    e.rewind();
    expect(e.frame).toBe(8);
    expect(e.wrap(-1)).toBe(7);
  });

  it('plays sub-frames with tick only while playing', () => {
    const e = small();
    e.tick(0.5);
    expect(e.frame).toBe(0);
    e.playing = true;
    e.fps = 4;
    e.tick(0.125);
    expect(e.frame).toBe(0.5);
    e.update();
    expect(e.local(0)[12]).toBe(0.5);
    e.setFrame(10.5);
    e.tick(0.25);
    expect(e.frame).toBe(0.5);
  });

  it('rejects a bad range and non-finite frames', () => {
    expect(() => new Engine([], { start: 3, end: 3, fps: 24, mode: 'step' })).toThrow('the frame range needs integers start < end, got 3..3');
    expect(() => small().setFrame(NaN)).toThrow('frame must be finite, got NaN');
    const e = small();
    e.setRange(-10, 20);
    expect([e.start, e.end]).toEqual([-10, 20]);
  });
});

describe('update and change notification', () => {
  it('first update computes everything; a frame change only the animated subtree', () => {
    const e = small();
    const heard: number[][] = [];
    e.onChange((changed) => heard.push([...changed]));
    expect([...e.update()]).toEqual([0, 2, 1]);
    expect(Array.from(e.world(1))).toEqual(tr(0, 1, 0));
    e.setFrame(2.5);
    expect([...e.update()]).toEqual([0, 1]);
    expect(Array.from(e.world(1))).toEqual(tr(2.5, 1, 0));
    expect([...e.update()]).toEqual([]);
    expect(heard).toEqual([[0, 2, 1], [0, 1]]);
  });

  it('a frame change that leaves a local unchanged reports nothing (step between keys)', () => {
    const e = small();
    e.setMode('step');
    e.update();
    e.setFrame(3);
    expect([...e.update()]).toEqual([]);
    e.setFrame(10);
    expect([...e.update()]).toEqual([0, 1]);
  });

  it('unsubscribes listeners', () => {
    const e = small();
    let calls = 0;
    const off = e.onChange(() => calls++);
    e.update();
    off();
    e.setFrame(4);
    e.update();
    expect(calls).toBe(1);
  });

  it('a pose holds until the frame changes, and only the posed subtree is recomputed', () => {
    const e = small();
    e.update();
    expect(e.poseOf(0)).toBeNull();
    e.setPose(0, tr(7, 7, 7));
    expect(e.isPosed(0)).toBe(true);
    expect(Array.from(e.poseOf(0)!)).toEqual(tr(7, 7, 7)); // readable before the next update
    expect([...e.update()]).toEqual([0, 1]);
    expect(Array.from(e.world(1))).toEqual(tr(7, 8, 7));
    e.setFrame(1);
    expect(e.isPosed(0)).toBe(false);
    expect(e.poseOf(0)).toBeNull();
    e.update();
    expect(Array.from(e.local(0))).toEqual(tr(1, 0, 0));
  });

  it('a pose set before the first update is what the first update shows', () => {
    const e = small();
    e.setPose(1, tr(4, 4, 4));
    e.update();
    expect(Array.from(e.local(1))).toEqual(tr(4, 4, 4));
    expect(Array.from(e.world(1))).toEqual(tr(4, 4, 4));
  });

  it('a pose holds until a key is set; the key is then what shows', () => {
    const e = small();
    e.setFrame(5);
    e.update();
    e.setPose(2, tr(1, 1, 1));
    e.update();
    e.timelineOf(2).set(5, e.local(2));
    expect([...e.update()]).toEqual([]);
    expect(e.isPosed(2)).toBe(false);
    e.timelineOf(2).set(5, tr(2, 2, 2));
    expect([...e.update()]).toEqual([2]);
    expect(Array.from(e.local(2))).toEqual(tr(2, 2, 2));
    e.setPose(2, tr(3, 3, 3));
    e.invalidate(2);
    e.update();
    expect(Array.from(e.local(2))).toEqual(tr(2, 2, 2));
  });

  it('switching modes re-evaluates nodes that follow the scene, not those with their own mode', () => {
    const e = new Engine([
      node('A', -1, [[0, I], [10, RZ90]]),
      node('B', -1, [[0, I], [10, RZ90]], 'polar-slerp'),
    ], { start: 0, end: 10, fps: 24, mode: 'polar-slerp' });
    e.setFrame(5);
    e.update();
    e.setMode('linear-matrix');
    expect([...e.update()]).toEqual([0]);
    expect(Array.from(e.local(0))).toEqual([0.5, 0.5, 0, 0, -0.5, 0.5, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
    expectMatrix(e.local(1), rz(45));
    e.setNodeMode(1, null);
    e.update();
    expect(Array.from(e.local(1))).toEqual(Array.from(e.local(0)));
    expect(e.modeOf(1)).toBe('linear-matrix');
  });
});

describe('world matrices', () => {
  it('compose parent and child, in any index order', () => {
    const e = new Engine([
      node('Hand', 1, [[0, tr(1, 0, 0)]]),
      node('Arm', -1, [[0, I], [10, RZ90]]),
    ], { start: 0, end: 10, fps: 24, mode: 'polar-slerp' });
    e.setFrame(10);
    expect([...e.update()]).toEqual([1, 0]);
    expectMatrix(e.world(0), [0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 0, 1, 0, 1]);
    expect([e.parentOf(0), e.parentOf(1)]).toEqual([1, -1]);
    expect(e.childrenOf(1)).toEqual([0]);
    expect([e.nameOf(0), e.indexOf('Arm'), e.indexOf('x')]).toEqual(['Hand', 1, -1]);
  });

  it('evaluateAll and evaluateWorld agree with update, with a mode override', () => {
    const e = new Engine([
      node('A', -1, [[0, I], [10, [-1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1, 0, 4, 0, 0, 1]]]),
      node('B', 0, [[0, tr(0, 2, 0)], [10, rz(90, [0, 2, 0])]]),
    ], { start: 0, end: 10, fps: 24, mode: 'polar-slerp' });
    e.setFrame(5);
    e.update();
    const local = new Float64Array(32);
    const world = new Float64Array(32);
    e.evaluateAll(5, local, world);
    expect(Array.from(world.subarray(16))).toEqual(Array.from(e.world(1)));
    const w = new Float64Array(16);
    expectMatrix(e.evaluateWorld(w, 1, 5), e.world(1));
    e.evaluateAll(5, local, world, 'linear-matrix');
    expect(Array.from(local.subarray(0, 4))).toEqual([0, 0, 0, 0]);
    expectMatrix(e.evaluateWorld(w, 1, 5, 'linear-matrix'), world.subarray(16));
    expect(e.frame).toBe(5);
  });

  it('follows a 5,000-deep chain without recursion', () => {
    const n = 5000;
    // Node i's parent is node i + 1: the root (animated x) is last, the deepest leaf first,
    // so the processing order is the reverse of the index order.
    const nodes = Array.from({ length: n }, (_, i) => (i === n - 1
      ? node('root', -1, [[0, I], [10, tr(10, 0, 0)]])
      : node(`n${i}`, i + 1, [[0, tr(0, 1, 0)]])));
    const e = new Engine(nodes, { start: 0, end: 10, fps: 24, mode: 'polar-slerp' });
    e.setFrame(5);
    e.update();
    expect(Array.from(e.world(0))).toEqual(tr(5, n - 1, 0));
    const w = new Float64Array(16);
    expect(Array.from(e.evaluateWorld(w, 0, 10))).toEqual(tr(10, n - 1, 0));
    const local = new Float64Array(16 * n);
    const world = new Float64Array(16 * n);
    e.evaluateAll(0, local, world);
    expect(Array.from(world.subarray(0, 16))).toEqual(tr(0, n - 1, 0));
  });

  it('rejects parent cycles and bad parent indices', () => {
    const opts = { start: 0, end: 1, fps: 24, mode: 'step' as const };
    expect(() => new Engine([node('A', 1, [[0, I]]), node('B', 0, [[0, I]])], opts)).toThrow('the parent links contain a cycle');
    expect(() => new Engine([node('A', 3, [[0, I]])], opts)).toThrow('node 0 has an invalid parent 3');
  });
});
