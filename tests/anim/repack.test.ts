// A timeline repacked after edits (keys moved in time, replaced, removed,
// re-set, eased) reuses the last packing's decompositions and tangents where
// the keys and their neighbours are unchanged (anim/keys.ts packMemo). That
// must give exactly the numbers of a fresh packing: checked bit for bit
// against a new Timeline of the same keys, in every mode, at whole and
// fractional frames, after random edit sequences (fast-check), including
// keys with repeated matrices (holds), mirrored keys and sign flips of the
// quaternion chain.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { MODES, Timeline, type Ease, type KeyInput } from '../../src/anim';
import { type RetimeBase, retime, retimeBase } from '../../src/anim/retime';
import { STRIDE } from '../../src/anim/keys';

/** A rotation about a tilted axis by `deg`, a stretch and a translation; `mirror` flips x. */
function matrix(deg: number, sx: number, tx: number, mirror: boolean): number[] {
  const a = (deg * Math.PI) / 180, c = Math.cos(a), s = Math.sin(a);
  const m = mirror ? -1 : 1;
  return [m * c * sx, s * sx, 0, 0, -s, c, 0.2, 0, 0, -0.1, 1, 0, tx, 1, -tx, 1];
}

const keyArb = fc.record({
  frame: fc.integer({ min: -20, max: 60 }),
  pose: fc.integer({ min: 0, max: 5 }), // few poses: repeated matrices happen
  deg: fc.integer({ min: -400, max: 400 }),
});

type Op =
  | { kind: 'move'; from: number; delta: number }
  | { kind: 'replace'; keys: { frame: number; pose: number; deg: number }[] }
  | { kind: 'remove'; at: number }
  | { kind: 'set'; frame: number; pose: number; deg: number }
  | { kind: 'ease'; at: number };

const opArb: fc.Arbitrary<Op> = fc.oneof(
  fc.record({ kind: fc.constant('move' as const), from: fc.nat(20), delta: fc.integer({ min: -9, max: 9 }) }),
  fc.record({ kind: fc.constant('replace' as const), keys: fc.array(keyArb, { minLength: 1, maxLength: 12 }) }),
  fc.record({ kind: fc.constant('remove' as const), at: fc.nat(20) }),
  fc.record({ kind: fc.constant('set' as const), frame: fc.integer({ min: -20, max: 60 }), pose: fc.nat(5), deg: fc.integer({ min: -400, max: 400 }) }),
  fc.record({ kind: fc.constant('ease' as const), at: fc.nat(20) }),
);

const poseMatrix = (k: { pose: number; deg: number }) => matrix(k.deg, 1 + 0.25 * (k.pose % 3), k.pose - 2, k.pose === 4);

function apply(t: Timeline, op: Op): void {
  const keys = t.keys();
  if (op.kind === 'move') {
    // the dope sheet's drag: every key from index `from` on moves by delta (a moved key replaces one where it lands)
    const from = op.from % keys.length;
    const moved = keys.slice(from).map((k) => ({ ...k, frame: k.frame + op.delta }));
    const landing = new Set(moved.map((k) => k.frame));
    t.replaceKeys([...keys.slice(0, from).filter((k) => !landing.has(k.frame)), ...moved]);
  } else if (op.kind === 'replace') t.replaceKeys(op.keys.map((k) => ({ frame: k.frame, matrix: poseMatrix(k) })));
  else if (op.kind === 'remove') t.remove(keys[op.at % keys.length].frame);
  else if (op.kind === 'set') t.set(op.frame, poseMatrix(op));
  else t.setEase(keys[op.at % keys.length].frame, 'ease-in-out');
}

