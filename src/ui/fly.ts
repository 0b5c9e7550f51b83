// Held-key state for flying the camera (design.md 3.4: w a s d, Shift/Space,
// q/e, arrows). Key events record which physical keys are down; the frame loop
// samples the state into preallocated vectors each frame.
// Invariants: Shift flies down only once it has been held alone for
// SHIFT_DELAY_MS and no action key was typed with it, so typing `{`, `}` or
// `?` (Shift chords) never nudges the camera; releasing focus clears all keys.
// Cost: O(held keys) per sample, no allocation.
import { FLY_KEYS } from './keys';

/** How long Shift must be held before it counts as "fly down". */
export const SHIFT_DELAY_MS = 150;

/** Camera motion requested this frame, each component in -1..1. */
export interface FlyInput {
  /** (right, up, back) in camera space. */
  readonly move: Float64Array;
  /** (pitch, yaw, roll). */
  readonly turn: Float64Array;
}

/** Creates a zeroed {@link FlyInput}. */
export function createFlyInput(): FlyInput {
  return { move: new Float64Array(3), turn: new Float64Array(3) };
}

/** Which fly keys are held, and since when. */
export class FlyKeys {
  private readonly since = new Map<string, number>();
  private shiftSpoiled = false;

  /** Records a key press; returns true when the code is a fly key. */
  down(code: string, now: number): boolean {
    if (!(code in FLY_KEYS)) return false;
    if (!this.since.has(code)) this.since.set(code, now);
    return true;
  }

  /** Records a release. */
  up(code: string): void {
    this.since.delete(code);
    if (!this.since.has('ShiftLeft') && !this.since.has('ShiftRight')) this.shiftSpoiled = false;
  }

  /** An action key was typed: a Shift held now was part of a chord, not a fly. */
  chord(): void {
    if (this.since.has('ShiftLeft') || this.since.has('ShiftRight')) this.shiftSpoiled = true;
  }

  /** Forgets every key (window blur, focus moved into a field). */
  clear(): void {
    this.since.clear();
    this.shiftSpoiled = false;
  }

  /** True when at least one key is held (the frame loop keeps drawing). */
  active(): boolean {
    return this.since.size > 0;
  }

  /** Writes the held keys' motion into `out`; returns whether any component is non-zero. */
  sample(out: FlyInput, now: number): boolean {
    out.move.fill(0);
    out.turn.fill(0);
    let any = false;
    for (const [code, t] of this.since) {
      if (code.startsWith('Shift') && (this.shiftSpoiled || now - t < SHIFT_DELAY_MS)) continue;
      const effect = FLY_KEYS[code];
      const v = effect.vector === 'move' ? out.move : out.turn;
      v[effect.axis] = Math.max(-1, Math.min(1, v[effect.axis] + effect.sign));
      any = true;
    }
    return any;
  }
}
