// The engine's playback path against the plain evaluation, bit for bit.
// Engine.update evaluates a node still inside the segment of its last
// evaluation on its own (no search; in polar-slerp the kernel and the world
// product fused, kernels.ts polarSlerpInto, from the node's record of the
// segment's inputs). Property: after any sequence of
// frame changes, steps, edits, ease and mode changes and poses, every local
// and world matrix equals what Timeline.evaluate and the affine product give
// (poses for posed nodes), bit for bit, and every node whose world matrix
// changed since the last update is in the list update() returns.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { type Ease, Engine, type EngineNode, MODES, type Mode, Timeline, multiplyAffine } from '../../src/anim';
import { random } from './random';

const EASES: Ease[] = ['linear', 'linear', 'ease', 'ease-in', 'ease-out', 'ease-in-out', 'hold', [0.3, -0.4, 0.6, 1.5], [0.1, 0.9, 0.2, 1]];

/** Generic affine matrices (entries in [-2, 2] from a seeded generator: fast-check's doubles lean to values whose products are exact, which would hide a changed order of operations). */
const arbMatrix = fc.integer().map((seed) => {
  const rand = random(seed);
  const m = Array.from({ length: 16 }, () => rand() * 4 - 2);
  m[3] = m[7] = m[11] = 0;
  m[15] = 1;
  return m;
});
const arbEase = fc.constantFrom(...EASES);
const arbMode = fc.constantFrom(...MODES);

/** Keys at increasing integer frames (gaps 1..12) from -5 up, each with a matrix and an ease. */
const arbKeys = fc.array(fc.record({ gap: fc.integer({ min: 1, max: 12 }), matrix: arbMatrix, ease: arbEase }), { minLength: 1, maxLength: 6 })
  .map((ks) => {
    let frame = -5;
    return ks.map((k) => ({ frame: (frame += k.gap), matrix: k.matrix, ease: k.ease }));
  });

const arbNode = fc.record({ parentPick: fc.double({ min: 0, max: 1, noNaN: true, maxExcluded: true }), keys: arbKeys, mode: fc.option(arbMode) });

/** A frame: any real in the range, a key frame's neighbourhood, or exactly a key frame. */
const arbFrame = fc.oneof(
  fc.double({ min: -8, max: 80, noNaN: true }),
  fc.integer({ min: -8, max: 80 }),
  fc.integer({ min: -8, max: 80 }).map((f) => f + 1e-9),
);

type Op =
  | { op: 'frame'; frame: number }
  | { op: 'step'; by: number }
  | { op: 'mode'; mode: Mode }
  | { op: 'nodeMode'; node: number; mode: Mode | null }
  | { op: 'set'; node: number; frame: number; matrix: number[]; ease: Ease }
  | { op: 'remove'; node: number; pick: number }
  | { op: 'ease'; node: number; pick: number; ease: Ease }
  | { op: 'pose'; node: number; matrix: number[] };

const arbOp: fc.Arbitrary<Op> = fc.oneof(
  { weight: 6, arbitrary: arbFrame.map((frame) => ({ op: 'frame' as const, frame })) },
  { weight: 12, arbitrary: fc.double({ min: 0.05, max: 3, noNaN: true }).map((by) => ({ op: 'step' as const, by })) },
  { weight: 1, arbitrary: arbMode.map((mode) => ({ op: 'mode' as const, mode })) },
  { weight: 1, arbitrary: fc.record({ op: fc.constant('nodeMode' as const), node: fc.nat(), mode: fc.option(arbMode) }) },
  { weight: 1, arbitrary: fc.record({ op: fc.constant('set' as const), node: fc.nat(), frame: fc.integer({ min: -6, max: 70 }), matrix: arbMatrix, ease: arbEase }) },
  { weight: 1, arbitrary: fc.record({ op: fc.constant('remove' as const), node: fc.nat(), pick: fc.nat() }) },
  { weight: 1, arbitrary: fc.record({ op: fc.constant('ease' as const), node: fc.nat(), pick: fc.nat(), ease: arbEase }) },
  { weight: 1, arbitrary: fc.record({ op: fc.constant('pose' as const), node: fc.nat(), matrix: arbMatrix }) },
);

function apply(e: Engine, op: Op): void {
  const n = e.size;
  if (op.op === 'frame') e.setFrame(op.frame);
  else if (op.op === 'step') e.setFrame(e.frame + op.by);
  else if (op.op === 'mode') e.setMode(op.mode);
  else if (op.op === 'nodeMode') e.setNodeMode(op.node % n, op.mode);
  else if (op.op === 'set') e.timelineOf(op.node % n).set(op.frame, op.matrix, op.ease);
  else if (op.op === 'remove') {
    const t = e.timelineOf(op.node % n);
    t.remove(t.frames()[op.pick % t.size]);
  } else if (op.op === 'ease') {
    const t = e.timelineOf(op.node % n);
    t.setEase(t.frames()[op.pick % t.size], op.ease);
  } else e.setPose(op.node % n, op.matrix);
}

