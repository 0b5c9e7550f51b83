// The renderer: owns the canvas's WebGL2 context and draws FrameDescs (one or
// more panes) on request. The app's frame loop decides when to draw; the
// renderer only reports when it must (`needsRedraw`: resized or restored).
// Invariants: the context is created with antialias and preserveDrawingBuffer
// (tests read pixels back) and an opaque drawing buffer; the canvas's drawing
// buffer is sized from clientWidth x devicePixelRatio, measured by resize()
// (the app calls it at the start of a frame, before any DOM write); GL
// resources live in one Gpu object that is dropped on webglcontextlost and
// rebuilt from the retained mesh maps on webglcontextrestored; nothing is hung
// on the GL context. Cost per frame: see painter.ts; render() allocates nothing.
import type { FrameDesc, Pane } from './frame';
import type { MeshData } from './mesh';
import { createGpu, deleteGpu, prepareGpu, replaceMeshes, type Gpu } from './gpu';
import { handleMeshes } from './manipulator';
import { builtinMeshes } from './primitives';
import { paintPane, PaneScratch, pickPane, warmPane, type DeviceRect } from './painter';
import type { OffscreenTarget } from './offscreen';
import { forgetPrepared } from './program';

/** What the last `render` did. */
export interface RenderStats {
  panes: number;
  drawCalls: number;
  /** Triangles submitted (all passes). */
  triangles: number;
  /** Opaque instances drawn. */
  instances: number;
  /** Items skipped because their mesh name is unknown. */
  skipped: number;
  /** Items outside their pane's view, not drawn. */
  culled: number;
  /** CPU time spent in render() (submission, not GPU completion), ms. */
  cpuMs: number;
}

/** Where a pick landed: the pane index and the item index in that pane's `items` (-1 for none). */
export interface PickResult {
  pane: number;
  item: number;
}

/** Constructor options. */
export interface RendererOptions {
  /** Called after a lost context has been restored and rebuilt (redraw then). */
  onContextRestored?: () => void;
  /** Multisampling; default true. In SwiftShader it costs about 40% of the frame time of a large scene. */
  antialias?: boolean;
}

/**
 * The canvas's WebGL2 context with the renderer's attributes (null: no
 * WebGL2). A later call on the same canvas returns the same context, so the
 * page can create it ahead of the Renderer, in a task of its own (main.ts:
 * the first context of a page waits for the GPU process). With `prepare`,
 * the renderer's shader programs start compiling too (no waiting: the GPU
 * process compiles them while the page goes on; the Renderer takes them).
 */
export function openContext(canvas: HTMLCanvasElement, antialias = true, prepare = false): WebGL2RenderingContext | null {
  const gl = canvas.getContext('webgl2', { antialias, preserveDrawingBuffer: true, alpha: false, depth: true, stencil: false });
  if (gl && prepare && !gl.isContextLost()) prepareGpu(gl);
  return gl;
}

/** Draws frames into one canvas with WebGL2. */
export class Renderer {
  readonly canvas: HTMLCanvasElement;
  readonly gl: WebGL2RenderingContext;
  /** Called after the context is restored; the next frame must be drawn. */
  onContextRestored: (() => void) | null;
  readonly stats: RenderStats = { panes: 0, drawCalls: 0, triangles: 0, instances: 0, skipped: 0, culled: 0, cpuMs: 0 };
  private gpu: Gpu | null = null;
  private meshes: ReadonlyMap<string, MeshData> = builtinMeshes();
  private readonly handles = handleMeshes();
  private readonly scratch = new PaneScratch();
  private readonly rect: DeviceRect = { x: 0, y: 0, width: 0, height: 0, scissorX: 0, scissorY: 0, scissorWidth: 0, scissorHeight: 0 };
  private dirty = true;
  /** The canvas's CSS size as last measured by resize() (-1: never measured). */
  private cssWidth = -1;
  private cssHeight = -1;
  /** The export target, loaded on first use (loadOffscreen): only exports need it. */
  private offscreen: OffscreenTarget | null = null;
  private readonly lost = (e: Event) => {
    e.preventDefault();
    this.gpu = null;
    this.offscreen?.forget();
  };
  private readonly restored = () => {
    forgetPrepared(this.gl); // programs started before the loss died with it
    this.gpu = createGpu(this.gl, this.meshes, this.handles);
    this.dirty = true;
    this.onContextRestored?.();
  };

