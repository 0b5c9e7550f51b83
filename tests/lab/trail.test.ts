// Corner trails of the lab's blends: straight for elementwise, round for polar.
import { describe, expect, it } from 'vitest';
import { createPolar, decompose2 } from '../../src/lab/blend';
import { parseMatrix } from '../../src/lab/pose';
import { createTrail, traceLinear, tracePolar, trailReach, TRAIL_SAMPLES } from '../../src/lab/trail';

const m = (text: string) => parseMatrix(text) as Float64Array;
/** Corner k's sample j of a trail. */
const at = (trail: Float64Array, k: number, j: number) => [trail[2 * (k * TRAIL_SAMPLES + j)], trail[2 * (k * TRAIL_SAMPLES + j) + 1]];
const MID = (TRAIL_SAMPLES - 1) / 2;

describe('corner trails of a 90° turn', () => {
  const m0 = m('1 0 0 1'), m1 = m('0 -1 1 0');
  it('elementwise: corner (1,0) goes straight from (1,0) to (0,1), through (0.5,0.5)', () => {
    const trail = traceLinear(createTrail(), m0, m1);
    expect(at(trail, 0, 0)).toEqual([1, 0]);
    expect(at(trail, 0, MID)).toEqual([0.5, 0.5]);
    expect(at(trail, 0, TRAIL_SAMPLES - 1)).toEqual([0, 1]);
    expect(trailReach(trail)).toBeCloseTo(Math.SQRT2, 12);
  });
  it('polar: every corner keeps its distance from the origin', () => {
    const trail = tracePolar(createTrail(), decompose2(createPolar(), m0), decompose2(createPolar(), m1));
    for (let j = 0; j < TRAIL_SAMPLES; j++) {
      expect(Math.hypot(...at(trail, 0, j))).toBeCloseTo(1, 12);
      expect(Math.hypot(...at(trail, 1, j))).toBeCloseTo(Math.SQRT2, 12);
    }
    const [x, y] = at(trail, 0, MID);
    expect(x).toBeCloseTo(Math.SQRT1_2, 12);
    expect(y).toBeCloseTo(Math.SQRT1_2, 12);
  });
});
