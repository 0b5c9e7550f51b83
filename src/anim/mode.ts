// Interpolation modes: the names a scene file and the studio use.
// Invariant: MODES lists every Mode exactly once, in the order the UI shows them.
// Cost: constant.

/** How a timeline fills the frames between two keys. */
export type Mode = 'step' | 'linear-matrix' | 'polar-slerp' | 'catmull-rom';

/** Every mode, in display order. `polar-slerp` is the default. */
export const MODES: readonly Mode[] = ['step', 'linear-matrix', 'polar-slerp', 'catmull-rom'];

/** The mode used when neither the scene nor the object names one. */
export const DEFAULT_MODE: Mode = 'polar-slerp';

/** Narrows an arbitrary value to a Mode. */
export function isMode(value: unknown): value is Mode {
  return typeof value === 'string' && (MODES as readonly string[]).includes(value);
}
