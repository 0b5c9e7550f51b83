// The per-pane draw sequence: clear, opaque items, grid, ghosts, lines and
// dots, selection outline, manipulator. Also the id pass used for picking.
// Invariants: each pane starts from a known state (depth test LEQUAL and
// back-face culling on, blending off, depth writes on, frontFace CCW, the canvas
// framebuffer bound) and everything is scissored to the pane. The scratch (PaneScratch) is owned by one Renderer and
// reused for every pane and frame. Cost: per pane one upload and one draw call
// per (mesh, handedness) group for items, ghosts, selection and handles, one
// for the grid and one per polyline / dot set; O(items) CPU packing, except
// that a redraw of the same items (same `itemsVersion`) from the same view
// keeps the items' pack and uploads only the changed selection flags.
import { mat4 } from 'gl-matrix';
import type { Pane } from './frame';
import type { Gpu } from './gpu';
import { InstanceBatch } from './instances';
import { createLightUniforms, packLights } from './lights';
import { OverlayData, drawOverlay, setLineUniforms } from './overlay';
import { GRID, gridFade } from './grid';
import { drawBatch, MODE, setShadingUniforms } from './shading';
import { beginMask, compositeOutline, OUTLINE_RADIUS, resizeOutlineTarget } from './outline';
import { beginPick, endPick, pickMatrix } from './picking';
import { packManipulator, warmManipulator } from './manipulator';
import { createViewCull, setViewCull } from './culling';
import { loc } from './program';

/** A pane's viewport and its scissor (clipped to the canvas) in device pixels, GL convention (origin bottom-left). */
export interface DeviceRect {
  x: number;
  y: number;
  width: number;
  height: number;
  scissorX: number;
  scissorY: number;
  scissorWidth: number;
  scissorHeight: number;
}

/** Reusable per-renderer scratch: batches, overlay, lights, matrices. */
export class PaneScratch {
  readonly items = new InstanceBatch();
  readonly ghosts = new InstanceBatch();
  readonly selection = new InstanceBatch();
  readonly handles = new InstanceBatch();
  readonly overlay = new OverlayData();
  readonly lights = createLightUniforms();
  readonly view = new Float64Array(16);
  readonly proj = new Float64Array(16);
  readonly viewProj = new Float64Array(16);
  readonly camera = new Float64Array(16);
  readonly viewProj32 = new Float32Array(16);
  readonly cull = createViewCull();
  readonly eye = new Float32Array(3);
  readonly fade = new Float32Array(2);
  readonly pick = new Float32Array(16);
  readonly identity = new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
  /** Counters for pick passes, kept apart from the frame's. */
  readonly pickCounts = { drawCalls: 0, triangles: 0 };
  /** Draw calls and instances of the last frame (summed over panes). */
  drawCalls = 0;
  triangles = 0;
  instances = 0;
  skipped = 0;
  culled = 0;
}

/** Computes view·proj (double, then Float32), the culling planes and the eye position for a pane `height` device pixels tall. */
function prepareCamera(s: PaneScratch, pane: Pane, height: number): void {
  for (let i = 0; i < 16; i++) {
    s.view[i] = pane.view[i];
    s.proj[i] = pane.proj[i];
  }
  mat4.multiply(s.viewProj, s.proj, s.view);
  setViewCull(s.cull, s.viewProj, s.proj[0], s.proj[5], height);
  for (let i = 0; i < 16; i++) s.viewProj32[i] = s.viewProj[i];
  if (!mat4.invert(s.camera, s.view)) mat4.identity(s.camera);
  s.eye[0] = s.camera[12];
  s.eye[1] = s.camera[13];
  s.eye[2] = s.camera[14];
}

/** Puts the GL state in the painter's entry state (see the header) and clears the pane. */
function clearPane(gl: WebGL2RenderingContext, rect: DeviceRect, pane: Pane): void {
  gl.enable(gl.DEPTH_TEST);
  gl.depthFunc(gl.LEQUAL);
  gl.depthMask(true);
  gl.enable(gl.CULL_FACE);
  gl.cullFace(gl.BACK);
  gl.frontFace(gl.CCW);
  gl.disable(gl.BLEND);
  gl.viewport(rect.x, rect.y, rect.width, rect.height);
  gl.enable(gl.SCISSOR_TEST);
  gl.scissor(rect.scissorX, rect.scissorY, rect.scissorWidth, rect.scissorHeight);
  const bg = pane.background;
  gl.clearColor(bg[0], bg[1], bg[2], 1);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
}

