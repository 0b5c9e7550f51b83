// Frame navigation and playback of the studio: the play clock (the anim
// layer's sequencer, anim/clock.ts: loop, once, ping-pong, speed, the play
// range) and the Transport that moves the session's engine: go to a frame,
// `[` / `]` inside the play range, Home / End at its ends, play / pause.
// Playback is anchored at (time, frame) when it starts, so the frame shown is
// always the anchor moved by elapsed-seconds x fps x |speed| frames: a slow
// machine drops frames, it never slows the animation down.
// Invariants: every frame played is an integer inside the play bounds; time
// is read only through the injected `now` (performance.now in the page, a
// counter in tests); an edit of the playback fields or fps mid-play
// re-anchors, so playback continues from where it is; a new scene stops it.
// Cost: O(1), no allocation per frame.
import { PlaySequencer, stepFrame, type PlaySpec } from '../../anim/clock';
import { type PlaybackFields, playBounds, readPlayback, toPlaySpec } from './playfields';
import { Emitter } from './signal';
import type { SessionStore } from './store';

/** `frame` clamped into [start, end] and rounded to an integer. */
export function clampFrame(frame: number, start: number, end: number): number {
  return Math.min(end, Math.max(start, Math.round(frame)));
}

/** `[` / `]` inside the play bounds of `fields` (wrapping). */
export function stepInBounds(fields: PlaybackFields, frame: number, delta: number): number {
  const [from, to] = playBounds(fields);
  return stepFrame(frame, delta, from, to);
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

/** Frame navigation and playback of a store's session. */
export class Transport {
  readonly clock: PlayClock;
  /** After playback starts or stops (also when `once` reaches its end). */
  readonly playingChanged = new Emitter<boolean>();

  constructor(private readonly store: SessionStore, now?: () => number) {
    this.clock = new PlayClock(now);
    store.changed.subscribe((c) => {
      const s = store.session!;
      if (c.kind === 'load') this.stop();
      else this.clock.retime(readPlayback(s.scene), s.engine.fps);
    });
  }

  get playing(): boolean {
    return this.clock.playing;
  }

  /** Moves to an integer frame (clamped to the timeline), re-anchoring playback. */
  goTo(frame: number): void {
    const s = this.store.session;
    if (!s) return;
    const f = clampFrame(frame, s.engine.start, s.engine.end);
    s.engine.setFrame(f);
    if (this.playing) this.clock.start(readPlayback(s.scene), s.engine.fps, f);
  }

  /** Steps by delta, wrapping inside the play range (else the timeline). */
  step(delta: number): void {
    const s = this.store.session;
    if (s) this.goTo(stepInBounds(readPlayback(s.scene), s.engine.frame, delta));
  }

  /** The frames playback, `[` / `]` and Home / End use: the play range, else start..end. */
  bounds(): [number, number] {
    const s = this.store.session;
    return s ? playBounds(readPlayback(s.scene)) : [0, 0];
  }

  /** Play / pause. */
  toggle(): void {
    const s = this.store.session;
    if (!s) return;
    if (this.playing) this.clock.stop();
    else this.clock.start(readPlayback(s.scene), s.engine.fps, s.engine.frame);
    this.playingChanged.emit(this.playing);
  }

  /** Stops playback if it runs. */
  stop(): void {
    if (this.playing) this.toggle();
  }

  /** Once per animation frame: puts the engine on the clock's frame. */
  advance(): void {
    const s = this.store.session;
    if (!s || !this.playing) return;
    const f = this.clock.frame();
    if (f !== s.engine.frame) s.engine.setFrame(f);
    if (!this.playing) this.playingChanged.emit(false); // `once` reached its end
  }
}
