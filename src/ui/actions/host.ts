// What the action handlers may touch in the studio, as narrow interfaces, so
// the handlers depend on parts and never on the composition root (no import
// cycle with src/app.ts). src/app.ts's Studio implements ActionHost.
// Invariants: types only.
import type { SessionStore } from '../session/store';
import type { CameraRig } from '../viewport/camerarig';
import type { ManipulatorTool } from '../viewport/manipulator';
import type { VizFeature } from '../viz/viz';

/** The transient message line. */
export interface StatusSink {
  show(message: string, ms?: number): void;
}

/** Frame navigation and playback. */
export interface FrameControl {
  /** Steps by delta with wrap-around. */
  step(delta: number): void;
  /** Goes to an integer frame (clamped). */
  goTo(frame: number): void;
  togglePlay(): void;
  /** The frames playback, `[` / `]` and Home / End use (the play range, else the timeline). */
  playBounds(): [number, number];
}

/** Everything the action handlers use. */
export interface ActionHost extends FrameControl {
  readonly store: SessionStore;
  readonly tool: ManipulatorTool;
  readonly rig: CameraRig;
  readonly status: StatusSink;
  readonly help: { readonly open: boolean; toggle(): void };
  readonly timeline: { readonly pinned: boolean; setPinned(pinned: boolean): void };
  readonly viz: { toggle(feature: VizFeature): void };
  /** The graph editor (panels/graph/dock.ts). */
  readonly graph: { toggle(): void };
  readonly view: ViewControl;
  readonly dopesheet: DopeSheetControl;
  /** Refreshes the tool buttons and the manipulator after a tool change. */
  syncTools(): void;
  /** Opens the file chooser. */
  chooseFile(): void;
  /** Downloads the scene file. */
  save(): void;
}

/** View framing and the grid. */
export interface ViewControl {
  grid: boolean;
  /**
   * Fits the selection (with its children) or every object, over the whole
   * animation, into the view (each pane's aspect), keeping the view direction.
   * Returns false when there is nothing to frame.
   */
  frame(target: 'selected' | 'all'): boolean;
}

/** The dope sheet's key commands. */
export interface DopeSheetControl {
  toggle(): void;
  selectAll(): void;
  escape(): void;
  deleteSelected(): void;
}
