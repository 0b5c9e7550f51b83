// Playback sequencing (design.md 3.6), free of the DOM and of wall clocks:
// which whole frame to show after some elapsed time for a frame rate, a speed
// (negative plays backwards), a loop mode (`loop`, `once`, `ping-pong`) and
// the play range [from, to]; plus `[` / `]` stepping that wraps inside the
// range and Home / End at its ends. Like the studio's PlayClock, playback is
// anchored at (time, frame) when it starts: the frame shown is always the
// anchor moved by floor(elapsed × fps × |speed|) frames, so a slow machine
// drops frames and never slows the animation down.
// Invariants: every frame returned is an integer in [from, to]; `loop` wraps
// after `to` to `from` (a period of to - from + 1 frames, as the original's
// `]`); `ping-pong` runs from..to..from (period 2·(to - from), each end shown
// once per bounce); `once` stops on the last frame in the direction of play.
// Cost: O(1), no allocation (results go into a caller's Playhead).

/** What playback does at the end of the play range. */
export type LoopMode = 'loop' | 'once' | 'ping-pong';

/** Every loop mode, in the order the studio lists them. */
export const LOOP_MODES: readonly LoopMode[] = ['loop', 'once', 'ping-pong'];

/** The loop mode of a timeline that names none. */
export const DEFAULT_LOOP: LoopMode = 'loop';

/** The speed of a timeline that names none. */
export const DEFAULT_SPEED = 1;

/** Narrows an arbitrary value to a LoopMode. */
export function isLoopMode(v: unknown): v is LoopMode {
  return typeof v === 'string' && (LOOP_MODES as readonly string[]).includes(v);
}

/** How to play: frames per second (> 0), speed (non-zero), loop mode and the inclusive integer range. */
export interface PlaySpec {
  fps: number;
  speed: number;
  loop: LoopMode;
  from: number;
  to: number;
}

/** The timing fields of a scene timeline (scene/model.ts's SceneTimeline has them). */
export interface TimingFields {
  fps: number;
  start: number;
  end: number;
  loop?: LoopMode;
  speed?: number;
  playRange?: readonly [number, number] | null;
}

/** Where playback is: the frame to show, whether `once` has stopped, and the ping-pong leg. */
export interface Playhead {
  /** The whole frame to show, in [from, to]. */
  frame: number;
  /** `once` only: the end in the direction of play is reached; playback should stop. */
  stopped: boolean;
  /** `ping-pong` only: travelling against the speed's sign (the return leg). */
  reversed: boolean;
}

/** The range playback, stepping and Home / End use: the play range when set, else start..end. */
export function playBounds(t: Pick<TimingFields, 'start' | 'end' | 'playRange'> & Partial<TimingFields>): [number, number] {
  return t.playRange ? [t.playRange[0], t.playRange[1]] : [t.start, t.end];
}

/** A timeline's PlaySpec, defaults filled in. */
export function playSpec(t: TimingFields): PlaySpec {
  const [from, to] = playBounds(t);
  return { fps: t.fps, speed: t.speed ?? DEFAULT_SPEED, loop: t.loop ?? DEFAULT_LOOP, from, to };
}

/** Home: the first frame of the range. */
export function homeFrame(spec: Pick<PlaySpec, 'from' | 'to'>): number {
  return spec.from;
}

/** End: the last frame of the range. */
export function endFrame(spec: Pick<PlaySpec, 'from' | 'to'>): number {
  return spec.to;
}

/**
 * `[` / `]`: `frame` (rounded) moved by `delta` whole frames, wrapping inside
 * [from, to]. From outside the range, `]` (delta > 0) enters at `from` and
 * `[` at `to`, then goes on by the rest of delta.
 */
export function stepFrame(frame: number, delta: number, from: number, to: number): number {
  const length = to - from + 1;
  if (length <= 1) return from;
  const f = Math.round(frame);
  let offset: number;
  if (f < from || f > to) offset = delta > 0 ? delta - 1 : delta < 0 ? length + delta : f < from ? 0 : length - 1;
  else offset = f - from + delta;
  return from + (((offset % length) + length) % length);
}

