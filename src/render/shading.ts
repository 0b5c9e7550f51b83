// Instanced mesh drawing: uploads a packed InstanceBatch and issues one
// drawElementsInstanced per group, with the group's front-face winding (CW for
// mirrored instances, so their outward faces survive back-face culling). Also
// sets the lit program's per-pane uniforms (camera, lights, ambient).
// Invariants: the caller has bound the program and set uViewProj; culling is
// on; frontFace is left CCW afterwards. Cost: one upload plus one draw call and
// ten attribute-pointer calls per group; no allocation.
import type { InstanceBatch } from './instances';
import type { LightUniforms } from './lights';
import type { MeshTable } from './geometry';
import { bindInstances } from './geometry';
import { uploadStream, type StreamBuffer } from './buffer';
import { INSTANCE_FLOATS, SLOT } from './instances';
import { loc, type Program } from './program';

/** Shading modes of the mesh fragment shader. */
export const MODE = { opaque: 0, ghost: 1, handle: 2 } as const;

/** Hemisphere ambient and the selection tint. */
const SKY = new Float32Array([0.24, 0.25, 0.28]);
const GROUND = new Float32Array([0.1, 0.09, 0.09]);
const SELECT = new Float32Array([1.0, 0.62, 0.12]);

/** Sets the lit program's per-pane uniforms. */
export function setShadingUniforms(gl: WebGL2RenderingContext, p: Program, viewProj: Float32Array, eye: Float32Array, lights: LightUniforms): void {
  gl.uniformMatrix4fv(loc(p, 'uViewProj'), false, viewProj);
  gl.uniform3fv(loc(p, 'uEye'), eye);
  gl.uniform1i(loc(p, 'uLightCount'), lights.count);
  gl.uniform4fv(loc(p, 'uLightPosition'), lights.position);
  gl.uniform3fv(loc(p, 'uLightColor'), lights.color);
  gl.uniform3fv(loc(p, 'uSky'), SKY);
  gl.uniform3fv(loc(p, 'uGround'), GROUND);
  gl.uniform3fv(loc(p, 'uSelectColor'), SELECT);
}

/** Counters a draw adds to. */
export interface DrawCounts {
  drawCalls: number;
  triangles: number;
}

/** Uploads `batch` into `stream` and draws every group with meshes from `table`, adding to `counts`. */
export function drawBatch(gl: WebGL2RenderingContext, table: MeshTable, batch: InstanceBatch, stream: StreamBuffer, counts: DrawCounts): void {
  if (batch.count === 0) return;
  uploadBatch(gl, stream, batch);
  for (let g = 0; g < batch.groupCount; g++) {
    const mesh = table.meshes[batch.groupMesh[g]];
    gl.bindVertexArray(mesh.vao);
    bindInstances(gl, stream.buffer, batch.groupStart[g]);
    gl.frontFace(batch.groupMirrored[g] ? gl.CW : gl.CCW);
    gl.drawElementsInstanced(gl.TRIANGLES, mesh.indexCount, gl.UNSIGNED_INT, 0, batch.groupLength[g]);
    counts.triangles += (mesh.indexCount / 3) * batch.groupLength[g];
  }
  counts.drawCalls += batch.groupCount;
  gl.frontFace(gl.CCW);
  gl.bindVertexArray(null);
}

/**
 * Uploads a batch to `stream`: whole, unless the stream holds the batch's
 * pack as it is (`sent`) but for the selection flags packItems listed as
 * dirty and the instances it rewrote; then those alone (one float, or one
 * instance, each), or all of it when more than 8.
 * A stream is filled by one batch only (painter.ts), so `sent` tells.
 */
export function uploadBatch(gl: WebGL2RenderingContext, stream: StreamBuffer, batch: InstanceBatch): void {
  const d = batch.dirty, r = batch.rewritten;
  if (batch.sent !== stream || d.length + r.length > 8) {
    uploadStream(gl, stream, batch.data, batch.count * INSTANCE_FLOATS);
    batch.sent = stream;
  } else {
    gl.bindBuffer(gl.ARRAY_BUFFER, stream.buffer);
    for (const slot of d) {
      const at = slot * INSTANCE_FLOATS + SLOT.selected;
      gl.bufferSubData(gl.ARRAY_BUFFER, 4 * at, batch.data, at, 1);
    }
    for (const slot of r) gl.bufferSubData(gl.ARRAY_BUFFER, 4 * slot * INSTANCE_FLOATS, batch.data, slot * INSTANCE_FLOATS, INSTANCE_FLOATS);
  }
  d.length = r.length = 0;
}
