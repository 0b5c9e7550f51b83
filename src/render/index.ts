// The render layer's public surface: what src/app.ts and src/ui may use.
// Invariants: everything WebGL sits behind Renderer; the rest (primitives,
// cameras, rays, manipulator math) is pure and runs in Node.
// Cost: re-exports only.
export type { MeshData, MeshStats } from './mesh';
export { meshStats } from './mesh';
export { BUILTIN_MESHES, builtinMeshes, cone, cube, cylinder, plane, sphere, torus } from './primitives';
export type {
  DrawItem, Dots, FrameDesc, Ghost, Light, Manipulator, ManipulatorKind, Mat4Like, Pane, Polyline, Rect, Rgb, Rgba,
} from './frame';
export { Renderer, type PickResult, type RenderStats, type RendererOptions } from './renderer';
export {
  anyKey, clearKeys, createKeyState, FlyController, OrbitController, perspective, sceneCameraMatrices, setKey, viewFromCamera,
  type KeyState, type SceneCamera,
} from './camera';
// Rays, hit testing and drag math (ray.ts, handlehit.ts, handledrag.ts) are
// imported directly by what uses them, so the studio can load them on demand.
export { HANDLE, manipulatorBasis, manipulatorScale, type ManipulateSpace } from './manipulate';
export { AXIS_COLORS } from './manipulator';
export { MAX_LIGHTS } from './lights';
