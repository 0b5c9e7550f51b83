// Issue 10's "done" check through the engine: a 180° turn eased in and out
// (and under the other bezier presets) still turns rigidly about one axis at
// every frame — the local matrix stays a proper rotation (no stretch, no
// shear), the axis n is fixed (R·n = n), and under polar-slerp the angle is
// 180° x the ease of the frame, so only the speed along the arc changes.
import { describe, expect, it } from 'vitest';
import { Engine, Timeline, applyEase, type Ease, type Mode } from '../../src/anim';

const n = [1 / 3, 2 / 3, 2 / 3]; // a unit axis off the coordinate axes

/** The 180° turn about n: 2nnᵀ - I, column-major 4x4. */
function halfTurn(): number[] {
  const m = new Array(16).fill(0);
  for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) m[c * 4 + r] = 2 * n[r] * n[c] - (r === c ? 1 : 0);
  m[15] = 1;
  return m;
}

const I = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];

function engineFor(ease: Ease, mode: Mode): Engine {
  const timeline = new Timeline([{ frame: 0, matrix: I, ease }, { frame: 20, matrix: halfTurn() }]);
  return new Engine([{ name: 'turner', parent: -1, timeline, mode: null }], { start: 0, end: 20, fps: 24, mode });
}

/** The angle (degrees) of a rotation matrix's 3x3 block: acos((trace - 1) / 2). */
function angleOf(m: Float64Array): number {
  const c = Math.min(1, Math.max(-1, (m[0] + m[5] + m[10] - 1) / 2));
  return (Math.acos(c) * 180) / Math.PI;
}

function expectRigidAboutN(m: Float64Array): void {
  for (let a = 0; a < 3; a++) {
    for (let b = 0; b < 3; b++) {
      const dot = m[a * 4] * m[b * 4] + m[a * 4 + 1] * m[b * 4 + 1] + m[a * 4 + 2] * m[b * 4 + 2];
      expect(Math.abs(dot - (a === b ? 1 : 0)), `columns ${a}·${b}`).toBeLessThan(1e-12);
    }
  }
  const det = m[0] * (m[5] * m[10] - m[9] * m[6]) - m[4] * (m[1] * m[10] - m[9] * m[2]) + m[8] * (m[1] * m[6] - m[5] * m[2]);
  expect(det).toBeCloseTo(1, 12);
  for (let r = 0; r < 3; r++) {
    const rn = m[r] * n[0] + m[4 + r] * n[1] + m[8 + r] * n[2];
    expect(Math.abs(rn - n[r]), 'R·n = n').toBeLessThan(1e-12);
  }
  expect([m[12], m[13], m[14]]).toEqual([0, 0, 0]);
}

describe('a 180° turn eased in and out', () => {
  for (const mode of ['polar-slerp', 'catmull-rom'] as const) {
    for (const ease of ['ease-in-out', 'ease', 'ease-in', 'ease-out'] as const) {
      it(`${mode}, ${ease}: rigid about one axis at every quarter frame, the angle rising 0 to 180`, () => {
        const engine = engineFor(ease, mode);
        let last = -1;
        for (let k = 0; k <= 80; k++) {
          engine.setFrame(k / 4);
          engine.update();
          const m = engine.local(0);
          expectRigidAboutN(m);
          const angle = angleOf(m);
          expect(angle).toBeGreaterThanOrEqual(last - 1e-9);
          if (mode === 'polar-slerp') expect(angle).toBeCloseTo(180 * applyEase(ease, k / 80), 6);
          last = angle;
        }
        expect(last).toBeCloseTo(180, 9);
      });
    }
  }

  it('polar-slerp ease-in-out at literal frames: 5 -> 180 x 0.1291619310473198, 10 -> 90', () => {
    const engine = engineFor('ease-in-out', 'polar-slerp');
    engine.setFrame(5);
    engine.update();
    expect(angleOf(engine.local(0))).toBeCloseTo(180 * 0.1291619310473198, 6);
    engine.setFrame(10);
    engine.update();
    expect(angleOf(engine.local(0))).toBeCloseTo(90, 9);
  });
});
