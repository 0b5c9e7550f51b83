// The dope sheet's pointer gestures as a small state machine (ui-patterns.md
// 8-9): idle; pointing at a key, which becomes a drag (move, or scale with
// Ctrl held) past 3 px and otherwise a click; pointing at empty space, which
// becomes a box selection past 3 px and otherwise clears the selection.
// Invariants: one press record (origin, the selection at the press, the
// frozen keys of the live preview) per gesture; every move rebuilds from that snapshot (never
// sums deltas) and previews at most once per animation frame, frames only
// (session/retimer.ts: keys keep their packed data); a drag commits one edit
// (keyops' result from the snapshot) on release, only when it changed something; Escape, pointercancel
// and a window blur cancel (the snapshot comes back, nothing is recorded).
// Cost: per previewed move, the plan and retime of the selected objects'
// keys (O(keys) index work and copies, tangents re-derived near moved keys);
// the release, keyops' operation (O(k log k) per object) and one edit; a box
// move is O(rows in the box x log keys).
import { countSelected, retimeKeys, type KeyOpResult, type KeySelection, type KeySnapshot, type RetimeOp } from '../../session/keyops';
import type { RetimeShown } from '../../session/retimer';

/** Pixels a press must travel to become a drag. */
export const DRAG_THRESHOLD_PX = 3;

/** A key under the pointer. */
export interface KeyHit {
  readonly object: number;
  readonly frame: number;
}

/** What the gestures ask of the panel. */
export interface GestureHost {
  /** Pixels per frame on the time axis now. */
  pixelsPerFrame(): number;
  /** The (fractional) frame and row index under a client point. */
  locate(clientX: number, clientY: number): { frame: number; row: number };
  selection(): KeySelection;
  setSelection(sel: Map<number, Set<number>>): void;
  /** Starts a drag's live preview of retiming the selection (frames only). */
  livePreview(sel: KeySelection): LivePreview;
  /** Records one edit from the snapshot to the result, which the live preview already shows. */
  commit(snap: KeySnapshot, result: KeyOpResult, label: string): void;
  /** Selects the keys whose rows and frames fall in the box (inclusive). */
  keysInBox(rowA: number, rowB: number, frameA: number, frameB: number): Map<number, Set<number>>;
  /** Shows (or hides, null) the box in client coordinates. */
  showBox(box: { x0: number; y0: number; x1: number; y1: number } | null): void;
  currentFrame(): number;
  status(message: string): void;
}

/** A drag's live preview: shows a retiming of the press's keys (null: the press's keys). */
export interface LivePreview {
  show(op: RetimeOp | null): RetimeShown;
  /** The press's keys of the previewed objects. */
  snapshot(): KeySnapshot;
}

type Press = {
  readonly x: number;
  readonly y: number;
  readonly shift: boolean;
  readonly ctrl: boolean;
  readonly initial: Map<number, Set<number>>;
};

type State =
  | { kind: 'idle' }
  | { kind: 'pointing-key'; press: Press; hit: KeyHit; wasSelected: boolean }
  | { kind: 'dragging'; press: Press; hit: KeyHit; sel: KeySelection; scale: boolean; live: LivePreview; op: RetimeOp | null; shown: boolean; delta: number }
  | { kind: 'pointing-empty'; press: Press }
  | { kind: 'brushing'; press: Press };

/** The gesture machine of one dope sheet. */
export class DopeSheetGestures {
  private state: State = { kind: 'idle' };
  private pending: { x: number; y: number } | null = null;
  private frameRequest = 0;

  constructor(private readonly host: GestureHost) {}

  /** Whether a gesture is under way. */
  get active(): boolean {
    return this.state.kind !== 'idle';
  }

  /** A press on a key (hit) or on empty track space (null). */
  down(e: PointerEvent, hit: KeyHit | null): void {
    const ctrl = e.ctrlKey || e.metaKey;
    const press: Press = { x: e.clientX, y: e.clientY, shift: e.shiftKey, ctrl, initial: copySel(this.host.selection()) };
    if (!hit) {
      this.state = { kind: 'pointing-empty', press };
      return;
    }
    const wasSelected = press.initial.get(hit.object)?.has(hit.frame) ?? false;
    if (!wasSelected) {
      const next = e.shiftKey ? copySel(press.initial) : new Map<number, Set<number>>();
      addKey(next, hit);
      this.host.setSelection(next);
    }
    this.state = { kind: 'pointing-key', press, hit, wasSelected };
  }

  /** A pointer move while pressed (coalesced: at most one preview per animation frame). */
  move(e: PointerEvent): void {
    const s = this.state;
    if (s.kind === 'idle') return;
    if ((s.kind === 'pointing-key' || s.kind === 'pointing-empty') && Math.hypot(e.clientX - s.press.x, e.clientY - s.press.y) < DRAG_THRESHOLD_PX) return;
    if (s.kind === 'pointing-key') this.startDrag(s.press, s.hit);
    else if (s.kind === 'pointing-empty') this.state = { kind: 'brushing', press: s.press };
    this.pending = { x: e.clientX, y: e.clientY };
    if (this.frameRequest === 0) this.frameRequest = requestAnimationFrame(() => this.flush());
  }