  /**
   * Creates a WebGL2 context on `canvas` (or takes the one openContext made
   * there, same attributes); throws if WebGL2 is unavailable. Starts with the
   * built-in meshes.
   */
  constructor(canvas: HTMLCanvasElement, options: RendererOptions = {}) {
    const gl = openContext(canvas, options.antialias ?? true);
    if (!gl) throw new Error('WebGL2 is not available in this browser');
    this.canvas = canvas;
    this.gl = gl;
    this.onContextRestored = options.onContextRestored ?? null;
    canvas.addEventListener('webglcontextlost', this.lost);
    canvas.addEventListener('webglcontextrestored', this.restored);
    if (!gl.isContextLost()) this.gpu = createGpu(gl, this.meshes, this.handles);
  }

  /** True while the context is lost (render and pick then do nothing). */
  get contextLost(): boolean {
    return this.gpu === null;
  }

  /**
   * Replaces the meshes items and ghosts may name (one VAO each). The map is
   * retained for rebuilding after a context loss; merge `builtinMeshes()` in
   * yourself to keep the built-ins.
   */
  setMeshes(meshes: ReadonlyMap<string, MeshData>): void {
    this.meshes = meshes;
    if (this.gpu) replaceMeshes(this.gl, this.gpu, meshes);
    this.dirty = true;
  }

  /**
   * Measures the canvas (clientWidth, clientHeight: a layout read, so call it
   * before the frame writes to the DOM) and sizes the drawing buffer to that x
   * devicePixelRatio (at least 1 x 1). Returns true when the size changed.
   */
  resize(): boolean {
    const ratio = globalThis.devicePixelRatio || 1;
    this.cssWidth = this.canvas.clientWidth;
    this.cssHeight = this.canvas.clientHeight;
    const width = Math.max(1, Math.round(this.cssWidth * ratio));
    const height = Math.max(1, Math.round(this.cssHeight * ratio));
    if (width === this.canvas.width && height === this.canvas.height) return false;
    this.canvas.width = width;
    this.canvas.height = height;
    this.dirty = true;
    return true;
  }

  /** The canvas's CSS width as the last resize() / needsRedraw() measured it (-1 before). */
  get measuredWidth(): number {
    return this.cssWidth;
  }

  /** The canvas's CSS height as the last resize() / needsRedraw() measured it (-1 before). */
  get measuredHeight(): number {
    return this.cssHeight;
  }

  /** Whether the next frame must be drawn even if nothing in the scene changed (resize, restore, new meshes); measures the canvas (resize). */
  needsRedraw(): boolean {
    this.resize();
    return this.dirty && this.gpu !== null;
  }

  /**
   * Draws every pane of `frame` at the size the last resize() or needsRedraw()
   * measured (measuring here only the first time), so drawing after the UI
   * wrote to the DOM forces no layout.
   */
  render(frame: FrameDesc): void {
    const start = performance.now();
    if (this.cssWidth < 0) this.resize();
    const gpu = this.gpu;
    if (!gpu) return;
    const s = this.scratch;
    s.drawCalls = s.triangles = s.instances = s.skipped = s.culled = 0;
    const ratio = this.pixelRatio();
    this.clearUncovered(frame);
    for (let i = 0; i < frame.panes.length; i++) {
      const pane = frame.panes[i];
      if (!this.deviceRect(pane, ratio)) continue;
      paintPane(this.gl, gpu, s, pane, this.rect, ratio, this.canvas);
    }
    this.gl.disable(this.gl.SCISSOR_TEST);
    this.dirty = false;
    const st = this.stats;
    st.panes = frame.panes.length;
    st.drawCalls = s.drawCalls;
    st.triangles = s.triangles;
    st.instances = s.instances;
    st.skipped = s.skipped;
    st.culled = s.culled;
    st.cpuMs = performance.now() - start;
  }

  /**
   * Draws `frame` into an offscreen `width` x `height` target (not the canvas)
   * and returns its pixels in `out` (RGBA bytes, top row first; allocated when
   * absent). Pane viewports are in the target's pixels (pixel ratio 1); the
   * selection outline is never drawn offscreen (the manipulator, grid and
   * overlays are drawn if the panes carry them, so export panes leave them out).
   * The canvas keeps its picture. Throws while the context is lost or before
   * loadOffscreen() has resolved.
   */
  renderOffscreen(frame: FrameDesc, width: number, height: number, out?: Uint8Array): Uint8Array {
    if (!this.gpu) throw new Error('WebGL context lost: nothing can be drawn until it is restored');
    if (!this.offscreen) throw new Error('renderOffscreen before loadOffscreen()');
    return this.offscreen.draw(this.gl, this.gpu, this.scratch, frame, width, height, out ?? new Uint8Array(width * height * 4));
  }

