// The runtime scene model the studio edits: plain mutable records whose
// objects carry a Timeline. Produced by parseScene, written by serializeScene.
// Invariants (kept by parseScene; the studio must keep them when it edits):
// names unique per kind, parents/meshes/materials name existing entries,
// no parent cycles, matrices are 16 finite numbers with last row 0 0 0 1,
// colours are 3 numbers in [0, 1], timeline.start < timeline.end (integers),
// a play range lies within them (integers, from < to), speed is non-zero.
// Cost: data only.
import type { Mode } from '../anim/mode';
import type { Timeline } from '../anim/timeline';
import type { LoopMode } from '../anim/clock';

/** The value of the file's `format` field. */
export const FORMAT = 'inbetween-scene';
/**
 * Versions this build reads. It writes 1 for a scene that uses no version 2
 * field (so version 1 files re-save byte for byte) and 2 otherwise.
 */
export const SUPPORTED_VERSIONS: readonly number[] = [1, 2];
/** Meshes every scene has without declaring them. */
export const BUILTIN_MESHES = ['Cube', 'Sphere', 'Cylinder', 'Plane', 'Torus'] as const;
/** A built-in mesh's name. */
export type BuiltinMesh = (typeof BUILTIN_MESHES)[number];
/** The values of a declared mesh's `primitive` field (built-in meshes in lower case). */
export const PRIMITIVES = ['cube', 'sphere', 'cylinder', 'plane', 'torus'] as const;
/** A primitive's name. */
export type Primitive = (typeof PRIMITIVES)[number];

/** Linear RGB, each component in [0, 1]. */
export type Color = [number, number, number];
/** A point or direction. */
export type Vec3 = [number, number, number];

/**
 * Playback range (inclusive integer frames), rate and scene-wide
 * interpolation; and the version 2 timing fields (design.md 3.6), optional so
 * that a version 1 scene is written without them: absent `loop` is "loop",
 * absent `speed` is 1, absent or null `playRange` is no play range. parseScene
 * always fills all three.
 */
export interface SceneTimeline {
  fps: number;
  start: number;
  end: number;
  interpolation: Mode;
  loop?: LoopMode;
  speed?: number;
  playRange?: [number, number] | null;
}

/** A declared mesh: exactly one of `obj` (Wavefront OBJ text) and `primitive` is non-null. */
export interface MeshDecl {
  name: string;
  obj: string | null;
  primitive: Primitive | null;
}

/** A Phong-style material. */
export interface Material {
  name: string;
  color: Color;
  shininess: number;
}

/** A node of the scene graph. */
export interface SceneObject {
  name: string;
  /** The parent object's name, or null for a root. */
  parent: string | null;
  /** A declared or built-in mesh name, or null for an empty group (a pivot). */
  mesh: string | null;
  /** A material name, or null for the renderer's default material. */
  material: string | null;
  /** The rest matrix (column-major, 16 numbers) as written in the file. */
  matrix: Float64Array;
  /** Keyframes of the local matrix (always at least one). */
  timeline: Timeline;
  /** Interpolation override, or null to follow the scene's. */
  interpolation: Mode | null;
}

/** A scene camera; `matrix` maps camera space to world (the camera looks down its -z). */
export interface Camera {
  name: string;
  matrix: Float64Array;
  /** Vertical field of view in degrees, 0 < fovY < 180. */
  fovY: number;
  near: number;
  far: number;
}

/** A point light. */
export interface Light {
  name: string;
  position: Vec3;
  color: Color;
  intensity: number;
}

/** A whole scene (file format version 1 or 2). */
export interface Scene {
  name: string;
  timeline: SceneTimeline;
  background: Color;
  meshes: MeshDecl[];
  materials: Material[];
  objects: SceneObject[];
  cameras: Camera[];
  lights: Light[];
}

/** Defaults for the optional parts of a file. */
export const DEFAULTS = {
  name: 'Untitled',
  fps: 24,
  start: 0,
  end: 100,
  interpolation: 'polar-slerp' as Mode,
  background: [0.1, 0.1, 0.12] as Color,
  shininess: 32,
} as const;
