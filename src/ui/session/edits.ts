// The studio's edits of a scene as plain data: each Edit lists its changes
// (key slots of one object before and after, an unkeyed pose, an object's or
// the scene's mode, the fps) and applyEdit replays it either way. Being data,
// an edit can be stored by the autosave and replayed after a reload, and its
// changes say exactly which objects it touched.
// Invariants: the scene model and the engine stay in step (the engine shares
// the objects' Timelines; modes and fps are written to both); a key slot's
// `before` / `after` is the whole key at that frame or null (no key); undoing
// a key edit made over an unkeyed pose brings that pose back; undoing or
// redoing an edit made at a frame returns to that frame, so the user sees what
// changed; edits hold copies, never live engine buffers.
// Cost: O(slots) per key change (each Timeline.set/remove is O(keys of that
// timeline)); a pose change copies 16 numbers.
import type { Ease, Engine, Mode } from '../../anim';
import type { Scene } from '../../scene';
import { type PlaybackFields, samePlayback, writePlayback } from './playfields';

/** The scene and the engine built over it. */
export interface Session {
  readonly scene: Scene;
  readonly engine: Engine;
}

/** A key's content (an absent ease is linear). */
export interface KeyValue {
  readonly matrix: readonly number[];
  readonly ease?: Ease;
}

/** One (object, frame) key slot before and after an edit; null: no key there. */
export interface KeySlot {
  readonly frame: number;
  readonly before: KeyValue | null;
  readonly after: KeyValue | null;
}

/** One part of an edit. */
export type Change =
  | { readonly kind: 'keys'; readonly object: number; readonly slots: readonly KeySlot[] }
  | { readonly kind: 'pose'; readonly object: number; readonly before: readonly number[] | null; readonly after: readonly number[] | null }
  | { readonly kind: 'object-mode'; readonly object: number; readonly before: Mode | null; readonly after: Mode | null }
  | { readonly kind: 'scene-mode'; readonly before: Mode; readonly after: Mode }
  | { readonly kind: 'fps'; readonly before: number; readonly after: number }
  | { readonly kind: 'playback'; readonly before: PlaybackFields; readonly after: PlaybackFields };

/** A reversible edit: what the undo history and the autosave keep. */
export interface Edit {
  readonly label: string;
  /** The frame the edit was made at (undo and redo return there), or null. */
  readonly frame: number | null;
  readonly changes: readonly Change[];
}

/** Which way to replay an edit. */
export type Direction = 'undo' | 'redo';

/**
 * Applies an edit's changes for `direction`: scene and key changes first (in
 * order for redo, reversed for undo), then poses, which a key change would
 * otherwise drop.
 */
export function applyEdit(s: Session, edit: Edit, direction: Direction): void {
  const { engine } = s;
  if (edit.frame !== null) engine.setFrame(edit.frame);
  const list = direction === 'redo' ? edit.changes : [...edit.changes].reverse();
  let poses = false;
  for (const c of list) {
    if (c.kind === 'pose') poses = true;
    else applyChange(s, c, direction);
  }
  if (!poses) return;
  engine.update(); // consume the timelines' new versions first, or the next update drops the poses
  for (const c of list) {
    if (c.kind !== 'pose') continue;
    const m = direction === 'redo' ? c.after : c.before;
    if (m) engine.setPose(c.object, m);
    else engine.invalidate(c.object);
  }
}

/** The objects an edit touches (for the autosave and panels), or 'scene' for scene-wide fields. */
export function touched(edit: Edit): { objects: Set<number>; scene: boolean } {
  const objects = new Set<number>();
  let scene = false;
  for (const c of edit.changes) {
    if (c.kind === 'keys' || c.kind === 'object-mode') objects.add(c.object);
    else if (c.kind === 'scene-mode' || c.kind === 'fps' || c.kind === 'playback') scene = true;
  }
  return { objects, scene };
}

/** Keys object i's current local matrix (pose included) at the current integer frame. */
export function keyPose(s: Session, i: number): Edit {
  const { engine } = s;
  const frame = Math.round(engine.frame);
  const pose = Array.from(engine.local(i));
  const posed = engine.isPosed(i);
  const before = keyAt(engine, i, frame);
  // keying over a key keeps that key's ease
  const changes: Change[] = [{ kind: 'keys', object: i, slots: [{ frame, before, after: { matrix: pose, ease: before?.ease ?? 'linear' } }] }];
  if (posed) changes.push({ kind: 'pose', object: i, before: pose, after: null });
  return perform(s, { label: `key ${engine.nameOf(i)} at ${frame}`, frame, changes });
}

