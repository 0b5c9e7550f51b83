// Every GL resource the renderer owns, built together so a lost context can be
// rebuilt in one call from the retained CPU data (mesh maps).
// Invariants: a Gpu belongs to exactly one context generation; after
// `webglcontextlost` it is dropped (never deleted: its handles are dead) and a
// new one is created on `webglcontextrestored`. Cost: shader compiles and mesh
// uploads, once per context.
import type { MeshData } from './mesh';
import { createProgram, deleteProgram, prepareProgram, type Program } from './program';
import { createMeshTable, deleteMeshTable, type MeshTable } from './geometry';
import { createOverlay, type OverlayGpu } from './overlay';
import { createStreamBuffer, type StreamBuffer } from './buffer';
import { createPickTarget, deletePickTarget, type PickTarget } from './picking';
import { createOutlineTarget, deleteOutlineTarget, type OutlineTarget } from './outline';
import { FULLSCREEN_VS, ID_FS, ID_VS, LINE_FS, LINE_VS, MESH_FS, MESH_VS, OUTLINE_FS, POINT_FS } from './shaders';

/** The renderer's GL resources for one context. */
export interface Gpu {
  readonly lit: Program;
  readonly ids: Program;
  readonly lines: Program;
  readonly points: Program;
  readonly outline: Program;
  meshes: MeshTable;
  readonly handles: MeshTable;
  readonly overlay: OverlayGpu;
  readonly itemStream: StreamBuffer;
  readonly ghostStream: StreamBuffer;
  readonly selectionStream: StreamBuffer;
  readonly handleStream: StreamBuffer;
  readonly pick: PickTarget;
  readonly mask: OutlineTarget;
  /** An attribute-less VAO for the full-screen pass. */
  readonly emptyVao: WebGLVertexArrayObject;
}

/** The renderer's programs' sources: vertex, fragment. */
const PROGRAMS = {
  lit: [MESH_VS, MESH_FS], ids: [ID_VS, ID_FS], lines: [LINE_VS, LINE_FS], points: [LINE_VS, POINT_FS], outline: [FULLSCREEN_VS, OUTLINE_FS],
} as const;

/** Starts compiling and linking createGpu's programs on `gl`, so the GPU process works on them until createGpu asks (program.ts prepareProgram). */
export function prepareGpu(gl: WebGL2RenderingContext): void {
  for (const [vs, fs] of Object.values(PROGRAMS)) prepareProgram(gl, vs, fs);
}

/** Builds every program, mesh and target for `gl`. Throws with the info log if a shader fails. */
export function createGpu(gl: WebGL2RenderingContext, meshes: ReadonlyMap<string, MeshData>, handles: ReadonlyMap<string, MeshData>): Gpu {
  const emptyVao = gl.createVertexArray();
  if (!emptyVao) throw new Error('WebGL: could not create a vertex array (context lost?)');
  return {
    lit: createProgram(gl, ...PROGRAMS.lit),
    ids: createProgram(gl, ...PROGRAMS.ids),
    lines: createProgram(gl, ...PROGRAMS.lines),
    points: createProgram(gl, ...PROGRAMS.points),
    outline: createProgram(gl, ...PROGRAMS.outline),
    meshes: createMeshTable(gl, meshes),
    handles: createMeshTable(gl, handles),
    overlay: createOverlay(gl),
    itemStream: createStreamBuffer(gl),
    ghostStream: createStreamBuffer(gl),
    selectionStream: createStreamBuffer(gl),
    handleStream: createStreamBuffer(gl),
    pick: createPickTarget(gl),
    mask: createOutlineTarget(gl),
    emptyVao,
  };
}

/** Replaces the scene meshes (deleting the old uploads). */
export function replaceMeshes(gl: WebGL2RenderingContext, gpu: Gpu, meshes: ReadonlyMap<string, MeshData>): void {
  const next = createMeshTable(gl, meshes);
  deleteMeshTable(gl, gpu.meshes);
  gpu.meshes = next;
}

/** Deletes everything (for a live context; a lost one's objects are simply dropped). */
export function deleteGpu(gl: WebGL2RenderingContext, gpu: Gpu): void {
  for (const p of [gpu.lit, gpu.ids, gpu.lines, gpu.points, gpu.outline]) deleteProgram(gl, p);
  deleteMeshTable(gl, gpu.meshes);
  deleteMeshTable(gl, gpu.handles);
  gl.deleteVertexArray(gpu.overlay.vao);
  for (const s of [gpu.overlay.stream, gpu.itemStream, gpu.ghostStream, gpu.selectionStream, gpu.handleStream]) gl.deleteBuffer(s.buffer);
  deletePickTarget(gl, gpu.pick);
  deleteOutlineTarget(gl, gpu.mask);
  gl.deleteVertexArray(gpu.emptyVao);
}
