// GPU buffers: static buffers uploaded once, and stream buffers re-filled each
// frame from a CPU-side typed array.
// Invariants: a stream buffer's GPU storage only grows (geometrically), so
// steady-state uploads are bufferSubData of a prefix, with no allocation on
// either side. Buffers belong to one context; after a loss, create new ones.
// Cost: one upload call per `uploadStream`.

/** Creates a buffer bound to `target` holding `data` (STATIC_DRAW). */
export function createStaticBuffer(gl: WebGL2RenderingContext, target: number, data: ArrayBufferView): WebGLBuffer {
  const buffer = gl.createBuffer();
  if (!buffer) throw new Error('WebGL: could not create a buffer (context lost?)');
  gl.bindBuffer(target, buffer);
  gl.bufferData(target, data, gl.STATIC_DRAW);
  return buffer;
}

/** An ARRAY_BUFFER re-filled from the CPU, growing as needed. */
export interface StreamBuffer {
  readonly buffer: WebGLBuffer;
  /** Current GPU storage in bytes. */
  capacity: number;
}

/** Creates an empty stream buffer. */
export function createStreamBuffer(gl: WebGL2RenderingContext): StreamBuffer {
  const buffer = gl.createBuffer();
  if (!buffer) throw new Error('WebGL: could not create a buffer (context lost?)');
  return { buffer, capacity: 0 };
}

/** Uploads the first `length` elements of `data` and leaves the buffer bound to ARRAY_BUFFER. */
export function uploadStream(gl: WebGL2RenderingContext, s: StreamBuffer, data: Float32Array, length: number): void {
  gl.bindBuffer(gl.ARRAY_BUFFER, s.buffer);
  if (length === 0) return;
  const bytes = length * data.BYTES_PER_ELEMENT;
  if (bytes > s.capacity) {
    s.capacity = Math.max(bytes, s.capacity * 2, 4096);
    gl.bufferData(gl.ARRAY_BUFFER, s.capacity, gl.DYNAMIC_DRAW);
  }
  gl.bufferSubData(gl.ARRAY_BUFFER, 0, data, 0, length);
}
