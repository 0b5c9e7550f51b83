// The scene layer's public surface: the runtime model, version 1 and 2 validation
// and loading, canonical saving, the OBJ reader and the engine bridge.
// Pure TypeScript (no DOM, no Node modules); see docs/scene-format.md.
export { parseScene, formatErrors, type SceneResult } from './load';
export type { SceneError } from './check';
export { serializeScene, sceneVersion } from './serialize';
export { createEngine, cloneScene, cloneTimeline, resolveMesh, type MeshSource } from './runtime';
export { parseObj, type MeshData, type ObjResult } from './obj';
export {
  FORMAT, SUPPORTED_VERSIONS, BUILTIN_MESHES, PRIMITIVES, DEFAULTS,
  type BuiltinMesh, type Primitive, type Color, type Vec3, type SceneTimeline, type MeshDecl,
  type Material, type SceneObject, type Camera, type Light, type Scene,
} from './model';
