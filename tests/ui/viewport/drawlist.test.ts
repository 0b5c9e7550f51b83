import { describe, expect, it } from 'vitest';
import { createEngine, parseScene } from '../../../src/scene';
import { DrawList, type OverlayProvider } from '../../../src/ui/viewport/drawlist';

const T = (x: number) => [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, 0, 0, 1];

function setup() {
  const r = parseScene(JSON.stringify({
    format: 'inbetween-scene', version: 1, name: 'D',
    timeline: { fps: 24, start: 0, end: 10, interpolation: 'polar-slerp' },
    materials: [{ name: 'M', color: [1, 0, 0], shininess: 8 }],
    objects: [
      { name: 'Pivot', parent: null, mesh: null, matrix: T(1), keyframes: [{ frame: 0, matrix: T(0) }, { frame: 10, matrix: T(10) }] },
      { name: 'Ball', parent: 'Pivot', mesh: 'Sphere', material: 'M', matrix: T(1) },
    ],
  }), 'd.json');
  if (!r.ok) throw new Error('scene');
  const engine = createEngine(r.scene);
  engine.setFrame(5);
  engine.update();
  const draw = new DrawList();
  draw.setScene(r.scene, engine);
  return { draw, engine, scene: r.scene };
}

const camera = (view: Float64Array, proj: Float64Array) => {
  view.fill(0);
  proj.fill(0);
};

describe('DrawList', () => {
  it('draws objects with meshes only, viewing the engine\'s live world matrices', () => {
    const { draw, engine } = setup();
    expect(draw.objectOf).toEqual([1]);
    const frame = draw.build(800, 600, 1, true, camera, null, [], -1);
    const item = frame.panes[0].items[0];
    expect(item.mesh).toBe('Sphere');
    expect(item.world).toBe(engine.world(1));
    expect(Array.from(item.color)).toEqual([1, 0, 0]);
    expect(frame.panes[0].viewport).toEqual({ x: 0, y: 0, width: 800, height: 600 });
    engine.setFrame(10);
    engine.update();
    expect(item.world[12]).toBe(11); // pivot at 10, ball 1 further
  });

  it('lays out one pane per mode, side by side, each evaluating its mode', () => {
    const { draw } = setup();
    draw.layout(['step', 'linear-matrix']);
    draw.setSelected(1);
    const manipulator = { kind: 'translate' as const, origin: [0, 0, 0], basis: [1, 0, 0, 0, 1, 0, 0, 0, 1], size: 96, hovered: -1 };
    const frame = draw.build(801, 600, 7, false, camera, manipulator, [], 1);
    expect(frame.panes.map((p) => [p.viewport.x, p.viewport.width])).toEqual([[0, 401], [401, 400]]);
    const [step, linear] = frame.panes.map((p) => p.items[0]);
    expect(step.world[(step.offset ?? 0) + 12]).toBe(1); // step holds the key at 0
    expect(linear.world[(linear.offset ?? 0) + 12]).toBe(6); // halfway to 10, plus 1
    expect(step.selected).toBe(true);
    expect(frame.panes.every((p) => p.manipulator === null && p.grid === false)).toBe(true);
    expect(draw.paneAt(500, 801)).toBe(1);
  });

  it('marks exactly the selected object\'s item in every pane, through selection moves, groups, layouts and new scenes', () => {
    const r = parseScene(JSON.stringify({
      format: 'inbetween-scene', version: 1, name: 'S',
      timeline: { fps: 24, start: 0, end: 10, interpolation: 'polar-slerp' },
      objects: [
        { name: 'A', parent: null, mesh: 'Cube', matrix: T(0) },
        { name: 'G', parent: null, mesh: null, matrix: T(1) },
        { name: 'B', parent: 'G', mesh: 'Sphere', matrix: T(2) },
        { name: 'C', parent: null, mesh: 'Cube', matrix: T(3) },
      ],
    }), 's.json');
    if (!r.ok) throw new Error('scene');
    const engine = createEngine(r.scene);
    engine.update();
    const draw = new DrawList();
    draw.setScene(r.scene, engine);
    const marks = () => draw.frame.panes.map((p) => p.items.map((it) => it.selected));
    expect(draw.objectOf).toEqual([0, 2, 3]);
    draw.setSelected(2);
    expect(marks()).toEqual([[false, true, false]]);
    draw.setSelected(3);
    expect(marks()).toEqual([[false, false, true]]);
    draw.setSelected(1); // a group: no item to mark
    expect(marks()).toEqual([[false, false, false]]);
    draw.setSelected(0);
    draw.layout([null, 'step']);
    draw.setSelected(0); // as the studio does after a layout (new panes start unmarked)
    expect(marks()).toEqual([[true, false, false], [true, false, false]]);
    draw.setSelected(-1);
    expect(marks()).toEqual([[false, false, false], [false, false, false]]);
    draw.setSelected(3);
    draw.setSelected(99); // out of range: nothing
    expect(marks()).toEqual([[false, false, false], [false, false, false]]);
    draw.setSelected(3);
    const { scene: other, engine: e2 } = setup();
    draw.setScene(other, e2); // a new scene starts with nothing marked
    expect(marks()).toEqual([[false], [false]]);
  });

  it('asks overlay providers to fill emptied lists on every build', () => {
    const { draw } = setup();
    const seen: number[] = [];
    const provider: OverlayProvider = {
      contribute(pane, ctx) {
        seen.push(ctx.paneIndex);
        pane.lines.push({ points: [0, 0, 0, 1, 1, 1], color: [1, 1, 1] });
      },
    };
    draw.build(100, 100, 1, true, camera, null, [provider], -1);
    const frame = draw.build(100, 100, 2, true, camera, null, [provider], -1);
    expect(seen).toEqual([0, 0]);
    expect(frame.panes[0].lines).toHaveLength(1);
  });
});
