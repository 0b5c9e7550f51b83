// Selection outline: the selected items' silhouettes go into a mask texture
// (the id program, no depth test, so the whole silhouette counts even behind
// other objects), then a full-screen pass paints an outline of OUTLINE_RADIUS
// device pixels around the mask over the pane.
// Invariants: the mask texture matches the canvas size (resized lazily); only
// the pane's scissor rectangle is cleared and composited. Cost: one vertex and
// fragment pass over the selected items, plus one full-pane fragment pass of
// 16 texel fetches, only for panes with a selection.
import { loc, type Program } from './program';

/** Outline width in CSS pixels (scaled by the pixel ratio, at most 3 device px). */
export const OUTLINE_RADIUS = 2;
const OUTLINE_COLOR = new Float32Array([1.0, 0.62, 0.12, 1.0]);

/** The mask framebuffer and texture. */
export interface OutlineTarget {
  readonly framebuffer: WebGLFramebuffer;
  readonly texture: WebGLTexture;
  width: number;
  height: number;
}

/** Creates an (initially 1 x 1) mask target. */
export function createOutlineTarget(gl: WebGL2RenderingContext): OutlineTarget {
  const framebuffer = gl.createFramebuffer();
  const texture = gl.createTexture();
  if (!framebuffer || !texture) throw new Error('WebGL: could not create the outline target (context lost?)');
  const t = { framebuffer, texture, width: 0, height: 0 };
  resizeOutlineTarget(gl, t, 1, 1);
  return t;
}

/** Gives the mask the canvas's size (no-op when it already has it). */
export function resizeOutlineTarget(gl: WebGL2RenderingContext, t: OutlineTarget, width: number, height: number): void {
  if (t.width === width && t.height === height) return;
  t.width = width;
  t.height = height;
  gl.bindTexture(gl.TEXTURE_2D, t.texture);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, width, height, 0, gl.RGBA, gl.UNSIGNED_BYTE, null);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
  gl.bindFramebuffer(gl.FRAMEBUFFER, t.framebuffer);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, t.texture, 0);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.bindTexture(gl.TEXTURE_2D, null);
}

/** Binds the mask and clears it inside the current scissor; depth testing off for the silhouettes. */
export function beginMask(gl: WebGL2RenderingContext, t: OutlineTarget): void {
  gl.bindFramebuffer(gl.FRAMEBUFFER, t.framebuffer);
  gl.clearColor(0, 0, 0, 0);
  gl.clear(gl.COLOR_BUFFER_BIT);
  gl.disable(gl.DEPTH_TEST);
}

/** Rebinds the canvas and paints the outline over the current viewport (blending on). */
export function compositeOutline(gl: WebGL2RenderingContext, t: OutlineTarget, p: Program, pixelRatio: number): void {
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.useProgram(p.program);
  gl.activeTexture(gl.TEXTURE0);
  gl.bindTexture(gl.TEXTURE_2D, t.texture);
  gl.uniform1i(loc(p, 'uMask'), 0);
  gl.uniform4fv(loc(p, 'uColor'), OUTLINE_COLOR);
  gl.uniform1i(loc(p, 'uRadius'), Math.max(1, Math.min(3, Math.round(OUTLINE_RADIUS * pixelRatio))));
  gl.drawArrays(gl.TRIANGLES, 0, 3);
  gl.bindTexture(gl.TEXTURE_2D, null);
  gl.enable(gl.DEPTH_TEST);
}

/** Deletes the mask target. */
export function deleteOutlineTarget(gl: WebGL2RenderingContext, t: OutlineTarget): void {
  gl.deleteFramebuffer(t.framebuffer);
  gl.deleteTexture(t.texture);
}
