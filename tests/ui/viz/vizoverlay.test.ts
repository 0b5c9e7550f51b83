// Ghosts and motion path as the overlay provider puts them into a pane.
import { describe, expect, it } from 'vitest';
import { Engine } from '../../../src/anim/engine';
import { Timeline } from '../../../src/anim/timeline';
import type { Mode } from '../../../src/anim/mode';
import type { Scene } from '../../../src/scene';
import type { OverlayContext, StudioPane } from '../../../src/ui/viewport/drawlist';
import { GHOST_AFTER, GHOST_BEFORE, MotionOverlay } from '../../../src/ui/viz/vizoverlay';

const I = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
const tr = (x: number, y: number, z: number) => [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, y, z, 1];

/** A group P at (0,1,0) holding a cube C moving from x = 0 (frame 0) to x = 10 (frame 10); range 0..20, at frame 5. */
function setup(selected: number): { ctx: OverlayContext; engine: Engine } {
  const engine = new Engine([
    { name: 'P', parent: -1, timeline: new Timeline([{ frame: 0, matrix: tr(0, 1, 0) }]), mode: null },
    { name: 'C', parent: 0, timeline: new Timeline([{ frame: 0, matrix: I }, { frame: 10, matrix: tr(10, 0, 0) }]), mode: null },
  ], { start: 0, end: 20, fps: 24, mode: 'polar-slerp' });
  engine.setFrame(5);
  engine.update();
  const scene = { objects: [{ name: 'P', mesh: null }, { name: 'C', mesh: 'Cube' }] } as unknown as Scene;
  return { ctx: { scene, engine, selected, paneIndex: 0 }, engine };
}
function pane(mode: Mode | null = null): StudioPane {
  return { mode, ghosts: [], lines: [], dots: [] } as unknown as StudioPane;
}
const at = (m: ArrayLike<number>) => [m[12], m[13], m[14]];

describe('MotionOverlay', () => {
  it('adds nothing when both features are off or nothing is selected', () => {
    const overlay = new MotionOverlay();
    const p = pane();
    overlay.contribute(p, setup(1).ctx);
    overlay.ghosts = overlay.path = true;
    overlay.contribute(p, setup(-1).ctx);
    expect([p.ghosts.length, p.lines.length, p.dots.length]).toEqual([0, 0, 0]);
  });
  it('draws the path with a dot per frame and a marker per key, in world space', () => {
    const overlay = new MotionOverlay();
    overlay.path = true;
    const p = pane();
    overlay.contribute(p, setup(1).ctx);
    expect(p.lines).toHaveLength(1);
    expect(p.lines[0].count).toBe(81);
    const [frameDots, keyDots] = p.dots;
    expect(frameDots.count).toBe(21);
    expect(Array.from(frameDots.points).slice(21, 24)).toEqual([7, 1, 0]);
    expect(keyDots.count).toBe(2);
    expect(Array.from(keyDots.points).slice(0, 6)).toEqual([0, 1, 0, 10, 1, 0]);
  });
  it('ghosts the keys and every 4th frame around the current one, tinted before / after', () => {
    const overlay = new MotionOverlay();
    overlay.ghosts = true;
    const p = pane();
    overlay.contribute(p, setup(1).ctx);
    // keys 0, 10; around 5: 1, 9, 13, 17 (-3 and -7 fall outside the range)
    expect(p.ghosts.map((g) => at(g.world)[0])).toEqual([0, 1, 9, 10, 10, 10]);
    expect(p.ghosts.map((g) => Array.from(g.color).slice(0, 3))).toEqual(
      [GHOST_BEFORE, GHOST_BEFORE, GHOST_AFTER, GHOST_AFTER, GHOST_AFTER, GHOST_AFTER]);
    expect(p.ghosts[0].color[3]).toBeGreaterThan(p.ghosts[1].color[3]);
    expect(p.ghosts.every((g) => g.mesh === 'Cube')).toBe(true);
  });
  it('ghosts a group through its descendants with meshes', () => {
    const overlay = new MotionOverlay();
    overlay.ghosts = true;
    const p = pane();
    overlay.contribute(p, setup(0).ctx);
    // P's only key is 0; around 5: 1, 9, 13, 17. C is at x = f up to 10, then holds.
    expect(p.ghosts.map((g) => at(g.world))).toEqual([[0, 1, 0], [1, 1, 0], [9, 1, 0], [10, 1, 0], [10, 1, 0]]);
  });
  it('follows the pane\'s mode in the compare view', () => {
    const overlay = new MotionOverlay();
    overlay.path = true;
    const a = pane('linear-matrix'), b = pane('catmull-rom');
    const { ctx } = setup(1);
    overlay.contribute(a, ctx);
    overlay.contribute(b, ctx);
    expect(a.lines[0].color).not.toEqual(b.lines[0].color);
    // catmull-rom eases in: at frame 1 it is at 10(0.05 + 0.015 - 0.001) = 0.64
    expect(b.dots[0].points[3]).toBeCloseTo(0.64, 12);
    expect(a.dots[0].points[3]).toBeCloseTo(1, 12);
  });
});