function drawItems(gl: WebGL2RenderingContext, gpu: Gpu, s: PaneScratch, pane: Pane): void {
  gl.useProgram(gpu.lit.program);
  setShadingUniforms(gl, gpu.lit, s.viewProj32, s.eye, packLights(s.lights, pane.lights, s.view));
  gl.uniform1i(loc(gpu.lit, 'uMode'), MODE.opaque);
  s.items.packItems(pane.items, gpu.meshes.catalog, s.cull, pane.itemsVersion, pane.movedItems ?? null);
  s.instances += s.items.count;
  s.skipped += s.items.skipped;
  s.culled += s.items.culled;
  drawBatch(gl, gpu.meshes, s.items, gpu.itemStream, s);
}

function drawTranslucent(gl: WebGL2RenderingContext, gpu: Gpu, s: PaneScratch, pane: Pane, pixelRatio: number): void {
  gl.enable(gl.BLEND);
  gl.blendFuncSeparate(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA, gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
  gl.depthMask(false);
  if (pane.ghosts && pane.ghosts.length > 0) {
    gl.useProgram(gpu.lit.program);
    gl.uniform1i(loc(gpu.lit, 'uMode'), MODE.ghost);
    s.ghosts.pack(pane.ghosts, gpu.meshes.catalog, s.cull, 'all', -1);
    drawBatch(gl, gpu.meshes, s.ghosts, gpu.ghostStream, s);
  }
  s.overlay.pack(s.viewProj, pane.grid ? GRID : null, pane.lines, pane.dots);
  if (s.overlay.rangeCount === 0) return;
  gl.useProgram(gpu.lines.program);
  setLineUniforms(gl, gpu.lines, s.viewProj32, s.eye, pixelRatio);
  gl.useProgram(gpu.points.program);
  setLineUniforms(gl, gpu.points, s.viewProj32, s.eye, pixelRatio);
  s.drawCalls += drawOverlay(gl, gpu.overlay, s.overlay, gpu.lines, gpu.points, gridFade(s.fade, s.eye));
}

/** The outline shader samples the mask at most this many device pixels away (its radius clamp). */
const MAX_OUTLINE_SAMPLE = 3;

/** Narrows the scissor to the NDC rectangle `ndc` inside the pane plus `pad` device pixels; false when it is empty. */
function scissorTo(gl: WebGL2RenderingContext, rect: DeviceRect, ndc: Float64Array, pad: number): boolean {
  const x0 = Math.max(rect.scissorX, Math.floor(rect.x + ((ndc[0] + 1) / 2) * rect.width - pad));
  const y0 = Math.max(rect.scissorY, Math.floor(rect.y + ((ndc[1] + 1) / 2) * rect.height - pad));
  const x1 = Math.min(rect.scissorX + rect.scissorWidth, Math.ceil(rect.x + ((ndc[2] + 1) / 2) * rect.width + pad));
  const y1 = Math.min(rect.scissorY + rect.scissorHeight, Math.ceil(rect.y + ((ndc[3] + 1) / 2) * rect.height + pad));
  if (!(x1 > x0 && y1 > y0)) return false;
  gl.scissor(x0, y0, x1 - x0, y1 - y0);
  return true;
}

function drawOutline(gl: WebGL2RenderingContext, gpu: Gpu, s: PaneScratch, pane: Pane, rect: DeviceRect, pixelRatio: number, canvas: HTMLCanvasElement): void {
  if (s.selection.pack(pane.items, gpu.meshes.catalog, s.cull, 'selected') === 0) return;
  // Only the selection's screen rectangle is masked and composited (a full-pane pass is costly in software).
  // The mask is cleared a little wider than the composite, since the composite samples up to
  // MAX_OUTLINE_SAMPLE pixels around each pixel: stale mask there would leave streaks of old outlines.
  const pad = 4 * OUTLINE_RADIUS * pixelRatio;
  if (!scissorTo(gl, rect, s.selection.screen, pad + MAX_OUTLINE_SAMPLE + 1)) return;
  resizeOutlineTarget(gl, gpu.mask, canvas.width, canvas.height);
  gl.disable(gl.BLEND);
  beginMask(gl, gpu.mask);
  gl.useProgram(gpu.ids.program);
  gl.uniformMatrix4fv(loc(gpu.ids, 'uViewProj'), false, s.viewProj32);
  gl.uniformMatrix4fv(loc(gpu.ids, 'uPick'), false, s.identity);
  drawBatch(gl, gpu.meshes, s.selection, gpu.selectionStream, s);
  gl.enable(gl.BLEND);
  gl.bindVertexArray(gpu.emptyVao);
  scissorTo(gl, rect, s.selection.screen, pad);
  compositeOutline(gl, gpu.mask, gpu.outline, pixelRatio);
  gl.bindVertexArray(null);
  gl.scissor(rect.scissorX, rect.scissorY, rect.scissorWidth, rect.scissorHeight);
  s.drawCalls++;
}

function drawManipulator(gl: WebGL2RenderingContext, gpu: Gpu, s: PaneScratch, pane: Pane): void {
  const m = pane.manipulator;
  if (!m) return;
  if (packManipulator(s.handles, m, s.view, s.proj, pane.viewport.height, gpu.handles.catalog) === 0) return;
  gl.depthMask(true);
  gl.disable(gl.BLEND);
  gl.clear(gl.DEPTH_BUFFER_BIT);
  gl.useProgram(gpu.lit.program);
  gl.uniform1i(loc(gpu.lit, 'uMode'), MODE.handle);
  drawBatch(gl, gpu.handles, s.handles, gpu.handleStream, s);
}

/**
 * Draws one pane into the bound framebuffer. The selection outline composites
 * into the canvas framebuffer, so `outline` must be false when drawing offscreen.
 */
export function paintPane(gl: WebGL2RenderingContext, gpu: Gpu, s: PaneScratch, pane: Pane, rect: DeviceRect, pixelRatio: number, canvas: HTMLCanvasElement, outline = true): void {
  clearPane(gl, rect, pane);
  prepareCamera(s, pane, rect.height);
  drawItems(gl, gpu, s, pane);
  drawTranslucent(gl, gpu, s, pane, pixelRatio);
  gl.depthMask(true);
  if (outline) drawOutline(gl, gpu, s, pane, rect, pixelRatio, canvas);
  drawManipulator(gl, gpu, s, pane);
  gl.disable(gl.BLEND);
  gl.depthMask(true);
}

/**
 * Draws a pane's item ids into the 1 x 1 pick target around the pointer at
 * (px, py) CSS pixels inside the pane (drawn `height` device pixels tall, which
 * picks the same levels of detail as the picture), and returns the item index or -1.
 */
export function pickPane(gl: WebGL2RenderingContext, gpu: Gpu, s: PaneScratch, pane: Pane, px: number, py: number, height: number): number {
  prepareCamera(s, pane, height);
  if (s.items.packItems(pane.items, gpu.meshes.catalog, s.cull, pane.itemsVersion, pane.movedItems ?? null) === 0) return -1;
  beginPick(gl, gpu.pick);
  gl.useProgram(gpu.ids.program);
  gl.uniformMatrix4fv(loc(gpu.ids, 'uViewProj'), false, s.viewProj32);
  gl.uniformMatrix4fv(loc(gpu.ids, 'uPick'), false, pickMatrix(s.pick, px, py, pane.viewport.width, pane.viewport.height));
  drawBatch(gl, gpu.meshes, s.items, gpu.itemStream, s.pickCounts);
  return endPick(gl);
}

/**
 * What a first selection would otherwise do cold, done ahead: the manipulator's
 * packing run on stand-ins and the outline mask given the canvas's drawing-buffer
 * size. Draws nothing; leaves no binding changed.
 */
export function warmPane(gl: WebGL2RenderingContext, gpu: Gpu, s: PaneScratch, canvas: HTMLCanvasElement): void {
  warmManipulator(s.handles, gpu.handles.catalog);
  resizeOutlineTarget(gl, gpu.mask, canvas.width, canvas.height);
}