/** Index i of the first differing number of two matrices, or -1 (Object.is: bit for bit, also for -0). */
function firstDifference(a: ArrayLike<number>, b: ArrayLike<number>): number {
  for (let i = 0; i < 16; i++) if (!Object.is(a[i], b[i])) return i;
  return -1;
}

/** What every node's local and world matrix must be now: poses, else the timeline at the engine's frame in its mode. */
function expected(e: Engine): { local: Float64Array; world: Float64Array } {
  const n = e.size;
  const local = new Float64Array(16 * n);
  const world = new Float64Array(16 * n);
  const m = new Float64Array(16);
  for (let i = 0; i < n; i++) local.set(e.poseOf(i) ?? e.timelineOf(i).evaluate(m, e.frame, e.modeOf(i)), 16 * i);
  const done = new Uint8Array(n);
  const visit = (i: number): void => {
    if (done[i]) return;
    const p = e.parentOf(i);
    if (p < 0) world.set(local.subarray(16 * i, 16 * i + 16), 16 * i);
    else {
      visit(p);
      multiplyAffine(world, 16 * i, world, 16 * p, local, 16 * i);
    }
    done[i] = 1;
  };
  for (let i = 0; i < n; i++) visit(i);
  return { local, world };
}

describe('engine playback path', () => {
  it('matches plain evaluation bit for bit and reports every change, after any operations', () => {
    // Local matrices are looked at after some updates only: the fused step leaves them to be made when
    // asked for, so asking after every update would hide a reader of a local matrix that is behind.
    fc.assert(fc.property(
      fc.array(arbNode, { minLength: 1, maxLength: 8 }), arbMode, fc.array(arbOp, { minLength: 1, maxLength: 40 }), fc.array(fc.boolean(), { minLength: 1, maxLength: 7 }),
      (specs, sceneMode, ops, looks) => {
        const nodes: EngineNode[] = specs.map((s, i) => ({
          name: `n${i}`, parent: i === 0 ? -1 : Math.floor(s.parentPick * (i + 1)) - 1, timeline: new Timeline(s.keys), mode: s.mode,
        }));
        const e = new Engine(nodes, { start: 0, end: 60, fps: 24, mode: sceneMode });
        let before: Float64Array = new Float64Array(16 * e.size);
        for (const [k, op] of [{ op: 'frame', frame: 0 } as Op, ...ops].entries()) {
          apply(e, op);
          const changed = new Set(e.update());
          const want = expected(e);
          const look = looks[k % looks.length];
          for (let i = 0; i < e.size; i++) {
            const where = `node ${i} after ${JSON.stringify(op)}`;
            if (look) expect(firstDifference(e.local(i), want.local.subarray(16 * i)), `local of ${where}`).toBe(-1);
            expect(firstDifference(e.world(i), want.world.subarray(16 * i)), `world of ${where}`).toBe(-1);
            if (firstDifference(e.world(i), before.subarray(16 * i)) >= 0) expect(changed.has(i), `change of ${where} reported`).toBe(true);
          }
          before = want.world;
        }
      },
    ), { numRuns: 300 });
  });

  it('stays bit for bit through long sequential playback across every segment, in every mode', () => {
    const m = (k: number) => [Math.cos(k), Math.sin(k), 0, 0, -Math.sin(k) * 1.5, Math.cos(k) * 1.5, 0.2 * k, 0, 0, 0, 0.5 + k / 10, 0, k, -k, 2 * k, 1];
    for (const mode of MODES) {
      const nodes: EngineNode[] = [0, 1, 2].map((i) => ({
        name: `n${i}`, parent: i - 1,
        timeline: new Timeline([0, 7, 15, 16, 30].map((frame, k) => ({ frame, matrix: m(k + i), ease: EASES[(k + i) % EASES.length] }))),
        mode: null,
      }));
      const e = new Engine(nodes, { start: 0, end: 30, fps: 24, mode });
      e.update();
      for (let k = 0; k < 400; k++) {
        e.advance(0.37);
        e.update();
        const want = expected(e);
        for (let i = 0; i < 3; i++) {
          // Locals every 5th frame only (see above); node i looks on its own frames, so the three differ.
          if ((k + i) % 5 === 0) expect(firstDifference(e.local(i), want.local.subarray(16 * i)), `${mode} local ${i} at ${e.frame}`).toBe(-1);
          expect(firstDifference(e.world(i), want.world.subarray(16 * i)), `${mode} world ${i} at ${e.frame}`).toBe(-1);
        }
      }
    }
  });

  it('a pose whose last row is not 0 0 0 1 leaves nothing behind once playback moves on', () => {
    // The fused step writes the upper rows only; the pose's odd last row must be gone after the refresh.
    const at = (x: number) => [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, 0, 0, 1];
    const nodes: EngineNode[] = [0, 1].map((i) => ({ name: `n${i}`, parent: i - 1, timeline: new Timeline([{ frame: 0, matrix: at(i) }, { frame: 10, matrix: at(i + 10) }]), mode: null }));
    const e = new Engine(nodes, { start: 0, end: 10, fps: 24, mode: 'polar-slerp' });
    e.setFrame(1.5);
    e.update();
    e.setPose(1, [2, 0, 0, 0.5, 0, 2, 0, 0.25, 0, 0, 2, -1, 3, 4, 5, 7]);
    e.update();
    for (const frame of [2.5, 3.5, 4.25]) {
      e.setFrame(frame);
      e.update();
      const want = expected(e);
      for (let i = 0; i < 2; i++) {
        expect(firstDifference(e.local(i), want.local.subarray(16 * i)), `local ${i} at ${frame}`).toBe(-1);
        expect(firstDifference(e.world(i), want.world.subarray(16 * i)), `world ${i} at ${frame}`).toBe(-1);
      }
    }
    expect([...e.world(1)].filter((_, k) => k % 4 === 3)).toEqual([0, 0, 0, 1]);
  });

  it('a child whose local matrix is behind gets the right world matrix when only its parent moves', () => {
    // After fused steps the child's local matrix is made on demand; a pose or an edit of the parent
    // without a frame change multiplies the child's local matrix, which must be caught up first.
    const turn = (deg: number, x: number) => {
      const c = Math.cos((deg * Math.PI) / 180), s = Math.sin((deg * Math.PI) / 180);
      return [c, s, 0, 0, -s, c, 0, 0, 0, 0, 1, 0, x, 0, 0, 1];
    };
    const nodes: EngineNode[] = [0, 1].map((i) => ({ name: `n${i}`, parent: i - 1, timeline: new Timeline([{ frame: 0, matrix: turn(0, i) }, { frame: 10, matrix: turn(90 + 30 * i, 2 * i) }]), mode: null }));
    const e = new Engine(nodes, { start: 0, end: 10, fps: 24, mode: 'polar-slerp' });
    const check = (what: string) => {
      const want = expected(e);
      expect(firstDifference(e.world(1), want.world.subarray(16)), `world after ${what}`).toBe(-1);
      expect(firstDifference(e.local(1), want.local.subarray(16)), `local after ${what}`).toBe(-1);
    };
    for (const frame of [1.5, 2.5, 3.25]) {
      e.setFrame(frame);
      e.update();
    }
    e.setPose(0, turn(45, 3));
    e.update();
    check('a pose of the parent');
    e.setFrame(4.5);
    e.update();
    e.setFrame(5.75);
    e.update();
    e.timelineOf(0).set(10, turn(10, -1));
    e.update();
    check('an edit of the parent');
  });

  it('an idle update reports nothing; an edit, pose or mode change after it is picked up by the next', () => {
    const keys = (x: number) => [{ frame: 0, matrix: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, 0, 0, 1] }, { frame: 10, matrix: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x + 10, 0, 0, 1] }];
    const e = new Engine([{ name: 'a', parent: -1, timeline: new Timeline(keys(0)), mode: null }, { name: 'b', parent: 0, timeline: new Timeline(keys(5)), mode: null }],
      { start: 0, end: 10, fps: 24, mode: 'polar-slerp' });
    e.setFrame(2.5);
    expect([...e.update()]).toEqual([0, 1]);
    expect([...e.update()]).toEqual([]);
    new Timeline(keys(1)).set(3, keys(1)[0].matrix); // another engine's timeline: a full pass, no change here
    expect([...e.update()]).toEqual([]);
    e.timelineOf(1).set(0, keys(7)[0].matrix);
    expect([...e.update()]).toEqual([1]);
    expect(e.world(1)[12]).toBe(2.5 + 7 + 0.25 * (15 - 7));
    e.setPose(0, keys(100)[0].matrix);
    expect([...e.update()]).toEqual([0, 1]);
    expect(e.world(1)[12]).toBe(100 + 9);
    e.setNodeMode(1, 'step');
    expect([...e.update()]).toEqual([1]);
    expect(e.world(1)[12]).toBe(100 + 7);
    expect([...e.update()]).toEqual([]);
  });
});
