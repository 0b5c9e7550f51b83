// The dope sheet's live drag preview (src/ui/session/retimer.ts): for any
// keys, selection and move or scale, the timelines it writes hold exactly
// keyops.retimeKeys' key lists (frames, matrices, eases), its replaced and
// merged counts and its selection; show(null) brings the press's keys back;
// and each timeline evaluates bit for bit as a fresh one of those keys.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { MODES, Timeline, type Ease } from '../../../src/anim';
import { retimeKeys, type KeyData, type RetimeOp } from '../../../src/ui/session/keyops';
import { RetimePreview, planBuffers, planRetime } from '../../../src/ui/session/retimer';

const EASES: Ease[] = ['linear', 'hold', 'ease-out', [0.2, 1.4, 0.7, -0.3]];
const mat = (deg: number, x: number) => {
  const a = (deg * Math.PI) / 180;
  return [Math.cos(a), Math.sin(a), 0, 0, -Math.sin(a), Math.cos(a), 0, 0, 0, 0, 1, 0, x, 0, 0, 1];
};
const keysArb = fc.uniqueArray(fc.record({ frame: fc.integer({ min: -30, max: 60 }), deg: fc.integer({ min: -200, max: 200 }), ease: fc.nat(EASES.length - 1) }), { minLength: 1, maxLength: 12, selector: (k) => k.frame });
const opArb: fc.Arbitrary<RetimeOp> = fc.oneof(
  fc.record({ kind: fc.constant('move' as const), delta: fc.integer({ min: -40, max: 40 }) }),
  fc.record({ kind: fc.constant('scale' as const), pivot: fc.integer({ min: -10, max: 30 }), factor: fc.constantFrom(0.25, 0.5, 1, 1.5, 2, 3, -1, -0.5, -2, 0.1) }),
);

function scene(objects: { frame: number; deg: number; ease: number }[][]): Timeline[] {
  return objects.map((keys) => new Timeline(keys.map((k) => ({ frame: k.frame, matrix: mat(k.deg, k.frame / 7), ease: EASES[k.ease] }))));
}

const plain = (keys: readonly KeyData[]) => keys.map((k) => ({ frame: k.frame, matrix: Array.from(k.matrix), ease: k.ease }));

function expectFreshOutput(t: Timeline): void {
  const fresh = new Timeline(t.keys());
  const a = new Float64Array(16), b = new Float64Array(16);
  for (const mode of MODES) {
    for (let f = t.firstFrame - 1; f <= t.lastFrame + 1; f += 0.45) {
      t.evaluate(a, f, mode);
      fresh.evaluate(b, f, mode);
      for (let i = 0; i < 16; i++) if (!Object.is(a[i], b[i])) expect({ mode, f, i, shown: a[i], fresh: b[i] }).toBe('the same bits');
    }
  }
}

describe('RetimePreview shows exactly keyops.retimeKeys', () => {
  it('any keys of three objects, any selection, moves and scales in a row', () => {
    fc.assert(fc.property(fc.array(keysArb, { minLength: 1, maxLength: 3 }), fc.array(fc.array(fc.boolean(), { minLength: 12, maxLength: 12 }), { minLength: 3, maxLength: 3 }), fc.array(opArb, { minLength: 1, maxLength: 4 }), (objects, picks, ops) => {
      const timelines = scene(objects);
      const sel = new Map(timelines.map((t, i) => [i, new Set(t.frames().filter((_, k) => picks[i][k]))]));
      const snap = new Map(timelines.map((t, i) => [i, t.keys()]));
      const preview = new RetimePreview((i) => timelines[i], sel);
      for (const op of ops) {
        const shown = preview.show(op);
        const want = retimeKeys(snap, sel, op);
        for (const [i, t] of timelines.entries()) {
          expect(plain(t.keys())).toEqual(plain(want.keys.get(i) ?? snap.get(i)!));
          expect([...(shown.selection.get(i) ?? [])].sort((a, b) => a - b)).toEqual([...(want.selection.get(i) ?? [])].sort((a, b) => a - b));
        }
        expect([shown.replaced, shown.merged]).toEqual([want.replaced, want.merged]);
        timelines.forEach(expectFreshOutput);
      }
      expect(plain(preview.snapshot().get(0) ?? snap.get(0)!)).toEqual(plain(snap.get(0)!));
      preview.show(null);
      for (const [i, t] of timelines.entries()) expect(plain(t.keys())).toEqual(plain(snap.get(i)!));
    }), { numRuns: 150 });
  });
});

describe('planRetime', () => {
  const run = (frames: number[], picked: number[], to: (f: number) => number) => {
    const b = planBuffers(frames.length);
    const plan = planRetime(frames, Uint8Array.from(frames, (_, j) => (picked.includes(j) ? 1 : 0)), to, b);
    return { ...plan, order: [...b.order.subarray(0, plan.count)], frames: [...b.frames.subarray(0, plan.count)] };
  };

  it('a block moved onto unselected keys replaces them (sorted-set semantics)', () => {
    expect(run([0, 10, 20, 30, 40], [1, 2], (f) => f + 20)).toEqual({ count: 3, replaced: 2, merged: 0, order: [0, 1, 2], frames: [0, 30, 40] });
  });

  it('a move past unselected keys reorders them', () => {
    expect(run([0, 10, 20, 30], [0], (f) => f + 25)).toEqual({ count: 4, replaced: 0, merged: 0, order: [1, 2, 0, 3], frames: [10, 20, 25, 30] });
  });

  it('keys rounded onto one frame: the later in frame order stays', () => {
    expect(run([0, 10, 11, 20], [0, 1, 2, 3], (f) => Math.round(f * 0.1))).toEqual({ count: 3, replaced: 0, merged: 1, order: [0, 2, 3], frames: [0, 1, 2] });
  });

  it('a mirror (negative scale) swaps the selected keys around an unselected one', () => {
    expect(run([0, 10, 20], [0, 2], (f) => 10 - (f - 10))).toEqual({ count: 3, replaced: 0, merged: 0, order: [2, 1, 0], frames: [0, 10, 20] });
  });

  it('no retiming: every key where it was', () => {
    expect(run([3, 4], [0], null as never)).toEqual({ count: 2, replaced: 0, merged: 0, order: [0, 1], frames: [3, 4] });
  });
});
