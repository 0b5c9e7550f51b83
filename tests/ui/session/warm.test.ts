import { describe, expect, it } from 'vitest';
import { MODES, Timeline } from '../../../src/anim';
import { warmKeying } from '../../../src/ui/session/warm';

const turn = (k: number) => {
  const c = Math.cos(k), s = Math.sin(k);
  return [c * 2, 0, -s * 2, 0, 0, 1, 0, 0, s, 0, c, 0, k, 1, -k, 1];
};

describe('warmKeying', () => {
  it('runs the keying path in every mode', () => {
    for (const mode of MODES) expect(() => warmKeying(mode)).not.toThrow();
  });

  it('leaves the packing code\'s shared scratch as it found it: a timeline edited after it packs bit for bit like a fresh one', () => {
    const keys = [0, 10, 20, 30].map((frame, k) => ({ frame, matrix: turn(k) }));
    const edited = new Timeline(keys);
    const out = new Float64Array(16);
    edited.evaluate(out, 15, 'catmull-rom'); // packed once
    warmKeying('catmull-rom');
    edited.set(15, turn(7));
    edited.evaluate(out, 12, 'catmull-rom'); // the repack after the edit, right after the warm-up
    const fresh = new Timeline([...keys, { frame: 15, matrix: turn(7) }]);
    expect(Array.from(edited.packedData())).toEqual(Array.from(fresh.packedData()));
    const a = new Float64Array(16), b = new Float64Array(16);
    for (const f of [3, 12, 17, 26]) expect(Array.from(edited.evaluate(a, f, 'polar-slerp'))).toEqual(Array.from(fresh.evaluate(b, f, 'polar-slerp')));
  });
});
