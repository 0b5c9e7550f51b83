import { describe, expect, it } from 'vitest';
import { createEngine, parseScene, serializeScene } from '../../../src/scene';
import { applyEdit, keyPose, poseObject, removeKey, setFps, setObjectMode, setSceneMode, touched, type Edit, type Session } from '../../../src/ui/session/edits';
import { History } from '../../../src/ui/session/history';

const T = (x: number) => [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, 0, 0, 1];

function session(): Session {
  const text = JSON.stringify({
    format: 'inbetween-scene', version: 1, name: 'T',
    timeline: { fps: 24, start: 0, end: 20, interpolation: 'polar-slerp' },
    objects: [
      { name: 'A', parent: null, mesh: 'Cube', matrix: T(0), keyframes: [{ frame: 0, matrix: T(0) }, { frame: 10, matrix: T(10) }] },
      { name: 'B', parent: 'A', mesh: 'Sphere', matrix: T(1) },
    ],
  });
  const r = parseScene(text, 't.json');
  if (!r.ok) throw new Error(JSON.stringify(r.errors));
  const engine = createEngine(r.scene);
  engine.update();
  return { scene: r.scene, engine };
}

const history = (s: Session) => new History<Edit>((e, d) => applyEdit(s, e, d));

describe('edits', () => {
  it('keys the interpolated pose and undoes back to no key', () => {
    const s = session();
    s.engine.setFrame(5);
    s.engine.update();
    const h = history(s);
    h.record(keyPose(s, 0));
    expect(s.engine.timelineOf(0).frames()).toEqual([0, 5, 10]);
    expect(s.engine.timelineOf(0).matrixAt(5)![12]).toBeCloseTo(5, 12);
    h.undo();
    expect(s.engine.timelineOf(0).frames()).toEqual([0, 10]);
    h.redo();
    expect(s.engine.timelineOf(0).frames()).toEqual([0, 5, 10]);
  });

  it('keys an unkeyed pose, replacing a key, and undo brings the pose back', () => {
    const s = session();
    s.engine.setFrame(10);
    s.engine.update();
    const h = history(s);
    h.record(poseObject(s, 0, T(42)));
    s.engine.update();
    expect(s.engine.local(0)[12]).toBe(42);
    h.record(keyPose(s, 0));
    s.engine.update();
    expect(s.engine.timelineOf(0).matrixAt(10)![12]).toBe(42);
    h.undo(); // the key is 10 again, the object still shows the pose 42
    s.engine.update();
    expect(s.engine.timelineOf(0).matrixAt(10)![12]).toBe(10);
    expect(s.engine.local(0)[12]).toBe(42);
    h.undo(); // the pose goes
    s.engine.update();
    expect(s.engine.local(0)[12]).toBe(10);
    expect(s.engine.isPosed(0)).toBe(false);
  });

  it('undoing a pose returns to its frame', () => {
    const s = session();
    s.engine.setFrame(3);
    s.engine.update();
    const h = history(s);
    h.record(poseObject(s, 1, T(7)));
    s.engine.setFrame(8);
    s.engine.update();
    h.undo();
    expect(s.engine.frame).toBe(3);
    h.redo();
    s.engine.update();
    expect(s.engine.local(1)[12]).toBe(7);
  });

  it('removes a key but never the last one', () => {
    const s = session();
    s.engine.setFrame(10);
    const h = history(s);
    const e = removeKey(s, 0);
    expect(e).not.toBeNull();
    h.record(e!);
    expect(s.engine.timelineOf(0).frames()).toEqual([0]);
    s.engine.setFrame(0);
    expect(removeKey(s, 0)).toBeNull();
    s.engine.setFrame(4);
    h.undo();
    expect(s.engine.timelineOf(0).frames()).toEqual([0, 10]);
    s.engine.setFrame(7);
    expect(removeKey(s, 0)).toBeNull(); // no key at 7
  });

  it('mode and fps edits reach both the scene and the engine, and the saved text', () => {
    const s = session();
    const h = history(s);
    h.record(setSceneMode(s, 'step')!);
    h.record(setObjectMode(s, 1, 'catmull-rom')!);
    h.record(setFps(s, 30)!);
    expect(setSceneMode(s, 'step')).toBeNull();
    expect(s.engine.mode).toBe('step');
    expect(s.engine.modeOf(1)).toBe('catmull-rom');
    expect(s.engine.fps).toBe(30);
    const saved = JSON.parse(serializeScene(s.scene));
    expect(saved.timeline).toMatchObject({ fps: 30, interpolation: 'step' });
    expect(saved.objects[1].interpolation).toBe('catmull-rom');
    h.undo(); h.undo(); h.undo();
    expect(s.engine.mode).toBe('polar-slerp');
    expect(s.engine.modeOf(1)).toBe('polar-slerp');
    expect(s.scene.objects[1].interpolation).toBeNull();
    expect(s.engine.fps).toBe(24);
  });
});