  /** The release: a click, or the end of a drag or box. */
  up(e: PointerEvent): void {
    this.flush();
    const s = this.state;
    this.state = { kind: 'idle' };
    if (s.kind === 'pointing-key') this.click(s.press, s.hit, s.wasSelected);
    else if (s.kind === 'pointing-empty') {
      if (!s.press.shift) this.host.setSelection(new Map());
    } else if (s.kind === 'brushing') this.host.showBox(null);
    else if (s.kind === 'dragging') this.finishDrag(s);
    void e;
  }

  /** Escape, pointercancel, blur: undo the preview, restore the selection, record nothing. */
  cancel(): boolean {
    const s = this.state;
    if (s.kind === 'idle') return false;
    this.state = { kind: 'idle' };
    this.pending = null;
    if (s.kind === 'dragging') s.live.show(null);
    if (s.kind === 'brushing') this.host.showBox(null);
    this.host.setSelection(s.press.initial);
    return true;
  }

  /** Runs the latest pending move now. */
  flush(): void {
    if (this.frameRequest !== 0) cancelAnimationFrame(this.frameRequest);
    this.frameRequest = 0;
    const p = this.pending;
    this.pending = null;
    if (!p) return;
    const s = this.state;
    if (s.kind === 'dragging') this.dragTo(s, p.x);
    else if (s.kind === 'brushing') this.brushTo(s.press, p.x, p.y);
  }

  private click(press: Press, hit: KeyHit, wasSelected: boolean): void {
    if (!wasSelected) return; // selected at the press
    const next = press.shift ? copySel(press.initial) : new Map<number, Set<number>>();
    if (press.shift) {
      next.get(hit.object)!.delete(hit.frame);
      if (next.get(hit.object)!.size === 0) next.delete(hit.object);
    } else addKey(next, hit);
    this.host.setSelection(next);
  }

  private startDrag(press: Press, hit: KeyHit): void {
    const sel = copySel(this.host.selection());
    const scale = press.ctrl;
    if (scale && hit.frame === this.host.currentFrame()) {
      this.host.status('Ctrl+drag scales about the current frame: grab a key that is not on it.');
    }
    this.state = { kind: 'dragging', press, hit, sel, scale, live: this.host.livePreview(sel), op: null, shown: false, delta: 0 };
  }

  private dragTo(s: Extract<State, { kind: 'dragging' }>, x: number): void {
    const delta = Math.round((x - s.press.x) / this.host.pixelsPerFrame());
    if (delta === s.delta && s.shown) return;
    s.delta = delta;
    s.shown = true;
    let op: RetimeOp | null = null;
    if (delta !== 0) {
      if (!s.scale) op = { kind: 'move', delta };
      else {
        const pivot = this.host.currentFrame();
        const factor = (s.hit.frame + delta - pivot) / (s.hit.frame - pivot);
        if (s.hit.frame !== pivot && factor !== 0 && Number.isFinite(factor)) op = { kind: 'scale', pivot, factor };
      }
    }
    s.op = op;
    const shown = s.live.show(op);
    this.host.setSelection(op ? shown.selection : copySel(s.sel));
  }

  private finishDrag(s: Extract<State, { kind: 'dragging' }>): void {
    if (!s.op) return;
    const snap = s.live.snapshot();
    const r = retimeKeys(snap, s.sel, s.op);
    const n = countSelected(s.sel);
    const what = s.scale
      ? `scale ${n} key${n === 1 ? '' : 's'} by ${formatFactor((s.hit.frame + s.delta - this.host.currentFrame()) / (s.hit.frame - this.host.currentFrame()))} about ${this.host.currentFrame()}`
      : `move ${n} key${n === 1 ? '' : 's'} by ${s.delta > 0 ? '+' : ''}${s.delta}`;
    this.host.commit(snap, r, what);
  }

  private brushTo(press: Press, x: number, y: number): void {
    this.host.showBox({ x0: press.x, y0: press.y, x1: x, y1: y });
    const a = this.host.locate(Math.min(press.x, x), Math.min(press.y, y));
    const b = this.host.locate(Math.max(press.x, x), Math.max(press.y, y));
    const inside = this.host.keysInBox(a.row, b.row, a.frame, b.frame);
    if (press.shift) {
      for (const [i, frames] of press.initial) for (const f of frames) addKey(inside, { object: i, frame: f });
    }
    this.host.setSelection(inside);
  }
}

/** A deep copy of a selection. */
export function copySel(sel: KeySelection): Map<number, Set<number>> {
  return new Map([...sel].map(([i, f]) => [i, new Set(f)]));
}

function addKey(sel: Map<number, Set<number>>, k: KeyHit): void {
  let frames = sel.get(k.object);
  if (!frames) sel.set(k.object, (frames = new Set()));
  frames.add(k.frame);
}

function formatFactor(f: number): string {
  return `${Math.round(f * 100) / 100}x`;
}
