// Picking: item ids drawn into a 1 x 1 offscreen framebuffer through a pick
// matrix that blows the pixel under the pointer up to the whole clip square,
// then read back with readPixels.
// Invariants: the id shader writes (index + 1) as 24-bit RGB, 0 meaning
// nothing; depth testing inside the 1 x 1 target makes the nearest item win.
// Cost: one vertex pass over the pane's items, a single fragment, and one
// synchronous 4-byte readback per pick (call it on click, not per frame).

/** The 1 x 1 id target. */
export interface PickTarget {
  readonly framebuffer: WebGLFramebuffer;
  readonly color: WebGLRenderbuffer;
  readonly depth: WebGLRenderbuffer;
}

/** Creates the 1 x 1 RGBA8 + depth framebuffer. */
export function createPickTarget(gl: WebGL2RenderingContext): PickTarget {
  const framebuffer = gl.createFramebuffer();
  const color = gl.createRenderbuffer();
  const depth = gl.createRenderbuffer();
  if (!framebuffer || !color || !depth) throw new Error('WebGL: could not create the pick target (context lost?)');
  gl.bindRenderbuffer(gl.RENDERBUFFER, color);
  gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA8, 1, 1);
  gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
  gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT24, 1, 1);
  gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
  gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, color);
  gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
  const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  if (status !== gl.FRAMEBUFFER_COMPLETE && !gl.isContextLost()) throw new Error(`WebGL: pick framebuffer incomplete (0x${status.toString(16)})`);
  return { framebuffer, color, depth };
}

/**
 * The pick matrix (column-major, applied after proj·view) mapping a one-pixel
 * square around (px, py) in a width x height pane (y down) onto clip space.
 */
export function pickMatrix(out: Float32Array, px: number, py: number, width: number, height: number): Float32Array {
  const nx = (2 * px) / width - 1;
  const ny = 1 - (2 * py) / height;
  out.fill(0);
  out[0] = width;
  out[5] = height;
  out[10] = 1;
  out[12] = -nx * width;
  out[13] = -ny * height;
  out[15] = 1;
  return out;
}

/** Binds the pick target, clears it and sets a 1 x 1 viewport, no scissor or blending, depth test and culling on. */
export function beginPick(gl: WebGL2RenderingContext, t: PickTarget): void {
  gl.bindFramebuffer(gl.FRAMEBUFFER, t.framebuffer);
  gl.viewport(0, 0, 1, 1);
  gl.disable(gl.SCISSOR_TEST);
  gl.disable(gl.BLEND);
  gl.enable(gl.DEPTH_TEST);
  gl.depthFunc(gl.LEQUAL);
  gl.depthMask(true);
  gl.enable(gl.CULL_FACE);
  gl.clearColor(0, 0, 0, 0);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
}

const pixel = new Uint8Array(4);

/** Reads the picked id (-1 for nothing) and rebinds the default framebuffer. */
export function endPick(gl: WebGL2RenderingContext): number {
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  return pixel[0] + 256 * pixel[1] + 65536 * pixel[2] - 1;
}

/** Deletes the pick target. */
export function deletePickTarget(gl: WebGL2RenderingContext, t: PickTarget): void {
  gl.deleteFramebuffer(t.framebuffer);
  gl.deleteRenderbuffer(t.color);
  gl.deleteRenderbuffer(t.depth);
}
