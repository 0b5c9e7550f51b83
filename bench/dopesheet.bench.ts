// Dope-sheet benchmark (`npm run bench -- dopesheet`): the main-thread work of
// one pointer move on a scene of 100 objects x 100 keys (10,000 keys), for
// (a) a box selection over the whole sheet, rebuilt from the box on each move,
// and (b) a drag of 1,000 selected keys (10 per object), rebuilt from the
// press on each move: the page's live preview (session/retimer.ts: plan
// where the keys land, Timeline.retime per object, frames only) and the
// engine update that the next frame's viewport preview needs; beside it the
// press (freezing the timelines), the release (keyops' result from the
// frozen keys and the one edit, recorded over what the preview shows) and
// its undo / redo, and the earlier preview (keyops'
// moveKeys + Timeline.replaceKeys per object, the memo repack) for
// comparison. These run in Node through the same modules the page uses
// (session/keyops.ts, session/retimer.ts, session/edits.ts, the anim
// Engine), without the DOM: the panel's DOM work per move is bounded
// by what is in view (the rows that fit, ~10, and their keys in the visible
// frame span), not by the scene, so it is the same at 10,000 keys as at 100;
// the scene-sized part is what is measured here. The peer row is the naive
// approach: one Timeline.set / remove per moved key.
// Time is process CPU time (user + system), so a loaded machine does not
// inflate it. Never a pass/fail test.
import { loadavg } from 'node:os';
import { Engine, Timeline } from '../src/anim';
import { boxSelect, keyChanges, moveKeys, type KeySnapshot } from '../src/ui/session/keyops';
import { RetimePreview } from '../src/ui/session/retimer';
import { applyEdit, type Edit } from '../src/ui/session/edits';
import type { BenchReport } from './report';

const OBJECTS = 100;
const KEYS = 100;
const MOVES = 120;

function cpuMs(): number {
  const u = process.cpuUsage();
  return (u.user + u.system) / 1000;
}

function build(): { engine: Engine; timelines: Timeline[] } {
  const timelines: Timeline[] = [];
  for (let i = 0; i < OBJECTS; i++) {
    const keys = [];
    for (let k = 0; k < KEYS; k++) {
      const a = (k * 7.3 + i) * (Math.PI / 180), c = Math.cos(a), s = Math.sin(a);
      keys.push({ frame: 3 * k, matrix: [c, 0, -s, 0, 0, 1, 0, 0, s, 0, c, 0, i % 20, 0.5, k * 0.1, 1] });
    }
    timelines.push(new Timeline(keys));
  }
  const engine = new Engine(timelines.map((timeline, i) => ({ name: `o${i}`, parent: -1, timeline, mode: null })), { start: 0, end: 3 * KEYS, fps: 24, mode: 'polar-slerp' });
  engine.update();
  return { engine, timelines };
}

function stats(times: number[]): { p50: number; p95: number; max: number } {
  const s = [...times].sort((a, b) => a - b);
  return { p50: s[Math.floor(s.length * 0.5)], p95: s[Math.floor(s.length * 0.95)], max: s[s.length - 1] };
}

function timeMoves(step: (move: number) => void, moves = MOVES): { p50: number; p95: number; max: number } {
  const times: number[] = [];
  for (let m = 0; m < moves; m++) {
    const t0 = cpuMs();
    step(m);
    times.push(cpuMs() - t0);
  }
  return stats(times.slice(10)); // the first moves warm the JIT
}

export async function run(): Promise<BenchReport> {
  const { engine, timelines } = build();
  const order = timelines.map((_, i) => i);
  const framesOf = (i: number) => timelines[i].frames();
  const box = timeMoves((m) => {
    const sel = boxSelect(framesOf, order, 0, OBJECTS - 1, 0, (m % 100) * 3);
    if (sel.size === 0) throw new Error('empty box');
  });
  const sel = new Map(order.map((i) => [i, new Set(Array.from({ length: 10 }, (_, k) => 3 * (40 + k)))]));
  const snap: KeySnapshot = new Map(order.map((i) => [i, timelines[i].keys()]));
  const session = { scene: null as never, engine };
  let live: RetimePreview | null = null;
  const press = timeMoves(() => {
    live = new RetimePreview((i) => timelines[i], sel);
  }, 30);
  const drag = timeMoves((m) => {
    live!.show({ kind: 'move', delta: (m % 7) - 3 || 1 });
    engine.setFrame(120 + (m % 2) * 0.5);
    engine.update();
  });
  let edit: Edit | null = null;
  const release = timeMoves((m) => {
    // commands.ts commitKeys(..., shown): the preview already shows the result; the edit is built and recorded
    const snap = live!.snapshot();
    edit = { label: 'move', frame: null, changes: keyChanges(snap, moveKeys(snap, sel, (m % 7) - 3 || 1).keys) };
  }, 30);
  live!.show({ kind: 'move', delta: 2 });
  edit = { label: 'move', frame: null, changes: keyChanges(snap, moveKeys(snap, sel, 2).keys) };
  const undo = timeMoves((m) => {
    applyEdit(session, edit!, m % 2 === 0 ? 'undo' : 'redo');
    engine.update();
  }, 30);
  live!.show(null);
  engine.update();
  const before = timeMoves((m) => {
    const r = moveKeys(snap, sel, (m % 7) - 3 || 1);
    for (const [i, keys] of r.keys) timelines[i].replaceKeys(keys);
    engine.setFrame(120 + (m % 2) * 0.5);
    engine.update();
  });
  for (const [i, keys] of snap) timelines[i].replaceKeys(keys);
  const naive = timeMoves((m) => {
    const delta = m % 2 === 0 ? 1 : -1;
    for (const [i, frames] of sel) {
      const t = timelines[i];
      const fs = [...frames].map((f) => (m % 2 === 0 ? f : f + 1)).sort((a, b) => (delta > 0 ? b - a : a - b));
      for (const f of fs) {
        const mat = t.matrixAt(f)!;
        t.remove(f);
        t.set(f + delta, mat);
      }
    }
    engine.setFrame(120 + (m % 2) * 0.5);
    engine.update();
  });
  const row = (what: string, s: { p50: number; p95: number; max: number }) => ({ 'per pointer move': what, 'p50 ms': s.p50, 'p95 ms': s.p95, 'max ms': s.max, 'budget ms': 16 });
  return {
    title: `Dope sheet: ${OBJECTS} objects x ${KEYS} keys, CPU time per pointer move (${MOVES - 10} moves)`,
    rows: [
      row('box select (whole sheet, rebuilt from the box)', box),
      row('drag 1,000 keys: live preview (plan + anim/retime) + engine.update', drag),
      row('  press: freeze 100 timelines (once per drag, 20 runs)', press),
      row('  release: snapshot + moveKeys + the edit (once per drag, 20 runs)', release),
      row('  undo / redo of that edit + engine.update (20 runs)', undo),
      row('  earlier preview: moveKeys + replaceKeys + engine.update', before),
      row('peer: same drag, one set/remove per key', naive),
    ],
    notes: [
      `drag / peer (p50): ${(drag.p50 / Math.max(1e-6, naive.p50)).toFixed(2)}; drag / earlier preview (p50): ${(drag.p50 / Math.max(1e-6, before.p50)).toFixed(2)}`,
      `load average (1 min) at the end: ${loadavg()[0].toFixed(2)}`,
      'DOM work per move is bounded by the rows and keys in view (not measured here; see the header).',
    ],
    json: { dopesheet: { box, drag, press, release, undo, before, naive } },
  };
}
