// Fills in, at idle, the Catmull-Rom tangents a big scene's timelines were
// adopted without (the parse worker packs keys without them: anim/keys.ts
// fillTangents, Timeline.ensureTangents), so switching the scene to
// catmull-rom later does not fill 200,000 keys' worth in one task.
// Invariants: only idle time is used (between objects the callback checks
// the deadline); a newer call (another scene) ends the older one; filling
// changes no evaluation (the same numbers either way) and nothing is filled
// twice (ensureTangents returns at once for a complete timeline).
// Cost: O(keys) in all, in idle slices; none for scenes parsed on the page.
import type { Timeline } from '../../anim';
import { atIdle, type Deadline } from './idle';

type Idle = (work: (deadline: Deadline) => void) => void;

let generation = 0;

/** Fills the tangents of `timelines` at idle, a few objects per slice, until done or called again. */
export function fillTangentsAtIdle(timelines: readonly Timeline[], idle: Idle = atIdle): void {
  const mine = ++generation;
  let next = 0;
  const slice = (deadline: Deadline) => {
    if (mine !== generation) return;
    while (next < timelines.length && deadline.timeRemaining() > 1) timelines[next++].ensureTangents();
    if (next < timelines.length) idle(slice);
  };
  idle(slice);
}
