import { describe, expect, it } from 'vitest';
import { mat4 } from 'gl-matrix';
import { beginDrag, createDrag, dragTo } from '../../src/render/handledrag';
import { hitManipulator } from '../../src/render/handlehit';
import { manipulatorBasis, manipulatorScale } from '../../src/render/manipulate';
import type { Manipulator } from '../../src/render/frame';

const f64 = (n: number) => new Float64Array(n);
const near = (a: ArrayLike<number>, b: ArrayLike<number>, digits = 9) => Array.from(b).forEach((v, i) => expect(a[i], `element ${i}`).toBeCloseTo(v, digits));
const I = () => mat4.identity(f64(16));
const T = (x: number, y: number, z: number) => mat4.fromTranslation(f64(16), [x, y, z]);
const down = [0, 0, -1];
/** A ray straight down -Z through (x, y). */
const at = (x: number, y: number) => [x, y, 10];

// Camera at z = 10 looking -Z with a 90° frustum in a 200 x 200 pane: a point at depth 10
// projects to (100 + 10 x, 100 - 10 y) pixels.
const view = T(0, 0, -10);
const proj = mat4.perspective(f64(16), Math.PI / 2, 1, 0.1, 100);

describe('manipulatorScale', () => {
  it('gives the world length of sizePx pixels at the origin depth', () => {
    expect(manipulatorScale([0, 0, 0], view, proj, 200, 100)).toBeCloseTo(10, 9);
    expect(manipulatorScale([0, 0, 5], view, proj, 200, 100)).toBeCloseTo(5, 9);
    const ortho = mat4.ortho(f64(16), -4, 4, -2, 2, 0.1, 100);
    expect(manipulatorScale([0, 0, 3], view, ortho, 100, 50)).toBeCloseTo(2, 9);
  });
});

describe('manipulatorBasis', () => {
  it('is the identity in world space and the parent axes, normalized, in parent space', () => {
    const parent = mat4.fromRotation(f64(16), Math.PI / 2, [0, 0, 1]);
    mat4.scale(parent, parent, [3, 2, 0]);
    expect(Array.from(manipulatorBasis(f64(9), 'world', parent))).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
    near(manipulatorBasis(f64(9), 'parent', parent), [0, 1, 0, -1, 0, 0, 0, 0, 1]);
  });
});

describe('hitManipulator', () => {
  const m: Manipulator = { kind: 'translate', origin: [0, 0, 0], basis: [1, 0, 0, 0, 1, 0, 0, 0, 1], size: 100, hovered: -1 };
  it('finds the translate arrow under the pointer within the tolerance', () => {
    // X handle spans pixels 115..200 at y = 100, Y handle 85..0 at x = 100.
    expect(hitManipulator(m, view, proj, 200, 200, 150, 103)).toBe(0);
    expect(hitManipulator(m, view, proj, 200, 200, 102, 50)).toBe(1);
    expect(hitManipulator(m, view, proj, 200, 200, 150, 120)).toBe(-1);
    expect(hitManipulator(m, view, proj, 200, 200, 150, 120, 25)).toBe(0);
    // The Z handle points at the camera and covers the centre...
    expect(hitManipulator(m, view, proj, 200, 200, 100, 100)).toBe(2);
    // ...unless it reaches behind the camera (clip w <= 0): then it is not hit, and the others are 22.5 px away.
    expect(hitManipulator({ ...m, size: 150 }, view, proj, 200, 200, 100, 100)).toBe(-1);
  });

  it('finds rotate rings', () => {
    const r = { ...m, kind: 'rotate' as const };
    // The Z ring (radius 9 world units in XY) passes 90 px from the centre; at 45° it is away from the edge-on X and Y rings.
    const c = 90 * Math.SQRT1_2;
    expect(hitManipulator(r, view, proj, 200, 200, 100 + c, 100 - c)).toBe(2);
    expect(hitManipulator(r, view, proj, 200, 200, 100 + c * 0.5, 100 - c * 0.5)).toBe(-1);
    // The X ring lies in the YZ plane, seen edge-on: a vertical line through x = 100.
    expect(hitManipulator(r, view, proj, 200, 200, 101, 60)).toBe(0);
  });
});

describe('translate drag', () => {
  it('world space: moves along the world axis by the pointer travel', () => {
    const d = createDrag();
    expect(beginDrag(d, 'translate', 0, 'world', T(1, 2, 3), I(), at(1, 0), down)).toBe(true);
    const out = f64(16);
    expect(dragTo(out, d, at(4, 7), down)).toBe(true);
    near(out, T(4, 2, 3));
  });

  it('world space under a rotated parent: the world move is mapped into the parent', () => {
    const parent = mat4.fromRotation(f64(16), Math.PI / 2, [0, 0, 1]);
    const d = createDrag();
    beginDrag(d, 'translate', 0, 'world', T(1, 0, 0), parent, at(0, 1), down); // object sits at world (0, 1, 0)
    const out = f64(16);
    dragTo(out, d, at(2, 1), down);
    near(out, T(1, -2, 0)); // world (2, 1, 0) = R(90°) (1, -2, 0)
  });

  it('parent space: moves along the parent axis in parent units', () => {
    const parent = mat4.fromScaling(f64(16), [2, 1, 1]);
    const d = createDrag();
    beginDrag(d, 'translate', 0, 'parent', T(1, 0, 0), parent, at(2, 0), down); // object at world (2, 0, 0)
    const out = f64(16);
    dragTo(out, d, at(6, 0), down); // 4 world units = 2 parent units
    near(out, T(3, 0, 0));
  });
});