/**
 * Where pressing play starts: the frame rounded and clamped into the range;
 * with `once`, a frame already at the end in the direction of play restarts
 * from the other end.
 */
export function playStart(spec: PlaySpec, frame: number): number {
  const f = Math.min(spec.to, Math.max(spec.from, Math.round(frame)));
  if (spec.loop !== 'once') return f;
  if (spec.speed > 0 && f === spec.to) return spec.from;
  if (spec.speed < 0 && f === spec.from) return spec.to;
  return f;
}

/**
 * Writes into `out` (and returns it) the playhead `elapsed` seconds after play
 * started at frame `anchor` (rounded and clamped into the range), on the
 * return leg of a ping-pong when `reversed`. Negative elapsed counts as 0.
 */
export function playhead(out: Playhead, spec: PlaySpec, anchor: number, elapsed: number, reversed = false): Playhead {
  const { from, to } = spec;
  const a = Math.min(to, Math.max(from, Math.round(anchor)));
  const n = Math.floor(Math.max(0, elapsed) * spec.fps * Math.abs(spec.speed) + 1e-9);
  const dir = spec.speed < 0 ? -1 : 1;
  const len = to - from;
  out.stopped = false;
  out.reversed = false;
  if (spec.loop === 'loop') {
    out.frame = from + mod(a - from + dir * n, len + 1);
  } else if (spec.loop === 'once') {
    const target = a + dir * n;
    out.stopped = dir > 0 ? target >= to : target <= from;
    out.frame = Math.min(to, Math.max(from, target));
  } else if (len === 0) {
    out.frame = from;
  } else {
    const up = dir * (reversed ? -1 : 1) > 0;
    const p = mod((up ? a - from : 2 * len - (a - from)) + n, 2 * len);
    out.frame = from + (p <= len ? p : 2 * len - p);
    out.reversed = (p < len) !== dir > 0;
  }
  return out;
}

/** Non-negative remainder. */
function mod(x: number, m: number): number {
  return ((x % m) + m) % m;
}

/**
 * Playback anchored on an injected clock (`now()` in milliseconds; the page
 * passes performance.now, tests a counter): start, stop, the current
 * playhead, and re-anchoring when the spec changes mid-play.
 */
export class PlaySequencer {
  private anchorTime = 0;
  private anchorFrame = 0;
  private anchorReversed = false;
  private on = false;
  private readonly head: Playhead = { frame: 0, stopped: false, reversed: false };

  constructor(private readonly now: () => number) {}

  /** Whether playback is running (a `once` that reached its end stops itself in current()). */
  get playing(): boolean {
    return this.on;
  }

  /** Starts (or restarts) playback at `frame` (see playStart), on the forward leg. */
  start(spec: PlaySpec, frame: number): void {
    this.anchorTime = this.now();
    this.anchorFrame = playStart(spec, frame);
    this.anchorReversed = false;
    this.on = true;
    playhead(this.head, spec, this.anchorFrame, 0);
  }

  /** Stops playback. */
  stop(): void {
    this.on = false;
  }

  /**
   * The playhead now (a reused object: copy what you keep); while stopped,
   * the last one computed. When `once` reaches its end, playback stops and
   * `stopped` is true.
   */
  current(spec: PlaySpec): Playhead {
    if (!this.on) return this.head;
    playhead(this.head, spec, this.anchorFrame, (this.now() - this.anchorTime) / 1000, this.anchorReversed);
    if (this.head.stopped) this.on = false;
    return this.head;
  }

  /**
   * Re-anchors at the playhead reached under `spec` (call it with the OLD spec
   * before changing fps, speed, loop or range mid-play), keeping the
   * ping-pong leg, so the new spec continues from where playback is.
   */
  reanchor(spec: PlaySpec): void {
    if (!this.on) return;
    const head = playhead(this.head, spec, this.anchorFrame, (this.now() - this.anchorTime) / 1000, this.anchorReversed);
    this.anchorTime = this.now();
    this.anchorFrame = head.frame;
    this.anchorReversed = head.reversed;
  }
}
