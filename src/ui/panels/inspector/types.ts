// The inspector's data and callbacks, shared by the eager shell (inspector.ts)
// and the lazily loaded fields (fields.ts). Types only.
import type { Mode } from '../../../anim/mode';

/** Descriptive facts about the selected object. */
export interface InspectorInfo {
  readonly name: string;
  readonly mesh: string;
  readonly material: string;
  readonly parent: string;
  /** The object's own mode, or null when it follows the scene. */
  readonly mode: Mode | null;
  readonly sceneMode: Mode;
}

/** What the inspector reports. */
export interface InspectorCallbacks {
  /** A field edit produced this new local matrix (a fresh array the callee may keep). */
  onMatrix(m: Float64Array): void;
  /** The per-object interpolation select changed (null: follow the scene). */
  onMode(mode: Mode | null): void;
  /** The "key" / "remove key" buttons. */
  onKey(): void;
  onUnkey(): void;
}
