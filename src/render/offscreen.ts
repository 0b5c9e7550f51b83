// An offscreen render target of any size for exports (video frames, PNGs):
// a multisampled colour + depth framebuffer the painter draws into, resolved
// into a single-sampled one that is read back as RGBA bytes, top row first.
// Invariants: samples = min(4, MAX_SAMPLES), as the canvas's own antialiasing
// gets in SwiftShader, so an export looks like the viewport; the canvas
// framebuffer is bound again when a call returns; GL objects are created
// lazily, resized only when the size changes, and dropped with the Gpu on
// context loss (the owner calls `forget`).
// `draw` paints a frame's panes into it and reads them back (the renderer's
// renderOffscreen: it loads with this module, out of the first load).
// Cost: per read one blit and one readPixels of width x height x 4 bytes, plus
// an O(width x height) row flip in JS; storage about (4 + 4) x samples + 4
// bytes per pixel while the target lives.
import type { FrameDesc } from './frame';
import type { Gpu } from './gpu';
import { paintPane, type DeviceRect, type PaneScratch } from './painter';

/** The GL objects behind an offscreen target. */
interface Buffers {
  readonly msaa: WebGLFramebuffer;
  readonly resolve: WebGLFramebuffer;
  readonly color: WebGLRenderbuffer;
  readonly depth: WebGLRenderbuffer;
  readonly resolved: WebGLRenderbuffer;
}

/** A resizable offscreen framebuffer pair (multisampled, resolved). */
export class OffscreenTarget {
  width = 0;
  height = 0;
  private buffers: Buffers | null = null;
  private row = new Uint8Array(0);
  private readonly rect: DeviceRect = { x: 0, y: 0, width: 0, height: 0, scissorX: 0, scissorY: 0, scissorWidth: 0, scissorHeight: 0 };

  /**
   * Draws `frame` into this target at `width` x `height` and returns its
   * pixels in `out` (RGBA, top row first). Pane viewports are in the target's
   * pixels (pixel ratio 1); no selection outline (it composites into the canvas).
   */
  draw(gl: WebGL2RenderingContext, gpu: Gpu, s: PaneScratch, frame: FrameDesc, width: number, height: number, out: Uint8Array): Uint8Array {
    const r = this.rect;
    this.bind(gl, width, height);
    gl.disable(gl.SCISSOR_TEST);
    const bg = frame.panes.length > 0 ? frame.panes[0].background : null;
    gl.clearColor(bg ? bg[0] : 0, bg ? bg[1] : 0, bg ? bg[2] : 0, 1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    s.drawCalls = s.triangles = s.instances = s.skipped = s.culled = 0;
    for (const pane of frame.panes) {
      const v = pane.viewport;
      r.x = r.scissorX = Math.round(v.x);
      r.width = r.scissorWidth = Math.round(v.width);
      r.height = r.scissorHeight = Math.round(v.height);
      r.y = r.scissorY = height - Math.round(v.y) - r.height;
      if (r.width > 0 && r.height > 0) paintPane(gl, gpu, s, pane, r, 1, gl.canvas as HTMLCanvasElement, false);
    }
    return this.read(gl, out);
  }

  /** Binds the multisampled framebuffer at `width` x `height` (creating or resizing it) for drawing. */
  bind(gl: WebGL2RenderingContext, width: number, height: number): void {
    if (!this.buffers) this.buffers = create(gl);
    const b = this.buffers;
    if (width !== this.width || height !== this.height) {
      const samples = Math.min(4, gl.getParameter(gl.MAX_SAMPLES) as number);
      storage(gl, b.color, samples, gl.RGBA8, width, height);
      storage(gl, b.depth, samples, gl.DEPTH_COMPONENT24, width, height);
      storage(gl, b.resolved, 0, gl.RGBA8, width, height);
      gl.bindFramebuffer(gl.FRAMEBUFFER, b.msaa);
      gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, b.color);
      gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, b.depth);
      check(gl, 'multisampled');
      gl.bindFramebuffer(gl.FRAMEBUFFER, b.resolve);
      gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, b.resolved);
      check(gl, 'resolve');
      this.width = width;
      this.height = height;
    }
    gl.bindFramebuffer(gl.FRAMEBUFFER, b.msaa);
  }

  /**
   * Resolves what was drawn since `bind` and reads it into `out` (RGBA,
   * top row first, width x height x 4 bytes), then binds the canvas again.
   */
  read(gl: WebGL2RenderingContext, out: Uint8Array): Uint8Array {
    const b = this.buffers;
    const w = this.width, h = this.height;
    if (!b) throw new Error('OffscreenTarget.read before bind');
    if (out.length < w * h * 4) throw new RangeError(`pixel buffer holds ${out.length} bytes, ${w * h * 4} needed`);
    gl.disable(gl.SCISSOR_TEST);
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, b.msaa);
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, b.resolve);
    gl.blitFramebuffer(0, 0, w, h, 0, 0, w, h, gl.COLOR_BUFFER_BIT, gl.NEAREST);
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, b.resolve);
    gl.pixelStorei(gl.PACK_ALIGNMENT, 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, out);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    this.flip(out, w * 4, h);
    return out;
  }

  /** Deletes the GL objects (the next bind recreates them). */
  dispose(gl: WebGL2RenderingContext): void {
    const b = this.buffers;
    if (b && !gl.isContextLost()) {
      gl.deleteFramebuffer(b.msaa);
      gl.deleteFramebuffer(b.resolve);
      for (const r of [b.color, b.depth, b.resolved]) gl.deleteRenderbuffer(r);
    }
    this.forget();
  }

  /** Drops the handles without deleting them (after a context loss). */
  forget(): void {
    this.buffers = null;
    this.width = this.height = 0;
  }

  /** GL rows run bottom-up; images run top-down. Swaps rows in place. */
  private flip(pixels: Uint8Array, stride: number, rows: number): void {
    if (this.row.length !== stride) this.row = new Uint8Array(stride);
    const tmp = this.row;
    for (let top = 0, bottom = rows - 1; top < bottom; top++, bottom--) {
      const a = top * stride, b = bottom * stride;
      tmp.set(pixels.subarray(a, a + stride));
      pixels.copyWithin(a, b, b + stride);
      pixels.set(tmp, b);
    }
  }
}

function create(gl: WebGL2RenderingContext): Buffers {
  const msaa = gl.createFramebuffer(), resolve = gl.createFramebuffer();
  const color = gl.createRenderbuffer(), depth = gl.createRenderbuffer(), resolved = gl.createRenderbuffer();
  if (!msaa || !resolve || !color || !depth || !resolved) throw new Error('WebGL: could not create the export target (context lost?)');
  return { msaa, resolve, color, depth, resolved };
}

function storage(gl: WebGL2RenderingContext, r: WebGLRenderbuffer, samples: number, format: number, width: number, height: number): void {
  gl.bindRenderbuffer(gl.RENDERBUFFER, r);
  if (samples > 0) gl.renderbufferStorageMultisample(gl.RENDERBUFFER, samples, format, width, height);
  else gl.renderbufferStorage(gl.RENDERBUFFER, format, width, height);
  gl.bindRenderbuffer(gl.RENDERBUFFER, null);
}

function check(gl: WebGL2RenderingContext, what: string): void {
  const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
  if (status !== gl.FRAMEBUFFER_COMPLETE) {
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    throw new Error(`WebGL: the ${what} export framebuffer is incomplete (status 0x${status.toString(16)}; size too large?)`);
  }
}
