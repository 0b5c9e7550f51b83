// Runs the keying path once on a throwaway one-object session: a key set by
// `keyPose` over a packed timeline, the repack and evaluation on the next
// engine update, and the undo (a few times over). The inspector's fields
// call it at idle as they arrive (fields.ts prime). A big scene's keys are packed on the parse worker, so without this
// the first key the user sets (`n`, the inspector's Key button) would run
// that code on the page for the first time (compiling it) inside the interaction.
// Invariants: touches nothing of the studio's session, history or autosave;
// the throwaway session is dropped afterwards.
// Cost: a few ms once, at idle; O(KEYS x ROUNDS), independent of the scene.
import { Timeline, type Mode } from '../../anim';
import type { Scene } from '../../scene';
import { createEngine } from '../../scene/runtime';
import { applyEdit, keyPose } from './edits';

/**
 * Keys of the throwaway timeline and key edits made on it: enough runs of the
 * decomposition, packing and edit code that it is compiled beyond its first
 * (interpreted) run, as a scene's timeline of 20-odd keys needs it.
 */
const KEYS = 24, ROUNDS = 8;

/** Key k of the sample: turned about y by 0.5 k rad, stretched along x, moved along x. */
function sample(k: number): Float64Array {
  const c = Math.cos(k / 2), s = Math.sin(k / 2), x = 1 + k / 4;
  return Float64Array.of(c * x, 0, -s * x, 0, 0, 1, 0, 0, s, 0, c, 0, k, 0, 0, 1);
}

/** Sets, repacks, evaluates and undoes keys of a throwaway timeline in `mode` (the scene's), ROUNDS times. */
export function warmKeying(mode: Mode): void {
  const timeline = new Timeline(Array.from({ length: KEYS }, (_, k) => ({ frame: 10 * k, matrix: sample(k) })));
  const scene: Scene = {
    name: '', timeline: { fps: 24, start: 0, end: 10 * KEYS, interpolation: mode }, background: [0, 0, 0],
    meshes: [], materials: [], cameras: [], lights: [],
    objects: [{ name: 'warm', parent: null, mesh: null, material: null, matrix: sample(0), timeline, interpolation: null }],
  };
  const session = { scene, engine: createEngine(scene) };
  session.engine.update(); // the first pack: KEYS polar decompositions
  for (let r = 0; r < ROUNDS; r++) {
    session.engine.setFrame(5 + 10 * r);
    session.engine.update(); // an in-between frame
    const edit = keyPose(session, 0); // a key there
    session.engine.update(); // the repack after the edit, and its evaluation
    applyEdit(session, edit, 'undo');
    session.engine.update();
  }
}
