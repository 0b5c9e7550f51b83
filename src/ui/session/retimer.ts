// The live preview of a dope-sheet drag (move, or scale about a frame): at
// the press each selected object's timeline is frozen into a RetimeBase
// (anim/retime.ts) and its selected keys into a mask; every pointer move
// plans where the keys land (planRetime: the sorted-set semantics of
// keyops.ts, on index arrays) and writes it with anim/retime.ts, which moves
// frames and keeps each key's packed data. Nothing here is recorded: the
// release commits keyops' result as one edit (panels/dopesheet/commands.ts).
// Invariants: every show() rebuilds from the base (never sums steps);
// planRetime gives exactly keyops.retimeKeys' key lists (same frames, same
// keys, same replaced / merged counts; tests/ui/session/retimer.test.ts);
// show(null) puts the press's keys back; no key list or buffer is allocated
// per move (the new selection's sets are the only garbage); the press copies
// no matrix (snapshot() hands out the frozen ones when the release needs them).
// Cost: per move O(keys of the selected objects) index work plus
// Timeline.retime's copies and the re-derived tangents near moved keys.
import type { Timeline } from '../../anim';
import { type RetimeBase, retime, retimeBase } from '../../anim/retime';
import { landing, type KeyData, type KeySelection, type KeySnapshot, type RetimeOp } from './keyops';

/** What a plan keeps and drops. */
export interface RetimePlan {
  /** Keys kept (order[0..count), frames[0..count)). */
  count: number;
  /** Unselected keys replaced by a selected key landing on their frame. */
  replaced: number;
  /** Selected keys merged into another selected key (rounding onto one frame). */
  merged: number;
}

/** Index scratch for planRetime, sized for n keys. */
export interface PlanBuffers {
  /** Out: the kept base keys, in frame order. */
  readonly order: Int32Array;
  /** Out: their frames. */
  readonly frames: Float64Array;
  readonly picked: Int32Array;
  readonly targets: Float64Array;
}

/** Buffers for planning over n keys. */
export function planBuffers(n: number): PlanBuffers {
  return { order: new Int32Array(n), frames: new Float64Array(n), picked: new Int32Array(n), targets: new Float64Array(n) };
}

/**
 * Where the keys land when the selected ones (selected[j] = 1 for base key j
 * at frames[j], increasing) go to to(frame), or stay (to null): writes the
 * kept keys into b.order / b.frames in frame order. A selected key replaces
 * an unselected key at its landing frame; of selected keys landing on one
 * frame the later in frame order stays.
 */
export function planRetime(frames: readonly number[], selected: Uint8Array, to: ((frame: number) => number) | null, b: PlanBuffers): RetimePlan {
  const n = frames.length;
  if (!to) {
    for (let j = 0; j < n; j++) {
      b.order[j] = j;
      b.frames[j] = frames[j];
    }
    return { count: n, replaced: 0, merged: 0 };
  }
  const picked = b.picked, targets = b.targets;
  let s = 0;
  for (let j = 0; j < n; j++) {
    if (!selected[j]) continue;
    picked[s] = j;
    targets[s++] = to(frames[j]);
  }
  sortPicked(picked, targets, s);
  let w = 0, merged = 0;
  for (let i = 0; i < s; i++) {
    if (w > 0 && targets[w - 1] === targets[i]) {
      merged++;
      if (picked[i] > picked[w - 1]) picked[w - 1] = picked[i];
    } else {
      picked[w] = picked[i];
      targets[w++] = targets[i];
    }
  }
  let u = 0, i = 0, count = 0, replaced = 0;
  for (;;) {
    while (u < n && selected[u]) u++;
    if (u < n && (i >= w || frames[u] < targets[i])) {
      b.order[count] = u;
      b.frames[count++] = frames[u++];
    } else if (u < n && frames[u] === targets[i]) {
      replaced++;
      u++;
    } else if (i < w) {
      b.order[count] = picked[i];
      b.frames[count++] = targets[i++];
    } else break;
  }
  return { count, replaced, merged };
}

/** Orders the picked keys by target, then by index (a move or a scale is monotone: at most a reversal). */
function sortPicked(picked: Int32Array, targets: Float64Array, s: number): void {
  let up = true, down = true;
  for (let i = 1; i < s; i++) {
    if (targets[i] < targets[i - 1]) up = false;
    if (targets[i] > targets[i - 1]) down = false;
  }
  if (up) return;
  if (down) {
    picked.subarray(0, s).reverse();
    targets.subarray(0, s).reverse();
    // equal targets now run in decreasing index; the dedupe keeps the larger index either way
    return;
  }
  const idx = Array.from({ length: s }, (_, i) => i).sort((a, c) => targets[a] - targets[c] || picked[a] - picked[c]);
  const p = idx.map((i) => picked[i]), t = idx.map((i) => targets[i]);
  picked.set(p);
  targets.set(t);
}

/** One object of a preview. */
interface Part {
  readonly object: number;
  readonly timeline: Timeline;
  readonly base: RetimeBase;
  readonly selected: Uint8Array;
  readonly buffers: PlanBuffers;
}

/** What a shown preview did: the selection after it and the collisions. */
export interface RetimeShown {
  readonly selection: Map<number, Set<number>>;
  readonly replaced: number;
  readonly merged: number;
}

/** A drag's live preview over the selected objects' timelines. */
export class RetimePreview {
  private readonly parts: Part[] = [];

  /** Freezes the timelines of the objects with selected keys (O(their keys)). */
  constructor(timelineOf: (object: number) => Timeline, sel: KeySelection) {
    for (const [object, chosen] of sel) {
      if (chosen.size === 0) continue;
      const timeline = timelineOf(object);
      const base = retimeBase(timeline);
      const selected = Uint8Array.from(base.frames, (f) => (chosen.has(f) ? 1 : 0));
      if (selected.includes(1)) this.parts.push({ object, timeline, base, selected, buffers: planBuffers(base.frames.length) });
    }
  }

  /**
   * The press's keys of the previewed objects, for keyops and the release's
   * edit (the frozen matrices, shared, never written).
   */
  snapshot(): KeySnapshot {
    const snap = new Map<number, KeyData[]>();
    for (const { object, base } of this.parts) snap.set(object, base.frames.map((frame, j) => ({ frame, matrix: base.matrices[j], ease: base.eases[j] })));
    return snap;
  }

  /** Shows `op` applied to the press's keys (null: the press's keys as they were). */
  show(op: RetimeOp | null): RetimeShown {
    const to = op ? landing(op) : null;
    const selection = new Map<number, Set<number>>();
    let replaced = 0, merged = 0;
    for (const p of this.parts) {
      const plan = planRetime(p.base.frames, p.selected, to, p.buffers);
      retime(p.timeline, p.base, p.buffers.order, p.buffers.frames, plan.count);
      replaced += plan.replaced;
      merged += plan.merged;
      const landed = new Set<number>();
      for (let k = 0; k < plan.count; k++) if (p.selected[p.buffers.order[k]]) landed.add(p.buffers.frames[k]);
      selection.set(p.object, landed);
    }
    return { selection, replaced, merged };
  }
}