  /** Loads the offscreen target's code (once; exports call it before their first frame). */
  async loadOffscreen(): Promise<void> {
    if (this.offscreen) return;
    const { OffscreenTarget } = await import('./offscreen');
    this.offscreen ??= new OffscreenTarget();
  }

  /**
   * The index of the pane under (x, y) CSS pixels relative to the canvas (the
   * last one listed wins where panes overlap), or -1.
   */
  paneAt(frame: FrameDesc, x: number, y: number): number {
    for (let i = frame.panes.length - 1; i >= 0; i--) {
      const v = frame.panes[i].viewport;
      if (x >= v.x && x < v.x + v.width && y >= v.y && y < v.y + v.height) return i;
    }
    return -1;
  }

  /**
   * The item under (x, y) CSS pixels relative to the canvas: renders the ids of
   * the pane there into a 1 x 1 target and reads it back. Call on click, not per frame.
   */
  pick(frame: FrameDesc, x: number, y: number): PickResult {
    const pane = this.paneAt(frame, x, y);
    if (pane < 0 || !this.gpu) return { pane, item: -1 };
    const p: Pane = frame.panes[pane];
    this.resize();
    const height = Math.max(1, Math.round(p.viewport.height * this.pixelRatio()));
    const item = pickPane(this.gl, this.gpu, this.scratch, p, x - p.viewport.x, y - p.viewport.y, height);
    return { pane, item };
  }

  /**
   * Runs ahead, at the caller's idle time, what the first selection's frame
   * would run for the first time (painter.ts warmPane): the manipulator's
   * packing and the outline mask at the drawing buffer's size. Draws nothing
   * and reads no layout; a no-op while the context is lost.
   */
  warm(): void {
    if (this.gpu) warmPane(this.gl, this.gpu, this.scratch, this.canvas);
  }

  /** Releases the GL resources and listeners. The renderer is unusable afterwards. */
  dispose(): void {
    this.canvas.removeEventListener('webglcontextlost', this.lost);
    this.canvas.removeEventListener('webglcontextrestored', this.restored);
    if (this.gpu) deleteGpu(this.gl, this.gpu);
    this.offscreen?.dispose(this.gl);
    this.gpu = null;
  }

  /**
   * Clears the whole canvas (to the first pane's background, or black) unless a
   * single pane covers it, so no stale pixels survive between or around panes.
   */
  private clearUncovered(frame: FrameDesc): void {
    const panes = frame.panes;
    if (panes.length === 1) {
      const v = panes[0].viewport;
      if (v.x <= 0 && v.y <= 0 && v.x + v.width >= this.cssWidth && v.y + v.height >= this.cssHeight) return;
    }
    const gl = this.gl;
    const bg = panes.length > 0 ? panes[0].background : null;
    gl.disable(gl.SCISSOR_TEST);
    gl.clearColor(bg ? bg[0] : 0, bg ? bg[1] : 0, bg ? bg[2] : 0, 1);
    gl.clear(gl.COLOR_BUFFER_BIT);
  }

  /** Device pixels per CSS pixel, from the actual drawing-buffer size. */
  private pixelRatio(): number {
    const w = this.cssWidth;
    return w > 0 ? this.canvas.width / w : globalThis.devicePixelRatio || 1;
  }

  /**
   * Converts a pane's CSS rectangle to GL device pixels (bottom-left origin):
   * the viewport as given, the scissor clipped to the canvas. False when nothing shows.
   */
  private deviceRect(pane: Pane, ratio: number): boolean {
    const v = pane.viewport, r = this.rect, h = this.canvas.height;
    const x0 = Math.round(v.x * ratio), x1 = Math.round((v.x + v.width) * ratio);
    const top = Math.round(v.y * ratio), bottom = Math.round((v.y + v.height) * ratio);
    r.x = x0;
    r.width = x1 - x0;
    r.y = h - bottom;
    r.height = bottom - top;
    r.scissorX = Math.max(0, x0);
    r.scissorWidth = Math.min(this.canvas.width, x1) - r.scissorX;
    r.scissorY = Math.max(0, h - bottom);
    r.scissorHeight = Math.min(h, h - top) - r.scissorY;
    return r.width > 0 && r.height > 0 && r.scissorWidth > 0 && r.scissorHeight > 0;
  }
}