describe('rotate drag', () => {
  const fromAbove = (x: number, z: number) => [[x, 10, z], [0, -1, 0]] as const;

  it('turns about the axis by the angle swept in its plane', () => {
    const d = createDrag();
    const [o0, r0] = fromAbove(0, 1);
    expect(beginDrag(d, 'rotate', 1, 'world', I(), I(), o0, r0)).toBe(true);
    const out = f64(16);
    const [o1, r1] = fromAbove(1, 0);
    dragTo(out, d, o1, r1);
    near(out, [0, 0, -1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1]); // R_y(90°): z -> x
  });

  it('turns about the object origin and unwraps full turns', () => {
    const d = createDrag();
    const [o0, r0] = fromAbove(5, 1);
    beginDrag(d, 'rotate', 1, 'world', T(5, 0, 0), I(), o0, r0);
    const out = f64(16);
    for (let n = 1; n <= 5; n++) {
      const a = (2 * Math.PI * n) / 5;
      const [o, r] = fromAbove(5 + Math.sin(a), Math.cos(a));
      dragTo(out, d, o, r);
    }
    expect(d.last - d.start).toBeCloseTo(2 * Math.PI, 12);
    near(out, T(5, 0, 0));
    const [o, r] = fromAbove(6, 0);
    dragTo(out, d, o, r);
    expect(d.last - d.start).toBeCloseTo(2.5 * Math.PI, 12);
    near(out.subarray(12, 15), [5, 0, 0]);
  });

  it('parent space: angles are measured in the parent coordinates', () => {
    // Parent stretches X by 2: the ring is an ellipse in the world, and the world point (2, 0, 0)
    // is parent (1, 0, 0), 90° from parent (0, 0, 1).
    const parent = mat4.fromScaling(f64(16), [2, 1, 1]);
    const d = createDrag();
    const [o0, r0] = fromAbove(0, 1);
    beginDrag(d, 'rotate', 1, 'parent', I(), parent, o0, r0);
    const out = f64(16);
    const [o1, r1] = fromAbove(2, 0);
    dragTo(out, d, o1, r1);
    near(out, [0, 0, -1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1]);
  });

  it('cannot start on a ring seen edge-on', () => {
    const d = createDrag();
    expect(beginDrag(d, 'rotate', 1, 'world', I(), I(), [0, 0, 10], [0, 0, -1])).toBe(false);
    expect(dragTo(f64(16), d, [1, 10, 0], [0, -1, 0])).toBe(false);
  });
});

describe('scale drag', () => {
  it('multiplies the stretch along the world axis about the origin', () => {
    const d = createDrag();
    beginDrag(d, 'scale', 0, 'world', T(1, 0, 0), I(), at(3, 0), down); // grabbed 2 units out
    const out = f64(16);
    dragTo(out, d, at(5, 0), down); // now 4 units out: factor 2
    near(out, [2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 1]);
  });

  it('world-axis scale of a turned object shears its local frame', () => {
    const local = mat4.fromRotation(f64(16), Math.PI / 4, [0, 0, 1]);
    const d = createDrag();
    beginDrag(d, 'scale', 0, 'world', local, I(), at(1, 0), down);
    const out = f64(16);
    dragTo(out, d, at(2, 0), down);
    const c = Math.SQRT1_2;
    near(out, [2 * c, c, 0, 0, -2 * c, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
  });

  it('parent space scales along the parent axis', () => {
    const parent = mat4.fromRotation(f64(16), Math.PI / 2, [0, 0, 1]); // parent X is world Y
    const d = createDrag();
    beginDrag(d, 'scale', 0, 'parent', I(), parent, at(0, 2), down);
    const out = f64(16);
    dragTo(out, d, at(0, 3), down);
    near(out, mat4.fromScaling(f64(16), [1.5, 1, 1]));
  });

  it('clamps the factor away from zero, keeping its sign', () => {
    const d = createDrag();
    beginDrag(d, 'scale', 0, 'world', I(), I(), at(2, 0), down);
    const out = f64(16);
    dragTo(out, d, at(0, 0), down);
    expect(out[0]).toBeCloseTo(1e-3, 12);
    dragTo(out, d, at(-2, 0), down);
    expect(out[0]).toBeCloseTo(-1, 12);
  });

  it('cannot start at the origin', () => {
    expect(beginDrag(createDrag(), 'scale', 0, 'world', I(), I(), at(0, 0), down)).toBe(false);
  });
});

describe('singular parents', () => {
  it('world space needs an invertible parent; parent space does not', () => {
    const flat = mat4.fromScaling(f64(16), [1, 1, 0]);
    const d = createDrag();
    expect(beginDrag(d, 'translate', 0, 'world', I(), flat, at(0, 0), down)).toBe(false);
    expect(beginDrag(d, 'translate', 0, 'parent', I(), flat, at(0, 0), down)).toBe(true);
    const out = f64(16);
    dragTo(out, d, at(1, 0), down);
    near(out, T(1, 0, 0));
  });

  it('leaves out untouched when the ray runs along the axis', () => {
    const d = createDrag();
    beginDrag(d, 'translate', 0, 'world', I(), I(), at(0, 0), down);
    const out = new Float64Array(16).fill(7);
    expect(dragTo(out, d, [-5, 0, 0], [1, 0, 0])).toBe(false);
    expect(out[0]).toBe(7);
  });
});
