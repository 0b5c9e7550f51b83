// Held-key state for flying the camera (design.md 3.4: w a s d, Shift/Space,
// q/e, arrows). Key events record which physical keys (event.code) are down
// and since when; the frame loop hands the effective ones to the camera's key
// state each frame.
// Invariants: Shift flies down only once it has been held alone for
// SHIFT_DELAY_MS and no action key was typed with it, so typing `{`, `}` or
// `?` (Shift chords) never nudges the camera; clear() (window blur, focus
// moved into a field) releases everything.
// Cost: O(13) per apply, no allocation (fixed arrays indexed by key).

/** The physical keys that fly the camera, in a fixed order. */
export const FLY_CODES: readonly string[] = [
  'KeyW', 'KeyS', 'KeyA', 'KeyD', 'Space', 'ShiftLeft', 'ShiftRight',
  'KeyQ', 'KeyE', 'ArrowUp', 'ArrowDown', 'ArrowLeft', 'ArrowRight',
];

/** How long Shift must be held before it counts as "fly down". */
export const SHIFT_DELAY_MS = 150;

const INDEX = new Map(FLY_CODES.map((code, i) => [code, i]));
const SHIFTS = [INDEX.get('ShiftLeft')!, INDEX.get('ShiftRight')!];

/** Receives each fly key's state. */
export type KeySink = (code: string, down: boolean) => void;

/** Which fly keys are held, and since when. */
export class FlyKeys {
  private readonly since = new Float64Array(FLY_CODES.length).fill(-1);
  private held = 0;
  private shiftSpoiled = false;

  /** Records a key press; returns true when the code is a fly key. */
  down(code: string, now: number): boolean {
    const i = INDEX.get(code);
    if (i === undefined) return false;
    if (this.since[i] < 0) {
      this.since[i] = now;
      this.held++;
    }
    return true;
  }

  /** Records a release; returns true when the code is a fly key. */
  up(code: string): boolean {
    const i = INDEX.get(code);
    if (i === undefined) return false;
    if (this.since[i] >= 0) this.held--;
    this.since[i] = -1;
    if (!this.shiftHeld()) this.shiftSpoiled = false;
    return true;
  }

  /** An action key was typed: a Shift held now is part of a chord, not a fly. */
  chord(): void {
    if (this.shiftHeld()) this.shiftSpoiled = true;
  }

  /** Releases every key. */
  clear(): void {
    this.since.fill(-1);
    this.held = 0;
    this.shiftSpoiled = false;
  }

  /** True while any fly key is held (the frame loop keeps sampling). */
  active(): boolean {
    return this.held > 0;
  }

  /** Whether `code` currently counts as held at time `now`. */
  effective(code: string, now: number): boolean {
    const i = INDEX.get(code);
    return i !== undefined && this.isEffective(i, now);
  }

  /**
   * Reports every fly key's state at `now` to `sink` (so the receiver needs no
   * clearing); ShiftLeft and ShiftRight both report "either Shift", since they
   * mean the same (fly down) and may feed one field. Returns whether any is down.
   */
  apply(now: number, sink: KeySink): boolean {
    let any = false;
    const shift = this.isEffective(SHIFTS[0], now) || this.isEffective(SHIFTS[1], now);
    for (let i = 0; i < FLY_CODES.length; i++) {
      const on = i === SHIFTS[0] || i === SHIFTS[1] ? shift : this.isEffective(i, now);
      sink(FLY_CODES[i], on);
      any ||= on;
    }
    return any;
  }

  private isEffective(i: number, now: number): boolean {
    const t = this.since[i];
    if (t < 0) return false;
    if (i === SHIFTS[0] || i === SHIFTS[1]) return !this.shiftSpoiled && now - t >= SHIFT_DELAY_MS;
    return true;
  }

  private shiftHeld(): boolean {
    return this.since[SHIFTS[0]] >= 0 || this.since[SHIFTS[1]] >= 0;
  }
}