/** Every mode at whole and fractional frames across the keys: the same bits from both timelines. */
function expectSameOutput(a: Timeline, b: Timeline): void {
  const out1 = new Float64Array(16), out2 = new Float64Array(16);
  const first = a.firstFrame - 2, last = a.lastFrame + 2;
  for (const mode of MODES) {
    for (let f = first; f <= last; f += 0.37) {
      a.evaluate(out1, f, mode);
      b.evaluate(out2, f, mode);
      for (let i = 0; i < 16; i++) {
        if (!Object.is(out1[i], out2[i])) expect({ mode, frame: f, i, repacked: out1[i], fresh: out2[i] }).toBe('the same bits');
      }
    }
  }
}

describe('repacking after edits reuses the last packing exactly', () => {
  it('equals a fresh timeline after any sequence of edits', () => {
    fc.assert(fc.property(fc.array(keyArb, { minLength: 1, maxLength: 14 }), fc.array(opArb, { minLength: 1, maxLength: 8 }), (start, ops) => {
      const t = new Timeline(start.map((k): KeyInput => ({ frame: k.frame, matrix: poseMatrix(k) })));
      const out = new Float64Array(16);
      t.evaluate(out, 0, 'catmull-rom'); // pack once, so the edits repack from a packing
      for (const op of ops) {
        apply(t, op);
        if (op.kind !== 'ease') t.evaluate(out, 1.5, 'polar-slerp'); // repack between edits too
      }
      expectSameOutput(t, new Timeline(t.keys()));
    }), { numRuns: 150 });
  });

  it('a drag of a block of keys over 100 keys: every mode the same as fresh', () => {
    const keys = Array.from({ length: 100 }, (_, k) => ({ frame: 3 * k, matrix: matrix(k * 37.3, 1 + (k % 4) * 0.1, k * 0.1, false) }));
    const t = new Timeline(keys);
    const out = new Float64Array(16);
    t.evaluate(out, 10, 'catmull-rom');
    for (const delta of [1, 2, -3, 5, 40]) {
      const moved = keys.map((k, i) => (i >= 40 && i < 50 ? { ...k, frame: k.frame + delta } : k));
      const landing = new Set(moved.slice(40, 50).map((k) => k.frame));
      t.replaceKeys(moved.filter((k, i) => (i >= 40 && i < 50) || !landing.has(k.frame)));
      t.evaluate(out, 10, 'catmull-rom');
      expectSameOutput(t, new Timeline(t.keys()));
    }
  });
});

// retime (a dope-sheet drag's live preview, anim/retime.ts): any
// subset of a frozen base's keys, in any order, at any increasing frames,
// must pack to exactly the numbers of a fresh timeline of those keys, the
// packed data bit for bit, and evaluate the same in every mode; retimes
// from one base repeat, and ordinary edits after a retime repack exactly.
const EASES: Ease[] = ['linear', 'linear', 'hold', 'ease-in', [0.3, -0.4, 0.6, 1.5]];
const retimeKeyArb = fc.record({
  frame: fc.integer({ min: -20, max: 60 }),
  pose: fc.integer({ min: 0, max: 5 }),
  deg: fc.oneof(fc.integer({ min: -400, max: 400 }), fc.constantFrom(0, 90, 180, -180, 360)), // 180: quaternion dots of exactly 0
  ease: fc.nat(EASES.length - 1),
});
/** A retime: which base keys stay (indices, any order; picked mod the base size) and the gaps between their frames. */
const retimeArb = fc.record({
  picks: fc.array(fc.nat(40), { minLength: 1, maxLength: 16 }),
  start: fc.integer({ min: -30, max: 30 }),
  gaps: fc.array(fc.integer({ min: 1, max: 9 }), { minLength: 16, maxLength: 16 }),
});

function retimeWith(t: Timeline, base: RetimeBase, r: { picks: number[]; start: number; gaps: number[] }): KeyInput[] {
  const n = base.frames.length;
  const order = [...new Set(r.picks.map((p) => p % n))];
  const frames: number[] = [];
  order.forEach((_, k) => frames.push(k === 0 ? r.start : frames[k - 1] + r.gaps[k]));
  retime(t, base, Int32Array.from(order), Float64Array.from(frames), order.length);
  return order.map((j, k) => ({ frame: frames[k], matrix: base.matrices[j], ease: base.eases[j] }));
}

