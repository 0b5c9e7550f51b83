// Reading an autosaved session back (see autosave.ts for the records): the
// base text is validated by the scene loader like any file (a big base, Blob
// or string, by the injected BaseParser: the open's parse worker, so a
// reload has no multi-second long task; a small one here), then the stored
// objects and scene fields are laid over it, then the history and the view
// state come back.
// Invariants: nothing is installed unless every record checks out; a record
// that does not (a damaged store, a record from another build) makes the
// restore fail with a message naming it, and the caller keeps what it has; the
// history comes back only if every edit in it is well formed and names objects
// of this scene.
// Cost: O(base text) to parse (off the page above PARSER_BASE_CHARS when a
// parser is given) plus O(stored records) here.
import { Timeline } from '../../anim/timeline';
import { isMode } from '../../anim/mode';
import { isEase, isLoopMode } from '../../anim';
import type { Scene, SceneError } from '../../scene';
import { formatErrors, parseScene } from '../../scene/load';

/** The saver, for a restored copy that must be written out whole (the restore chunk carries it). */
export { serializeScene } from '../../scene/serialize';
import type { AutosaveMeta, ObjectRecord, SceneRecord, StateRecord } from './autosave';
import type { Change, Edit, KeyValue } from './edits';
import { type PlaybackFields, writeSceneTiming } from './playfields';
import { playbackProblem } from './playcheck';

/** A session read back, ready to install. */
export interface RestoredSession {
  readonly meta: AutosaveMeta;
  readonly scene: Scene;
  readonly frame: number;
  readonly selection: string | null;
  readonly poses: StateRecord['poses'];
  readonly done: readonly Edit[];
  readonly undone: readonly Edit[];
  /** The history's ids, for the saver to continue from. */
  readonly edits: ReadonlyMap<number, Edit>;
  /** Problems that cost part of the session (the history), for the status line. */
  readonly warnings: readonly string[];
}

/** A parse of a big base off the main thread (the open's worker parse, handed in by the composition root). */
export type BaseParser = (text: string | Blob, name: string) => Promise<{ ok: true; scene: Scene } | { ok: false; errors: SceneError[] }>;

/** Bases longer than this (UTF-16 units of a string, bytes of a Blob; about 1 MB) go to the BaseParser. */
export const PARSER_BASE_CHARS = 1 << 20;

type Restored = { ok: true; session: RestoredSession } | { ok: false; message: string };

/**
 * restoreSession for records as the store gives them: a base over
 * `bigChars` goes, Blob or string, to `parse` (the worker: no long task on
 * the page, the Blob is read there); a smaller one, or any without `parse`,
 * is read as text (a Blob) and parsed here at once. Either way the stored
 * records are laid over the parsed scene the same way. Rejects when the Blob
 * cannot be read.
 */
export async function restoreStored(records: Map<string, unknown>, parse?: BaseParser, bigChars = PARSER_BASE_CHARS): Promise<Restored> {
  const meta = records.get('meta') as AutosaveMeta | undefined;
  const base = records.get('base');
  if (parse && meta && (typeof base === 'string' || base instanceof Blob) && (typeof base === 'string' ? base.length : base.size) > bigChars) {
    return overlay(records, meta, await parse(base, meta.source || 'autosave'));
  }
  if (base instanceof Blob) records.set('base', await base.text());
  return restoreSession(records);
}

/** Rebuilds a session from its records (a string base, parsed here at once); an error message when they do not check out. */
export function restoreSession(records: ReadonlyMap<string, unknown>): Restored {
  const meta = records.get('meta') as AutosaveMeta | undefined;
  const base = records.get('base');
  if (!meta || typeof base !== 'string') return { ok: false, message: 'the autosave is incomplete (no meta or base record)' };
  return overlay(records, meta, parseScene(base, meta.source || 'autosave'));
}

/** The session: the stored records laid over the parsed base. */
function overlay(records: ReadonlyMap<string, unknown>, meta: AutosaveMeta, parsed: { ok: true; scene: Scene } | { ok: false; errors: SceneError[] }): Restored {
  if (!parsed.ok) return { ok: false, message: formatErrors('autosave', parsed.errors).join('\n') };
  const scene = parsed.scene;
  const sceneRecord = records.get('scene') as SceneRecord | undefined;
  if (sceneRecord) {
    const problem = applySceneRecord(scene, sceneRecord);
    if (problem) return { ok: false, message: `the autosave record "scene" is damaged: ${problem}` };
  }
  for (const [key, value] of records) {
    const m = /^object\/(\d+)$/.exec(key);
    if (!m) continue;
    const problem = applyObject(scene, Number(m[1]), value as ObjectRecord);
    if (problem) return { ok: false, message: `the autosave record "${key}" is damaged: ${problem}` };
  }
  const state = (records.get('state') ?? { frame: scene.timeline.start, selection: null, poses: [], done: [], undone: [] }) as StateRecord;
  const history = readHistory(records, state, scene.objects.length);
  return {
    ok: true,
    session: {
      meta, scene,
      frame: Number.isFinite(state.frame) ? state.frame : scene.timeline.start,
      selection: typeof state.selection === 'string' ? state.selection : null,
      poses: Array.isArray(state.poses) ? state.poses.filter((p) => p.object >= 0 && p.object < scene.objects.length && p.matrix?.length === 16) : [],
      ...history,
    },
  };
}

