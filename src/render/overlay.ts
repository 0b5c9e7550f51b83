// Overlay lines and dots: the grid, world-space polylines (motion paths) and
// round dots (frame dots, keyframe markers), re-packed per pane into one
// stream buffer and drawn with the line and point programs.
// Invariants: a line vertex is LINE_FLOATS floats: xyz, rgba, size (CSS px).
// Lines are packed as segment pairs (GL LINES) clipped on the CPU to clip-space
// w >= W_MIN, because SwiftShader drops whole segments that cross behind the
// camera; the GPU still clips at the near plane. Each grid / polyline / dot set
// is one range; depth-tested ranges draw first, then `onTop` ones with the
// depth test off; blending on and depth writes off throughout.
// Cost: O(points) packing per pane, one upload, one draw call per range.
import type { Dots, Polyline } from './frame';
import { createStreamBuffer, uploadStream, type StreamBuffer } from './buffer';
import { loc, type Program } from './program';

/** Floats per line vertex: xyz, rgba, size. */
export const LINE_FLOATS = 8;
/** Segments are clipped to clip-space w >= W_MIN (just in front of the eye). */
export const W_MIN = 1e-3;
/** Ints per range: first vertex, vertex count, dots?, on top?, faded? */
const RANGE_INTS = 5;
const NO_FADE = new Float32Array([1e30, 2e30]);

/** CPU side of the overlay: packed vertices and draw ranges, reused across frames. */
export class OverlayData {
  data = new Float32Array(4096 * LINE_FLOATS);
  /** Floats used in `data`. */
  length = 0;
  ranges = new Int32Array(64 * RANGE_INTS);
  rangeCount = 0;
  private readonly vp = new Float64Array(16);
  private readonly color = new Float32Array(4);

  /**
   * Packs a pane's grid (line pairs in this layout, or null), polylines and dots,
   * clipping lines against the pane's proj·view `viewProj`.
   */
  pack(viewProj: ArrayLike<number>, grid: Float32Array | null, lines: readonly Polyline[] | undefined, dots: readonly Dots[] | undefined): void {
    for (let i = 0; i < 16; i++) this.vp[i] = viewProj[i];
    this.length = 0;
    this.rangeCount = 0;
    if (grid) this.addGrid(grid);
    for (let i = 0; lines && i < lines.length; i++) this.addPolyline(lines[i]);
    for (let i = 0; dots && i < dots.length; i++) this.addDots(dots[i]);
  }

  /** Range r's fields. */
  first(r: number): number { return this.ranges[RANGE_INTS * r]; }
  count(r: number): number { return this.ranges[RANGE_INTS * r + 1]; }
  isDots(r: number): boolean { return this.ranges[RANGE_INTS * r + 2] === 1; }
  onTop(r: number): boolean { return this.ranges[RANGE_INTS * r + 3] === 1; }
  faded(r: number): boolean { return this.ranges[RANGE_INTS * r + 4] === 1; }

  private addGrid(grid: Float32Array): void {
    const start = this.begin(grid.length);
    for (let v = 0; v + 2 * LINE_FLOATS <= grid.length; v += 2 * LINE_FLOATS) {
      for (let k = 0; k < 4; k++) this.color[k] = grid[v + 3 + k];
      this.segment(grid[v], grid[v + 1], grid[v + 2], grid[v + 8], grid[v + 9], grid[v + 10], this.color, 1);
    }
    this.end(start, false, false, true);
  }

  private addPolyline(l: Polyline): void {
    const n = pointCount(l.points, l.count);
    if (n < 2) return;
    const start = this.begin(2 * (n - 1) * LINE_FLOATS);
    const p = l.points, c = this.color;
    c[0] = l.color[0]; c[1] = l.color[1]; c[2] = l.color[2]; c[3] = l.alpha ?? 1;
    for (let i = 0; i + 1 < n; i++) this.segment(p[3 * i], p[3 * i + 1], p[3 * i + 2], p[3 * i + 3], p[3 * i + 4], p[3 * i + 5], c, 1);
    this.end(start, false, l.onTop === true, false);
  }

  private addDots(d: Dots): void {
    const n = pointCount(d.points, d.count);
    if (n < 1) return;
    const start = this.begin(n * LINE_FLOATS);
    const p = d.points, c = this.color;
    c[0] = d.color[0]; c[1] = d.color[1]; c[2] = d.color[2]; c[3] = d.alpha ?? 1;
    for (let i = 0; i < n; i++) this.vertex(p[3 * i], p[3 * i + 1], p[3 * i + 2], c, d.size);
    this.end(start, true, d.onTop === true, false);
  }

  /** Clip-space w of a world point. */
  private w(x: number, y: number, z: number): number {
    const m = this.vp;
    return m[3] * x + m[7] * y + m[11] * z + m[15];
  }