function expectSamePacking(a: Timeline, b: Timeline): void {
  const x = a.packedData(), y = b.packedData();
  expect(x.length).toBe(y.length);
  for (let i = 0; i < x.length; i++) if (!Object.is(x[i], y[i])) expect({ key: Math.floor(i / STRIDE), field: i % STRIDE, retimed: x[i], fresh: y[i] }).toBe('the same bits');
}

describe('retime equals a fresh timeline of the retimed keys', () => {
  it('any subset, any order, any spacing, repeated from one base, then ordinary edits', () => {
    fc.assert(fc.property(fc.array(retimeKeyArb, { minLength: 1, maxLength: 14 }), fc.array(retimeArb, { minLength: 1, maxLength: 4 }), fc.array(opArb, { maxLength: 3 }), (start, retimes, ops) => {
      const t = new Timeline(start.map((k): KeyInput => ({ frame: k.frame, matrix: poseMatrix(k), ease: EASES[k.ease] })));
      const out = new Float64Array(16);
      t.evaluate(out, 0, 'catmull-rom');
      const base = retimeBase(t);
      let keys: KeyInput[] = [];
      for (const r of retimes) {
        keys = retimeWith(t, base, r);
        expect(t.keys().map((k) => k.frame)).toEqual(keys.map((k) => k.frame));
        const fresh = new Timeline(keys);
        expectSamePacking(t, fresh);
        expectSameOutput(t, fresh);
      }
      for (const op of ops) apply(t, op); // repacks from the retimed packing (the memo it left)
      expectSamePacking(t, new Timeline(t.keys()));
      expectSameOutput(t, new Timeline(t.keys()));
    }), { numRuns: 200 });
  });

  it('a base taken after an adopt or a retime freezes what the timeline shows', () => {
    const keys = Array.from({ length: 12 }, (_, k) => ({ frame: 2 * k, matrix: matrix(k * 97, 1 + (k % 3) * 0.2, k - 5, k === 7), ease: EASES[k % EASES.length] }));
    const packed = new Timeline(keys);
    const adopted = Timeline.adopt(keys.map((k) => k.frame), keys.map((k) => affineCopy(k.matrix)), keys.map((k) => k.ease), packed.packedData());
    const first = retimeWith(adopted, retimeBase(adopted), { picks: [11, 3, 4, 5, 0, 9], start: -4, gaps: Array(16).fill(3) });
    expectSamePacking(adopted, new Timeline(first));
    const second = retimeWith(adopted, retimeBase(adopted), { picks: [5, 4, 3, 2, 1, 0], start: 10, gaps: Array(16).fill(1) });
    expectSamePacking(adopted, new Timeline(second));
    expectSameOutput(adopted, new Timeline(second));
  });

  it('refuses a bad retime and changes nothing', () => {
    const t = new Timeline([{ frame: 0, matrix: matrix(0, 1, 0, false) }, { frame: 5, matrix: matrix(90, 1, 1, false) }]);
    const base = retimeBase(t);
    const v = t.version;
    expect(() => retime(t, base, Int32Array.of(0, 1), Float64Array.of(3, 3), 2)).toThrow(/increasing integers/);
    expect(() => retime(t, base, Int32Array.of(0, 2), Float64Array.of(0, 1), 2)).toThrow(/base keys 0 to 1, got 2/);
    expect(() => retime(t, base, Int32Array.of(0), Float64Array.of(0.5), 1)).toThrow(/increasing integers/);
    expect(() => retime(t, base, Int32Array.of(), Float64Array.of(), 0)).toThrow(/1 to 2 keys/);
    expect(t.version).toBe(v);
    expect(t.frames()).toEqual([0, 5]);
  });
});

function affineCopy(m: ArrayLike<number>): Float64Array {
  const c = new Float64Array(m);
  c[3] = c[7] = c[11] = 0;
  c[15] = 1;
  return c;
}
