// The mesh table a scene needs: the built-in meshes (generated once per page)
// plus the scene's declared meshes (primitives under another name, or parsed
// OBJ text), keyed by the names objects use.
// Invariants: a declared mesh replaces a built-in of the same name; a mesh
// whose OBJ text does not parse is left out (objects naming it are skipped by
// the renderer; parseScene already rejects such files).
// Cost: built-ins generated once; OBJ parsing per declared mesh per load.
import type { Scene } from '../../scene';
import { resolveMesh } from '../../scene/runtime';
import type { MeshData } from '../../render/mesh';
import { builtinMeshes } from '../../render/primitives';

let builtins: Map<string, MeshData> | null = null;

/** Primitive names (lower case) to their built-in mesh. */
function builtin(): Map<string, MeshData> {
  builtins ??= builtinMeshes();
  return builtins;
}

/** Name -> mesh data for every mesh `scene` can reference. */
export function buildMeshes(scene: Scene): Map<string, MeshData> {
  const out = new Map(builtin());
  for (const decl of scene.meshes) {
    const source = resolveMesh(scene, decl.name);
    if (!source) continue;
    if (source.kind === 'obj') out.set(decl.name, source.data);
    else {
      const data = [...builtin()].find(([name]) => name.toLowerCase() === source.primitive)?.[1];
      if (data) out.set(decl.name, data);
    }
  }
  return out;
}
