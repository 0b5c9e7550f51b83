// The studio's edits of a scene as reversible commands: keying the current
// pose, removing a key, posing an object (inspector field or manipulator
// drag), and changing the scene's or an object's interpolation mode or fps.
// Each function applies its edit at once and returns the Edit for the undo
// history (or null when nothing changed).
// Invariants: the scene model and the engine stay in step (the engine shares
// the objects' Timelines; modes and fps are written to both); undoing a key
// edit made over an unkeyed pose brings that pose back; undoing or redoing a
// pose returns to the frame it was made at, so the user sees what changed.
// Cost: O(keys of one timeline) per key edit; a pose edit copies 16 numbers.
import type { Engine, Mode } from '../../anim';
import type { Scene } from '../../scene';
import type { Edit } from './history';

/** The scene and the engine built over it. */
export interface Session {
  readonly scene: Scene;
  readonly engine: Engine;
}

/** Keys object i's current local matrix (pose included) at the current integer frame. */
export function keyPose(s: Session, i: number): Edit {
  const { engine } = s;
  const frame = Math.round(engine.frame);
  const timeline = engine.timelineOf(i);
  const pose = Float64Array.from(engine.local(i));
  const posed = engine.isPosed(i);
  const before = timeline.matrixAt(frame);
  const apply = () => timeline.set(frame, pose);
  apply();
  return {
    label: `key ${engine.nameOf(i)} at ${frame}`,
    redo: apply,
    undo: () => {
      if (before) timeline.set(frame, before);
      else timeline.remove(frame);
      if (posed) restorePose(engine, i, frame, pose);
    },
  };
}

/** Removes object i's key at the current frame; null when there is none or it is the last. */
export function removeKey(s: Session, i: number): Edit | null {
  const { engine } = s;
  const frame = Math.round(engine.frame);
  const timeline = engine.timelineOf(i);
  const before = timeline.matrixAt(frame);
  if (!before || !timeline.remove(frame)) return null;
  return {
    label: `remove key of ${engine.nameOf(i)} at ${frame}`,
    undo: () => timeline.set(frame, before),
    redo: () => void timeline.remove(frame),
  };
}

/** Where a pose edit started: the local matrix and whether it was an unkeyed pose. */
export interface PoseStart {
  readonly matrix: ArrayLike<number>;
  readonly posed: boolean;
}

/**
 * Holds object i at local matrix `m` (unkeyed) at the current frame. `from`
 * is the state before the edit when the object was already moved live (a
 * manipulator drag); by default it is the object's state now.
 */
export function poseObject(s: Session, i: number, m: ArrayLike<number>, label = 'pose', from?: PoseStart): Edit {
  const { engine } = s;
  const frame = engine.frame;
  const after = Float64Array.from(m);
  const before = Float64Array.from(from?.matrix ?? engine.local(i));
  const wasPosed = from?.posed ?? engine.isPosed(i);
  engine.setPose(i, after);
  return {
    label: `${label} ${engine.nameOf(i)}`,
    redo: () => {
      engine.setFrame(frame);
      engine.setPose(i, after);
    },
    undo: () => {
      engine.setFrame(frame);
      if (wasPosed) engine.setPose(i, before);
      else engine.invalidate(i);
    },
  };
}

/** Sets the scene-wide interpolation mode. */
export function setSceneMode(s: Session, mode: Mode): Edit | null {
  const before = s.scene.timeline.interpolation;
  if (before === mode) return null;
  const apply = (m: Mode) => {
    s.scene.timeline.interpolation = m;
    s.engine.setMode(m);
  };
  apply(mode);
  return { label: `interpolation ${mode}`, redo: () => apply(mode), undo: () => apply(before) };
}

/** Sets object i's own interpolation mode (null: follow the scene). */
export function setObjectMode(s: Session, i: number, mode: Mode | null): Edit | null {
  const object = s.scene.objects[i];
  const before = object.interpolation;
  if (before === mode) return null;
  const apply = (m: Mode | null) => {
    object.interpolation = m;
    s.engine.setNodeMode(i, m);
  };
  apply(mode);
  return { label: `${object.name} interpolation ${mode ?? 'scene'}`, redo: () => apply(mode), undo: () => apply(before) };
}

/** Sets the playback rate. */
export function setFps(s: Session, fps: number): Edit | null {
  const before = s.scene.timeline.fps;
  if (before === fps) return null;
  const apply = (v: number) => {
    s.scene.timeline.fps = v;
    s.engine.fps = v;
  };
  apply(fps);
  return { label: `${fps} fps`, redo: () => apply(fps), undo: () => apply(before) };
}

/** Puts back an unkeyed pose after a timeline change (which drops poses) at `frame`. */
function restorePose(engine: Engine, i: number, frame: number, pose: Float64Array): void {
  engine.setFrame(frame);
  engine.update(); // consume the timeline's new version first, or the next update drops the pose
  engine.setPose(i, pose);
}
