// Frame arithmetic for the studio and its play clock. Playback runs on the
// anim layer's sequencer (anim/clock.ts: loop, once, ping-pong, speed, the
// play range), anchored at (time, frame) when it starts, so the frame shown
// is always the anchor moved by elapsed-seconds x fps x |speed| frames: a
// slow machine drops frames, it never slows the animation down.
// Invariants: every frame returned is an integer inside the play bounds;
// the clock reads time only through the injected `now` (performance.now in
// the page, a counter in tests); changing the playback fields mid-play
// re-anchors, so playback continues from where it is.
// Cost: O(1), no allocation per frame.
import { PlaySequencer, stepFrame, type PlaySpec } from '../../anim/clock';
import { type PlaybackFields, playBounds, toPlaySpec } from './playfields';

/** `frame` moved by `delta`, wrapping around the inclusive range [start, end]. */
export function wrapFrame(frame: number, delta: number, start: number, end: number): number {
  return stepFrame(frame, delta, start, end);
}

/** `frame` clamped into [start, end] and rounded to an integer. */
export function clampFrame(frame: number, start: number, end: number): number {
  return Math.min(end, Math.max(start, Math.round(frame)));
}

/** The studio's play clock: the sequencer under the scene's playback fields. */
export class PlayClock {
  private readonly sequencer: PlaySequencer;
  private spec: PlaySpec | null = null;

  constructor(now: () => number = () => performance.now()) {
    this.sequencer = new PlaySequencer(now);
  }

  get playing(): boolean {
    return this.sequencer.playing;
  }

  /** Starts (or restarts) playback at `frame` under `fields` at `fps`. */
  start(fields: PlaybackFields, fps: number, frame: number): void {
    this.spec = toPlaySpec(fields, fps);
    this.sequencer.start(this.spec, frame);
  }

  /** Stops playback. */
  stop(): void {
    this.sequencer.stop();
  }

  /** The playback fields or fps changed: continue from the frame reached, under the new ones. */
  retime(fields: PlaybackFields, fps: number): void {
    if (this.spec && this.playing) this.sequencer.reanchor(this.spec);
    this.spec = toPlaySpec(fields, fps);
  }

  /** The frame to show now (after `once` reached its end, `playing` turns false). */
  frame(): number {
    return this.spec ? this.sequencer.current(this.spec).frame : 0;
  }
}

/** `[` / `]` inside the play bounds of `fields`. */
export function stepInBounds(fields: PlaybackFields, frame: number, delta: number): number {
  const [from, to] = playBounds(fields);
  return stepFrame(frame, delta, from, to);
}
