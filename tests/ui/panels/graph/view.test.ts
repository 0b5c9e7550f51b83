// The graph editor's geometry (src/ui/panels/graph/view.ts): frames and
// values to pixels and back, zoom about the pointer, pan, handle positions
// from eases, the curve a handle drag makes (x clamped to [0, 1], y to
// [-1, 2], rounded), and which key a preset goes to.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { isEase } from '../../../../src/anim';
import {
  HOLD_HANDLES, LINEAR_HANDLES, MIN_SPAN, dragHandle, fitWindow, frameToX, handlePoint, panWindow, paddedRange, targetKey,
  valueToY, xToFrame, yToValue, zoomWindow, type Lane,
} from '../../../../src/ui/panels/graph/view';

const box = { left: 40, width: 600 };

describe('time window', () => {
  it('maps frames to pixels and back', () => {
    const w = { from: 0, to: 30 };
    expect(frameToX(w, box, 0)).toBe(40);
    expect(frameToX(w, box, 15)).toBe(340);
    expect(frameToX(w, box, 30)).toBe(640);
    expect(xToFrame(w, box, 340)).toBe(15);
    fc.assert(fc.property(fc.double({ min: -1e3, max: 1e3, noNaN: true }), (f) => Math.abs(xToFrame(w, box, frameToX(w, box, f)) - f) < 1e-9));
  });

  it('fits a range with a margin, and never narrower than MIN_SPAN', () => {
    expect(fitWindow(0, 100)).toEqual({ from: -2, to: 102 });
    const one = fitWindow(5, 5, 0);
    expect(one.to - one.from).toBe(MIN_SPAN);
  });

  it('zooms about the pointer frame, which stays at the same pixel', () => {
    const w = { from: 0, to: 40 };
    const z = zoomWindow({ from: 0, to: 0 }, w, 0.5, 10, 1000);
    expect(z).toEqual({ from: 5, to: 25 });
    expect(frameToX(z, box, 10)).toBeCloseTo(frameToX(w, box, 10), 12);
    expect(zoomWindow({ from: 0, to: 0 }, w, 1e-6, 10, 1000).to - zoomWindow({ from: 0, to: 0 }, w, 1e-6, 10, 1000).from).toBe(MIN_SPAN);
    const out = zoomWindow({ from: 0, to: 0 }, w, 100, 0, 160);
    expect(out).toEqual({ from: 0, to: 160 });
  });

  it('pans by frames, zoom and pan may alias their input', () => {
    const w = { from: 0, to: 40 };
    expect(panWindow(w, w, 7)).toBe(w);
    expect(w).toEqual({ from: 7, to: 47 });
    expect(zoomWindow(w, w, 2, 7, 1000)).toEqual({ from: 7, to: 87 });
  });
});

describe('lanes', () => {
  const lane: Lane = { top: 100, height: 80, lo: -1, hi: 2 };
  it('maps values to pixels (lo at the bottom) and back', () => {
    expect(valueToY(lane, -1)).toBe(180);
    expect(valueToY(lane, 2)).toBe(100);
    expect(valueToY(lane, 0.5)).toBe(140);
    expect(yToValue(lane, 140)).toBe(0.5);
  });

  it('pads ranges; a flat range gets a unit band', () => {
    expect(paddedRange(0, 10)).toEqual([-0.8, 10.8]);
    expect(paddedRange(3, 3)).toEqual([2.5, 3.5]);
    expect(paddedRange(Infinity, -Infinity)).toEqual([-1, 1]);
  });
});

describe('handles', () => {
  it('sit at the control points, scaled over the segment', () => {
    expect(handlePoint('ease-in', 1, 10, 30)).toEqual({ frame: 10 + 0.42 * 20, value: 0 });
    expect(handlePoint('ease-in', 2, 10, 30)).toEqual({ frame: 30, value: 1 });
    expect(handlePoint([0.2, -0.5, 0.9, 1.8], 2, 0, 10)).toEqual({ frame: 9, value: 1.8 });
    expect(handlePoint('linear', 1, 0, 30)).toEqual({ frame: 10, value: 1 / 3 });
    expect(handlePoint('hold', 2, 0, 30)).toEqual({ frame: 20, value: 0 });
    expect(LINEAR_HANDLES).toEqual([1 / 3, 1 / 3, 2 / 3, 2 / 3]);
    expect(HOLD_HANDLES).toEqual([1 / 3, 0, 2 / 3, 0]);
  });

  it('a drag sets that handle from the frame and value, keeping the other', () => {
    expect(dragHandle('ease-in-out', 1, 10, 30, 15, 0.25)).toEqual([0.25, 0.25, 0.58, 1]);
    expect(dragHandle('ease-in-out', 2, 10, 30, 20, 0.75)).toEqual([0.42, 0, 0.5, 0.75]);
    expect(dragHandle('linear', 2, 0, 3, 1, 0.1234)).toEqual([0.333, 0.333, 0.333, 0.123]);
    expect(dragHandle('hold', 1, 0, 10, 5, -0.0001)).toEqual([0.5, 0, 0.667, 0]);
    expect(Object.is(dragHandle('hold', 1, 0, 10, 5, -0.0001)[1], 0)).toBe(true);
  });

  it('clamps x to [0, 1] and y to [-1, 2]', () => {
    expect(dragHandle('ease', 1, 10, 20, 5, -3)).toEqual([0, -1, 0.25, 1]);
    expect(dragHandle('ease', 2, 10, 20, 99, 7)).toEqual([0.25, 0.1, 1, 2]);
  });

  it('every drag anywhere makes a valid ease, and pixel -> handle -> pixel comes back within rounding', () => {
    const w = { from: -5, to: 45 };
    const lane: Lane = { top: 20, height: 100, lo: -0.3, hi: 1.3 };
    fc.assert(fc.property(fc.double({ min: -500, max: 1500, noNaN: true }), fc.double({ min: -500, max: 500, noNaN: true }),
      fc.constantFrom<1 | 2>(1, 2), (x, y, which) => {
        const c = dragHandle('ease-out', which, 10, 30, xToFrame(w, box, x), yToValue(lane, y));
        if (!isEase(c)) return false;
        const p = handlePoint(c, which, 10, 30);
        const px = frameToX(w, box, p.frame), py = valueToY(lane, p.value);
        const inX = x >= frameToX(w, box, 10) && x <= frameToX(w, box, 30);
        const inY = y >= valueToY(lane, 2) && y <= valueToY(lane, -1);
        // within the clamps the handle lands under the pointer (rounding: 0.001 of the segment / of a unit)
        return (!inX || Math.abs(px - x) <= 0.0006 * 12 * 20 + 1e-9) && (!inY || Math.abs(py - y) <= 0.0006 * 62.5 + 1e-9);
      }));
  });
});

describe('which key a preset goes to', () => {
  it('the key whose segment holds the frame; the first key before every key', () => {
    const keys = [0, 10, 20];
    expect(targetKey(keys, 0)).toBe(0);
    expect(targetKey(keys, 9)).toBe(0);
    expect(targetKey(keys, 10)).toBe(10);
    expect(targetKey(keys, 19.5)).toBe(10);
    expect(targetKey(keys, 25)).toBe(20);
    expect(targetKey([5, 10], 2)).toBe(5);
  });
});
