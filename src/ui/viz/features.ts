// The names the viz views share (viz.ts's toggles, vizviews.ts's drawing).
// Invariants: data only.
import type { Mode } from '../../anim';

/** The modes the compare view shows, left to right. */
export const COMPARE_MODES: readonly Mode[] = ['linear-matrix', 'polar-slerp', 'catmull-rom'];

/** A view feature with a toggle button. */
export type VizFeature = 'ghosts' | 'motion-path' | 'compare' | 'speed';