/** Removes object i's key at the current frame; null when there is none or it is the last. */
export function removeKey(s: Session, i: number): Edit | null {
  const { engine } = s;
  const frame = Math.round(engine.frame);
  const before = keyAt(engine, i, frame);
  if (!before || engine.timelineOf(i).size <= 1) return null;
  return perform(s, {
    label: `remove key of ${engine.nameOf(i)} at ${frame}`, frame,
    changes: [{ kind: 'keys', object: i, slots: [{ frame, before, after: null }] }],
  });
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
  const wasPosed = from?.posed ?? engine.isPosed(i);
  const before = wasPosed ? Array.from(from?.matrix ?? engine.local(i)) : null;
  return perform(s, {
    label: `${label} ${engine.nameOf(i)}`, frame: engine.frame,
    changes: [{ kind: 'pose', object: i, before, after: Array.from(m) }],
  });
}

/** Sets the scene-wide interpolation mode. */
export function setSceneMode(s: Session, mode: Mode): Edit | null {
  const before = s.scene.timeline.interpolation;
  if (before === mode) return null;
  return perform(s, { label: `interpolation ${mode}`, frame: null, changes: [{ kind: 'scene-mode', before, after: mode }] });
}

/** Sets object i's own interpolation mode (null: follow the scene). */
export function setObjectMode(s: Session, i: number, mode: Mode | null): Edit | null {
  const object = s.scene.objects[i];
  const before = object.interpolation;
  if (before === mode) return null;
  return perform(s, {
    label: `${object.name} interpolation ${mode ?? 'scene'}`, frame: null,
    changes: [{ kind: 'object-mode', object: i, before, after: mode }],
  });
}

/** Sets the playback rate. */
export function setFps(s: Session, fps: number): Edit | null {
  const before = s.scene.timeline.fps;
  if (before === fps) return null;
  return perform(s, { label: `${fps} fps`, frame: null, changes: [{ kind: 'fps', before, after: fps }] });
}

/** Sets the playback fields (range, play range, loop, speed); null when nothing changes. */
export function setPlayback(s: Session, before: PlaybackFields, after: PlaybackFields, label: string): Edit | null {
  if (samePlayback(before, after)) return null;
  return perform(s, { label, frame: null, changes: [{ kind: 'playback', before, after }] });
}

/** Applies an edit built from changes already shown live (a dope-sheet drag) and returns it. */
export function keyEdit(s: Session, label: string, frame: number | null, changes: readonly Change[]): Edit | null {
  return changes.length === 0 ? null : perform(s, { label, frame, changes });
}

/** Object i's key at `frame` as a KeyValue copy, or null. */
export function keyAt(engine: Engine, i: number, frame: number): KeyValue | null {
  const t = engine.timelineOf(i);
  const m = t.matrixAt(frame);
  return m ? { matrix: Array.from(m), ease: t.easeAt(frame) ?? 'linear' } : null;
}

function perform(s: Session, edit: Edit): Edit {
  applyEdit(s, edit, 'redo');
  return edit;
}

function applyChange(s: Session, c: Exclude<Change, { kind: 'pose' }>, direction: Direction): void {
  const redo = direction === 'redo';
  switch (c.kind) {
    case 'keys': return applySlots(s.engine, c.object, c.slots, redo);
    case 'object-mode': {
      const m = redo ? c.after : c.before;
      s.scene.objects[c.object].interpolation = m;
      return s.engine.setNodeMode(c.object, m);
    }
    case 'scene-mode': {
      const m = redo ? c.after : c.before;
      s.scene.timeline.interpolation = m;
      return s.engine.setMode(m);
    }
    case 'fps': {
      const v = redo ? c.after : c.before;
      s.scene.timeline.fps = v;
      s.engine.fps = v;
      return;
    }
    case 'playback': return writePlayback(s.scene, s.engine, redo ? c.after : c.before);
  }
}

/**
 * Writes key slots. One slot goes through set/remove; many (a dope-sheet
 * edit) rebuild the key list once and write it with one replaceKeys, so a
 * paste of 1,000 keys costs O(k log k), not O(k^2). The last key is never
 * removed (a slot list that would empty the timeline keeps it).
 */
function applySlots(engine: Engine, i: number, slots: readonly KeySlot[], redo: boolean): void {
  const timeline = engine.timelineOf(i);
  if (slots.length === 1) {
    const slot = slots[0];
    const v = redo ? slot.after : slot.before;
    if (v) timeline.set(slot.frame, v.matrix, v.ease ?? 'linear');
    else timeline.remove(slot.frame);
    return;
  }
  const keys = new Map(timeline.keys().map((k) => [k.frame, k as { frame: number; matrix: ArrayLike<number>; ease: Ease }]));
  for (const slot of slots) {
    const v = redo ? slot.after : slot.before;
    if (v) keys.set(slot.frame, { frame: slot.frame, matrix: v.matrix, ease: v.ease ?? 'linear' });
  }
  for (const slot of slots) {
    if (!(redo ? slot.after : slot.before) && keys.size > 1) keys.delete(slot.frame); // removals after every set
  }
  timeline.replaceKeys(keys.values());
}
