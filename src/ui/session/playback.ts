// Frame arithmetic for the studio: wrap-around stepping and the time-based
// playback clock. Playback is anchored at (time, frame) when it starts, so the
// frame shown is always start-frame + elapsed-seconds x fps: a slow machine
// drops frames, it never slows the animation down.
// Invariants: every frame returned is an integer in [start, end].
// Cost: O(1), no allocation.

/** `frame` moved by `delta`, wrapping around the inclusive range [start, end]. */
export function wrapFrame(frame: number, delta: number, start: number, end: number): number {
  const length = end - start + 1;
  if (length <= 1) return start;
  const offset = (((Math.round(frame) - start + delta) % length) + length) % length;
  return start + offset;
}

/** `frame` clamped into [start, end] and rounded to an integer. */
export function clampFrame(frame: number, start: number, end: number): number {
  return Math.min(end, Math.max(start, Math.round(frame)));
}

/** The wall-clock anchor of playback. */
export class PlayClock {
  private anchorTime = 0;
  private anchorFrame = 0;
  private on = false;

  get playing(): boolean {
    return this.on;
  }

  /** Starts (or re-anchors) playback at `frame`, time `now` in milliseconds. */
  start(now: number, frame: number): void {
    this.anchorTime = now;
    this.anchorFrame = frame;
    this.on = true;
  }

  /** Stops playback. */
  stop(): void {
    this.on = false;
  }

  /** The frame to show at time `now` (ms) for `fps`, wrapping in [start, end]. */
  frameAt(now: number, fps: number, start: number, end: number): number {
    const elapsed = Math.max(0, now - this.anchorTime) / 1000;
    return wrapFrame(this.anchorFrame, Math.floor(elapsed * fps + 1e-9), start, end);
  }
}
