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
