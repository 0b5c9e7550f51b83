// Mesh data: the plain triangle-list shape every mesh source produces (the
// built-in primitives here, the scene's OBJ parser there) and the renderer
// uploads. Pure; no WebGL.
// Invariants: `positions` and `normals` hold xyz triples of equal count;
// `indices` holds triangle corners (a multiple of 3), counter-clockwise seen
// from outside, each < the vertex count. Cost: `meshStats` is O(n).

/** A triangle mesh in object space. The scene's OBJ parser produces the same shape. */
export interface MeshData {
  /** Vertex positions, xyz per vertex. */
  positions: Float32Array;
  /** Unit vertex normals, xyz per vertex, same count as `positions`. */
  normals: Float32Array;
  /** Triangle list, three vertex indices per triangle, counter-clockwise seen from outside. */
  indices: Uint32Array;
  /**
   * Optional coarser versions of the same shape, finest first (the built-ins
   * have two). The renderer draws one of them when the object is small on
   * screen (see culling.ts); their own `lods` are ignored.
   */
  lods?: readonly MeshData[];
}

/** Vertex and triangle counts of a mesh. */
export interface MeshStats {
  vertices: number;
  triangles: number;
}

/** Counts of a mesh; throws if its arrays are inconsistent (so a bad mesh fails at upload, not as garbage on screen). */
export function meshStats(mesh: MeshData): MeshStats {
  const vertices = mesh.positions.length / 3;
  if (!Number.isInteger(vertices) || mesh.normals.length !== mesh.positions.length) {
    throw new Error(`mesh: ${mesh.positions.length} position and ${mesh.normals.length} normal components do not match`);
  }
  if (mesh.indices.length % 3 !== 0) throw new Error(`mesh: ${mesh.indices.length} indices is not a multiple of 3`);
  for (let i = 0; i < mesh.indices.length; i++) {
    if (mesh.indices[i] >= vertices) throw new Error(`mesh: index ${mesh.indices[i]} at ${i} is out of range (${vertices} vertices)`);
  }
  return { vertices, triangles: mesh.indices.length / 3 };
}

/**
 * Bounding sphere of a mesh's positions into out[o..o+3] = (cx, cy, cz, r):
 * centred on the bounding box, radius to the farthest vertex. Empty meshes give zeros.
 */
export function meshBounds(out: Float64Array, o: number, mesh: MeshData): void {
  const p = mesh.positions;
  let x0 = Infinity, y0 = Infinity, z0 = Infinity, x1 = -Infinity, y1 = -Infinity, z1 = -Infinity;
  for (let i = 0; i + 2 < p.length; i += 3) {
    x0 = Math.min(x0, p[i]); x1 = Math.max(x1, p[i]);
    y0 = Math.min(y0, p[i + 1]); y1 = Math.max(y1, p[i + 1]);
    z0 = Math.min(z0, p[i + 2]); z1 = Math.max(z1, p[i + 2]);
  }
  if (!(x1 >= x0)) {
    out.fill(0, o, o + 4);
    return;
  }
  const cx = (x0 + x1) / 2, cy = (y0 + y1) / 2, cz = (z0 + z1) / 2;
  let r2 = 0;
  for (let i = 0; i + 2 < p.length; i += 3) r2 = Math.max(r2, (p[i] - cx) ** 2 + (p[i + 1] - cy) ** 2 + (p[i + 2] - cz) ** 2);
  out[o] = cx; out[o + 1] = cy; out[o + 2] = cz; out[o + 3] = Math.sqrt(r2);
}

/**
 * What packing needs to know about the uploaded meshes, by slot (one slot per
 * name): the index of its finest level among all uploaded meshes, its number of
 * levels, and its bounding sphere (of the finest level).
 */
export interface MeshCatalog {
  readonly index: ReadonlyMap<string, number>;
  readonly first: Int32Array;
  readonly levels: Int32Array;
  readonly bounds: Float64Array;
  /** Uploaded meshes counting every level. */
  readonly meshCount: number;
}

/** The catalog of a mesh map, in its iteration order, levels flattened finest first. */
export function createCatalog(source: ReadonlyMap<string, MeshData>): MeshCatalog {
  const index = new Map<string, number>();
  const first = new Int32Array(source.size);
  const levels = new Int32Array(source.size);
  const bounds = new Float64Array(4 * source.size);
  let meshCount = 0;
  for (const [name, mesh] of source) {
    const slot = index.size;
    index.set(name, slot);
    first[slot] = meshCount;
    levels[slot] = 1 + (mesh.lods?.length ?? 0);
    meshBounds(bounds, 4 * slot, mesh);
    meshCount += levels[slot];
  }
  return { index, first, levels, bounds, meshCount };
}

/** Every level of every mesh in catalog order (what to upload, index by index). */
export function catalogMeshes(source: ReadonlyMap<string, MeshData>): MeshData[] {
  const out: MeshData[] = [];
  for (const mesh of source.values()) out.push(mesh, ...(mesh.lods ?? []));
  return out;
}
