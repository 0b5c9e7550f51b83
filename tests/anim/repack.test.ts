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
import { MODES, Timeline, type KeyInput } from '../../src/anim';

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
