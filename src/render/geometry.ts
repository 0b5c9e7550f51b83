// Mesh geometry on the GPU: one VAO per mesh and level of detail (positions,
// normals, indices), a table of them with its catalog (names, levels, bounds),
// and the per-instance attribute bindings that point a mesh's VAO at a range of
// a packed instance buffer (see instances.ts).
// Invariants: attribute locations are fixed (ATTRIB) and shared by every mesh
// shader; instance attributes have divisor 1 and are re-pointed per draw group
// (WebGL2 has no base instance). A table belongs to one context; after a loss
// build a new one from the same MeshData. Cost: upload once per mesh; binding
// instances is 10 attribute-pointer calls per draw group.
import type { MeshCatalog, MeshData } from './mesh';
import { catalogMeshes, createCatalog, meshStats } from './mesh';
import { createStaticBuffer } from './buffer';
import { INSTANCE_BYTES, SLOT } from './instances';

/** Vertex attribute locations used by every mesh shader. */
export const ATTRIB = {
  position: 0,
  normal: 1,
  /** mat4, locations 2..5. */
  world: 2,
  /** mat3, locations 6..8. */
  normalMatrix: 6,
  color: 9,
  /** vec2: shininess, selected. */
  material: 10,
  /** uint pick id. */
  id: 11,
} as const;

/** One uploaded mesh. */
export interface GpuMesh {
  readonly vao: WebGLVertexArrayObject;
  readonly buffers: readonly WebGLBuffer[];
  readonly indexCount: number;
}

/** Uploads a mesh into a new VAO and enables its instance attributes. */
export function createGpuMesh(gl: WebGL2RenderingContext, mesh: MeshData): GpuMesh {
  meshStats(mesh);
  const vao = gl.createVertexArray();
  if (!vao) throw new Error('WebGL: could not create a vertex array (context lost?)');
  gl.bindVertexArray(vao);
  const positions = createStaticBuffer(gl, gl.ARRAY_BUFFER, mesh.positions);
  gl.enableVertexAttribArray(ATTRIB.position);
  gl.vertexAttribPointer(ATTRIB.position, 3, gl.FLOAT, false, 0, 0);
  const normals = createStaticBuffer(gl, gl.ARRAY_BUFFER, mesh.normals);
  gl.enableVertexAttribArray(ATTRIB.normal);
  gl.vertexAttribPointer(ATTRIB.normal, 3, gl.FLOAT, false, 0, 0);
  const indices = createStaticBuffer(gl, gl.ELEMENT_ARRAY_BUFFER, mesh.indices);
  for (let a = ATTRIB.world; a <= ATTRIB.id; a++) {
    gl.enableVertexAttribArray(a);
    gl.vertexAttribDivisor(a, 1);
  }
  gl.bindVertexArray(null);
  return { vao, buffers: [positions, normals, indices], indexCount: mesh.indices.length };
}

/**
 * Points the bound VAO's instance attributes at `buffer`, starting at instance
 * `first`. Call with the mesh's VAO bound.
 */
export function bindInstances(gl: WebGL2RenderingContext, buffer: WebGLBuffer, first: number): void {
  gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
  const base = first * INSTANCE_BYTES;
  for (let c = 0; c < 4; c++) gl.vertexAttribPointer(ATTRIB.world + c, 4, gl.FLOAT, false, INSTANCE_BYTES, base + 4 * (SLOT.world + 4 * c));
  for (let c = 0; c < 3; c++) gl.vertexAttribPointer(ATTRIB.normalMatrix + c, 3, gl.FLOAT, false, INSTANCE_BYTES, base + 4 * (SLOT.normal + 3 * c));
  gl.vertexAttribPointer(ATTRIB.color, 4, gl.FLOAT, false, INSTANCE_BYTES, base + 4 * SLOT.color);
  gl.vertexAttribPointer(ATTRIB.material, 2, gl.FLOAT, false, INSTANCE_BYTES, base + 4 * SLOT.shininess);
  gl.vertexAttribIPointer(ATTRIB.id, 1, gl.UNSIGNED_INT, INSTANCE_BYTES, base + 4 * SLOT.id);
}

/** Deletes a mesh's VAO and buffers. */
export function deleteGpuMesh(gl: WebGL2RenderingContext, m: GpuMesh): void {
  gl.deleteVertexArray(m.vao);
  for (const b of m.buffers) gl.deleteBuffer(b);
}

/** Uploaded meshes (every level of every mesh, in catalog order) and their catalog. */
export interface MeshTable {
  readonly catalog: MeshCatalog;
  readonly meshes: readonly GpuMesh[];
}

/** Uploads every mesh of `source` and its coarser levels, in iteration order. */
export function createMeshTable(gl: WebGL2RenderingContext, source: ReadonlyMap<string, MeshData>): MeshTable {
  return { catalog: createCatalog(source), meshes: catalogMeshes(source).map((m) => createGpuMesh(gl, m)) };
}

/** Deletes every mesh of a table. */
export function deleteMeshTable(gl: WebGL2RenderingContext, t: MeshTable): void {
  for (const m of t.meshes) deleteGpuMesh(gl, m);
}
