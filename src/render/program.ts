// Shader programs: compile, link, and a per-program uniform location cache.
// Invariants: compile and link failures throw an Error carrying the driver's
// info log (and the shader stage); locations are looked up once, right after
// linking, and kept in the Program object — never on the GL context. A lost
// context invalidates every Program; rebuild them with createProgram. Status
// queries wait for the GPU process, so createProgram issues both compiles and
// the link before its one query (LINK_STATUS; compile statuses only after a
// failed link), and prepareProgram issues them with no query at all, ahead of
// the createProgram that takes the result (once).
// Cost: compile/link once per context; `loc` is a Map lookup.

/** A linked program and its active uniform locations by name (arrays by their base name). */
export interface Program {
  readonly program: WebGLProgram;
  readonly uniforms: ReadonlyMap<string, WebGLUniformLocation>;
}

/** A program whose compile and link were issued, not yet checked (the GL works on it meanwhile). */
interface Started {
  readonly program: WebGLProgram;
  readonly vs: WebGLShader;
  readonly fs: WebGLShader;
}

/** Programs started ahead (prepareProgram) per context, by their two sources (startedKey). */
const started = new WeakMap<WebGL2RenderingContext, Map<string, Started>>();

/** One key for a program's vertex and fragment source (no GLSL source holds a NUL). */
const startedKey = (vertexSource: string, fragmentSource: string) => `${vertexSource}\0${fragmentSource}`;

/** Issues a program's compile and link without waiting for them (no status query). */
function startProgram(gl: WebGL2RenderingContext, vertexSource: string, fragmentSource: string): Started {
  const vs = gl.createShader(gl.VERTEX_SHADER);
  const fs = gl.createShader(gl.FRAGMENT_SHADER);
  const program = gl.createProgram();
  if (!vs || !fs) throw new Error('WebGL: could not create a shader (context lost?)');
  if (!program) throw new Error('WebGL: could not create a program (context lost?)');
  gl.shaderSource(vs, vertexSource);
  gl.compileShader(vs);
  gl.shaderSource(fs, fragmentSource);
  gl.compileShader(fs);
  gl.attachShader(program, vs);
  gl.attachShader(program, fs);
  gl.linkProgram(program);
  return { program, vs, fs };
}

/**
 * Starts compiling and linking a program that createProgram will ask for
 * later on this context, so the GPU process works on it meanwhile (the
 * page's start-up: main.ts, before the studio is built). Cheap: no query.
 */
export function prepareProgram(gl: WebGL2RenderingContext, vertexSource: string, fragmentSource: string): void {
  const key = startedKey(vertexSource, fragmentSource);
  let programs = started.get(gl);
  if (!programs) started.set(gl, (programs = new Map()));
  if (!programs.has(key)) programs.set(key, startProgram(gl, vertexSource, fragmentSource));
}

/** Forgets what prepareProgram started on `gl` (a restored context: those objects died with the lost one). */
export function forgetPrepared(gl: WebGL2RenderingContext): void {
  started.delete(gl);
}

/** The program prepareProgram started for these sources on `gl` (taken: asked for once), if any. */
function takeStarted(gl: WebGL2RenderingContext, vertexSource: string, fragmentSource: string): Started | undefined {
  const programs = started.get(gl);
  const key = startedKey(vertexSource, fragmentSource);
  const s = programs?.get(key);
  programs?.delete(key);
  return s;
}

/**
 * Compiles and links a program (or takes the one prepareProgram started);
 * throws with the info log on failure: a stage that failed to compile is
 * named, else the link's log. One status query when all is well.
 */
export function createProgram(gl: WebGL2RenderingContext, vertexSource: string, fragmentSource: string): Program {
  const { program, vs, fs } = takeStarted(gl, vertexSource, fragmentSource) ?? startProgram(gl, vertexSource, fragmentSource);
  const linked = gl.getProgramParameter(program, gl.LINK_STATUS) || gl.isContextLost();
  const failure = linked ? null : compileFailure(gl, vs, 'vertex') ?? compileFailure(gl, fs, 'fragment') ?? `WebGL: program failed to link:\n${gl.getProgramInfoLog(program) ?? ''}`;
  gl.detachShader(program, vs);
  gl.detachShader(program, fs);
  gl.deleteShader(vs);
  gl.deleteShader(fs);
  if (failure !== null) {
    gl.deleteProgram(program);
    throw new Error(failure);
  }
  return { program, uniforms: activeUniforms(gl, program) };
}

/** The message for a shader that failed to compile, or null. */
function compileFailure(gl: WebGL2RenderingContext, shader: WebGLShader, stage: string): string | null {
  if (gl.getShaderParameter(shader, gl.COMPILE_STATUS)) return null;
  return `WebGL: ${stage} shader failed to compile:\n${gl.getShaderInfoLog(shader) ?? ''}`;
}

/** Every active uniform's location, keyed by name without a trailing "[0]". */
function activeUniforms(gl: WebGL2RenderingContext, program: WebGLProgram): Map<string, WebGLUniformLocation> {
  const out = new Map<string, WebGLUniformLocation>();
  const count = (gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS) as number | null) ?? 0;
  for (let i = 0; i < count; i++) {
    const info = gl.getActiveUniform(program, i);
    if (!info) continue;
    const location = gl.getUniformLocation(program, info.name);
    if (location) out.set(info.name.replace(/\[0\]$/, ''), location);
  }
  return out;
}

/**
 * The location of an active uniform, or null when the program does not use it
 * (the GL then ignores the upload, as it does for a null location).
 */
export function loc(p: Program, name: string): WebGLUniformLocation | null {
  return p.uniforms.get(name) ?? null;
}

/** Deletes a program (a no-op for a lost context's objects). */
export function deleteProgram(gl: WebGL2RenderingContext, p: Program): void {
  gl.deleteProgram(p.program);
}