function applySceneRecord(scene: Scene, r: SceneRecord): string | null {
  const t = scene.timeline;
  if (!(r.fps > 0) || !isMode(r.interpolation)) return 'fps or interpolation';
  if (r.playback !== undefined) {
    const problem = typeof r.playback === 'object' && r.playback !== null ? playbackProblem(r.playback) : 'expected playback fields';
    if (problem) return problem;
    t.fps = r.fps;
    t.interpolation = r.interpolation;
    writeSceneTiming(scene, r.playback);
    return null;
  }
  if (r.loop !== undefined && !isLoopMode(r.loop)) return `unknown loop mode ${String(r.loop)}`;
  if (r.speed !== undefined && !(Number.isFinite(r.speed) && r.speed !== 0)) return 'speed must be a non-zero number';
  const range = r.playRange;
  if (range && !(Number.isInteger(range[0]) && Number.isInteger(range[1]) && t.start <= range[0] && range[0] < range[1] && range[1] <= t.end)) return 'play range';
  t.fps = r.fps;
  t.interpolation = r.interpolation;
  if (r.loop !== undefined) t.loop = r.loop;
  if (r.speed !== undefined) t.speed = r.speed;
  if (r.playRange !== undefined) t.playRange = range ? [range[0], range[1]] : null;
  return null;
}

function applyObject(scene: Scene, i: number, r: ObjectRecord): string | null {
  if (i >= scene.objects.length) return `the scene has ${scene.objects.length} objects`;
  if (!r || !(r.frames instanceof Float64Array) || !(r.matrices instanceof Float64Array)) return 'expected frames and matrices';
  const n = r.frames.length;
  if (n === 0 || r.matrices.length !== 16 * n) return `expected ${16 * n} matrix numbers for ${n} keys, got ${r.matrices?.length}`;
  if (r.interpolation !== null && !isMode(r.interpolation)) return `unknown interpolation ${String(r.interpolation)}`;
  if (r.eases !== undefined && !(Array.isArray(r.eases) && r.eases.length === n && r.eases.every(isEase))) return 'expected one valid ease per key';
  const keys = [];
  for (let k = 0; k < n; k++) {
    const matrix = r.matrices.subarray(16 * k, 16 * k + 16);
    if (!Number.isInteger(r.frames[k]) || (k > 0 && r.frames[k] <= r.frames[k - 1])) return `key ${k}: frames must be increasing integers`;
    if (!matrix.every(Number.isFinite)) return `key ${k}: the matrix has a non-finite number`;
    keys.push({ frame: r.frames[k], matrix, ease: r.eases?.[k] });
  }
  scene.objects[i].timeline = new Timeline(keys);
  scene.objects[i].interpolation = r.interpolation;
  return null;
}

function readHistory(records: ReadonlyMap<string, unknown>, state: StateRecord, objects: number) {
  const edits = new Map<number, Edit>();
  const read = (ids: readonly number[] | undefined): Edit[] | null => {
    if (!Array.isArray(ids)) return null;
    const out: Edit[] = [];
    for (const id of ids) {
      const e = records.get(`edit/${id}`);
      if (!isEdit(e, objects)) return null;
      edits.set(id, e);
      out.push(e);
    }
    return out;
  };
  const done = read(state.done);
  const undone = read(state.undone);
  if (done && undone) return { done, undone, edits, warnings: [] };
  return { done: [], undone: [], edits: new Map<number, Edit>(), warnings: ['the undo history could not be restored (a stored edit is damaged)'] };
}

/** Whether a stored value is a well-formed edit over a scene of `objects` objects. */
export function isEdit(v: unknown, objects: number): v is Edit {
  const e = v as Edit;
  return typeof e === 'object' && e !== null && typeof e.label === 'string'
    && (e.frame === null || Number.isFinite(e.frame)) && Array.isArray(e.changes) && e.changes.every((c) => isChange(c, objects));
}

function isChange(c: Change, objects: number): boolean {
  const index = (i: number) => Number.isInteger(i) && i >= 0 && i < objects;
  const matrix = (m: readonly number[] | null) => m === null || (Array.isArray(m) && m.length === 16 && m.every(Number.isFinite));
  const key = (k: KeyValue | null) => k === null || (matrix(k.matrix) && (k.ease === undefined || isEase(k.ease)));
  const playback = (p: PlaybackFields) => typeof p === 'object' && p !== null && playbackProblem(p) === null;
  switch (c?.kind) {
    case 'keys': return index(c.object) && Array.isArray(c.slots) && c.slots.every((s) => Number.isInteger(s.frame) && key(s.before) && key(s.after));
    case 'playback': return playback(c.before) && playback(c.after);
    case 'pose': return index(c.object) && matrix(c.before) && matrix(c.after);
    case 'object-mode': return index(c.object) && (c.before === null || isMode(c.before)) && (c.after === null || isMode(c.after));
    case 'scene-mode': return isMode(c.before) && isMode(c.after);
    case 'fps': return c.before > 0 && c.after > 0;
    default: return false;
  }
}
