// Shader programs: compile, link, and a per-program uniform location cache.
// Invariants: compile and link failures throw an Error carrying the driver's
// info log (and the shader stage); locations are looked up once, right after
// linking, and kept in the Program object — never on the GL context. A lost
// context invalidates every Program; rebuild them with createProgram.
// Cost: compile/link once per context; `loc` is a Map lookup.

/** A linked program and its active uniform locations by name (arrays by their base name). */
export interface Program {
  readonly program: WebGLProgram;
  readonly uniforms: ReadonlyMap<string, WebGLUniformLocation>;
}

/** Compiles one shader stage; throws with the info log on failure. */
export function compileShader(gl: WebGL2RenderingContext, type: number, source: string): WebGLShader {
  const shader = gl.createShader(type);
  if (!shader) throw new Error('WebGL: could not create a shader (context lost?)');
  gl.shaderSource(shader, source);
  gl.compileShader(shader);
  if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS) && !gl.isContextLost()) {
    const log = gl.getShaderInfoLog(shader) ?? '';
    gl.deleteShader(shader);
    const stage = type === gl.VERTEX_SHADER ? 'vertex' : 'fragment';
    throw new Error(`WebGL: ${stage} shader failed to compile:\n${log}`);
  }
  return shader;
}

/** Compiles and links a program; throws with the info log on failure. */
export function createProgram(gl: WebGL2RenderingContext, vertexSource: string, fragmentSource: string): Program {
  const vs = compileShader(gl, gl.VERTEX_SHADER, vertexSource);
  const fs = compileShader(gl, gl.FRAGMENT_SHADER, fragmentSource);
  const program = gl.createProgram();
  if (!program) throw new Error('WebGL: could not create a program (context lost?)');
  gl.attachShader(program, vs);
  gl.attachShader(program, fs);
  gl.linkProgram(program);
  gl.detachShader(program, vs);
  gl.detachShader(program, fs);
  gl.deleteShader(vs);
  gl.deleteShader(fs);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS) && !gl.isContextLost()) {
    const log = gl.getProgramInfoLog(program) ?? '';
    gl.deleteProgram(program);
    throw new Error(`WebGL: program failed to link:\n${log}`);
  }
  return { program, uniforms: activeUniforms(gl, program) };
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