  /** Appends segment a-b, clipped to w >= W_MIN (dropped when wholly behind). */
  private segment(ax: number, ay: number, az: number, bx: number, by: number, bz: number, c: Float32Array, size: number): void {
    const wa = this.w(ax, ay, az), wb = this.w(bx, by, bz);
    if (wa < W_MIN && wb < W_MIN) return;
    if (wa < W_MIN || wb < W_MIN) {
      const t = (W_MIN - wa) / (wb - wa);
      const cx = ax + t * (bx - ax), cy = ay + t * (by - ay), cz = az + t * (bz - az);
      if (wa < W_MIN) { ax = cx; ay = cy; az = cz; } else { bx = cx; by = cy; bz = cz; }
    }
    this.vertex(ax, ay, az, c, size);
    this.vertex(bx, by, bz, c, size);
  }

  private vertex(x: number, y: number, z: number, c: Float32Array, size: number): void {
    const d = this.data, o = this.length;
    d[o] = x; d[o + 1] = y; d[o + 2] = z;
    d[o + 3] = c[0]; d[o + 4] = c[1]; d[o + 5] = c[2]; d[o + 6] = c[3];
    d[o + 7] = size;
    this.length += LINE_FLOATS;
  }

  /** Makes room for `floats` more floats and one more range; returns the range's first float. */
  private begin(floats: number): number {
    if (this.length + floats > this.data.length) {
      const data = new Float32Array(Math.max(this.length + floats, this.data.length * 2));
      data.set(this.data.subarray(0, this.length));
      this.data = data;
    }
    if (RANGE_INTS * (this.rangeCount + 1) > this.ranges.length) {
      const r = new Int32Array(this.ranges.length * 2);
      r.set(this.ranges);
      this.ranges = r;
    }
    return this.length;
  }

  private end(start: number, dots: boolean, onTop: boolean, faded: boolean): void {
    const count = (this.length - start) / LINE_FLOATS;
    if (count === 0) return;
    const r = RANGE_INTS * this.rangeCount++;
    this.ranges[r] = start / LINE_FLOATS;
    this.ranges[r + 1] = count;
    this.ranges[r + 2] = dots ? 1 : 0;
    this.ranges[r + 3] = onTop ? 1 : 0;
    this.ranges[r + 4] = faded ? 1 : 0;
  }
}

function pointCount(points: ArrayLike<number>, count: number | undefined): number {
  const n = Math.floor(points.length / 3);
  return count === undefined ? n : Math.max(0, Math.min(count, n));
}

/** GPU side of the overlay. */
export interface OverlayGpu {
  readonly stream: StreamBuffer;
  readonly vao: WebGLVertexArrayObject;
}

/** Creates the overlay's stream buffer and its VAO (locations 0 xyz, 1 rgba, 2 size). */
export function createOverlay(gl: WebGL2RenderingContext): OverlayGpu {
  const stream = createStreamBuffer(gl);
  const vao = gl.createVertexArray();
  if (!vao) throw new Error('WebGL: could not create a vertex array (context lost?)');
  gl.bindVertexArray(vao);
  gl.bindBuffer(gl.ARRAY_BUFFER, stream.buffer);
  const stride = LINE_FLOATS * 4;
  gl.enableVertexAttribArray(0);
  gl.vertexAttribPointer(0, 3, gl.FLOAT, false, stride, 0);
  gl.enableVertexAttribArray(1);
  gl.vertexAttribPointer(1, 4, gl.FLOAT, false, stride, 12);
  gl.enableVertexAttribArray(2);
  gl.vertexAttribPointer(2, 1, gl.FLOAT, false, stride, 28);
  gl.bindVertexArray(null);
  return { stream, vao };
}

/** Sets a line or point program's per-pane uniforms. */
export function setLineUniforms(gl: WebGL2RenderingContext, p: Program, viewProj: Float32Array, eye: Float32Array, pixelRatio: number): void {
  gl.uniformMatrix4fv(loc(p, 'uViewProj'), false, viewProj);
  gl.uniform3fv(loc(p, 'uEye'), eye);
  gl.uniform1f(loc(p, 'uPixelRatio'), pixelRatio);
  gl.uniform2fv(loc(p, 'uFade'), NO_FADE);
}

/**
 * Draws packed overlay ranges: depth-tested ones, then on-top ones. The caller
 * has set both programs' uniforms, enabled blending and turned depth writes off;
 * `fade` is used for the grid's range. Returns the number of draw calls.
 */
export function drawOverlay(gl: WebGL2RenderingContext, o: OverlayGpu, data: OverlayData, lines: Program, points: Program, fade: Float32Array): number {
  if (data.rangeCount === 0) return 0;
  uploadStream(gl, o.stream, data.data, data.length);
  gl.bindVertexArray(o.vao);
  let calls = 0;
  for (let pass = 0; pass < 2; pass++) {
    if (pass === 1) gl.disable(gl.DEPTH_TEST);
    for (let r = 0; r < data.rangeCount; r++) {
      if (data.onTop(r) !== (pass === 1)) continue;
      const dots = data.isDots(r);
      gl.useProgram(dots ? points.program : lines.program);
      if (!dots) gl.uniform2fv(loc(lines, 'uFade'), data.faded(r) ? fade : NO_FADE);
      gl.drawArrays(dots ? gl.POINTS : gl.LINES, data.first(r), data.count(r));
      calls++;
    }
  }
  gl.enable(gl.DEPTH_TEST);
  gl.bindVertexArray(null);
  return calls;
}
