// What one call to `Renderer.render` draws: plain data, no WebGL, no classes.
// The app builds these objects once and mutates them (matrices, flags, counts)
// between frames, so describing a frame allocates nothing.
// Invariants: matrices are column-major 4x4 (Float64Array preferred; any
// ArrayLike works), colours are linear 0..1 values, sizes are CSS pixels.
// Cost: types only.

/** Three numbers, 0..1. */
export type Rgb = ArrayLike<number>;
/** Four numbers, 0..1; the fourth is opacity. */
export type Rgba = ArrayLike<number>;
/** A column-major 4x4 matrix: 16 numbers (at `offset` when given alongside). */
export type Mat4Like = ArrayLike<number>;

/** A rectangle in CSS pixels, relative to the canvas's top-left corner. */
export interface Rect {
  x: number;
  y: number;
  width: number;
  height: number;
}

/** A point light in world space (no attenuation). */
export interface Light {
  position: ArrayLike<number>;
  color: Rgb;
  intensity: number;
}

/** One opaque, lit, pickable object. */
export interface DrawItem {
  /** Name of a mesh given to `Renderer.setMeshes`; items naming an unknown mesh are skipped. */
  mesh: string;
  /** Object-to-world matrix; 16 numbers starting at `offset` (so a flat buffer of all worlds works). */
  world: Mat4Like;
  /** Index of the first of the 16 numbers in `world`; default 0. */
  offset?: number;
  color: Rgb;
  /** Blinn-Phong exponent (e.g. 8 matte .. 128 glossy). */
  shininess: number;
  /** Draws the selection outline and rim tint. */
  selected?: boolean;
}

/** A translucent tinted copy of a mesh (onion skin), drawn after the opaque items without writing depth. */
export interface Ghost {
  mesh: string;
  world: Mat4Like;
  offset?: number;
  /** Tint and opacity. */
  color: Rgba;
}

/** A world-space polyline, one pixel wide. */
export interface Polyline {
  /** xyz per point. */
  points: ArrayLike<number>;
  /** Number of points to draw; default `points.length / 3`. */
  count?: number;
  color: Rgb;
  /** Opacity; default 1. */
  alpha?: number;
  /** Drawn over everything (no depth test) when true. */
  onTop?: boolean;
}

/** Round dots at world-space points (frame dots, keyframe markers). */
export interface Dots {
  /** xyz per dot. */
  points: ArrayLike<number>;
  /** Number of dots; default `points.length / 3`. */
  count?: number;
  color: Rgb;
  alpha?: number;
  /** Diameter in CSS pixels. */
  size: number;
  onTop?: boolean;
}

/** The manipulator handles: translate arrows, rotate rings or scale boxes. */
export type ManipulatorKind = 'translate' | 'rotate' | 'scale';

/** A manipulator drawn on top of the pane at constant screen size. */
export interface Manipulator {
  kind: ManipulatorKind;
  /** World-space centre (the selected object's origin), xyz. */
  origin: ArrayLike<number>;
  /**
   * Axis directions in world space: a column-major 3x3 whose columns are the X, Y
   * and Z handles (unit length is not required; see `manipulatorBasis`).
   */
  basis: ArrayLike<number>;
  /** Handle length in CSS pixels (e.g. 100). */
  size: number;
  /** Highlighted axis 0..2, or -1. */
  hovered: number;
}

/** One view into the scene: a viewport, a camera and what to draw. */
export interface Pane {
  /** Where to draw, CSS pixels relative to the canvas. */
  viewport: Rect;
  /** World-to-camera matrix. */
  view: Mat4Like;
  /** Camera-to-clip matrix (use the pane's aspect ratio). */
  proj: Mat4Like;
  background: Rgb;
  /** Scene lights; when empty or absent a default three-light rig follows the camera. */
  lights?: readonly Light[];
  items: readonly DrawItem[];
  /**
   * Changes whenever an item's world, mesh or colour may have changed (absent:
   * unknown, always repacked). While it, the items array and the view stay the
   * same, a redraw re-sends only the items whose `selected` changed.
   */
  itemsVersion?: number;
  /**
   * The items whose world may have changed between itemsVersion `since` and
   * `itemsVersion` (absent or null: unknown). When the last pack was at
   * `since` (same items and view), only these are re-packed and re-sent,
   * unless one of them changes its draw group (mesh level, handedness) or
   * goes into or out of view: then everything is.
   */
  movedItems?: MovedItems | null;
  /** Draws the XZ grid with the X (red) and Z (blue) axis lines. */
  grid?: boolean;
  ghosts?: readonly Ghost[];
  lines?: readonly Polyline[];
  dots?: readonly Dots[];
  manipulator?: Manipulator | null;
}

/** What moved between two items versions (Pane.movedItems). */
export interface MovedItems {
  since: number;
  /** Item indices (items[0..count)); repeats are harmless. */
  items: ArrayLike<number>;
  count: number;
}

/** Everything one frame draws, pane by pane in order. */
export interface FrameDesc {
  panes: readonly Pane[];
}
