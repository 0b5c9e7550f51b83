// program.ts against a recording stand-in for WebGL2: which calls reach the
// GL and in what order. Status queries are the calls that wait for the GPU
// process, so a program started ahead (prepareProgram) must issue none, and
// createProgram must ask once when all is well; failures keep their messages
// (the compile failures' real info logs are checked in e2e/render.spec.ts).
import { describe, expect, it } from 'vitest';
import { createProgram, forgetPrepared, prepareProgram } from '../../src/render/program';

const VERTEX_SHADER = 0x8b31, FRAGMENT_SHADER = 0x8b30, COMPILE_STATUS = 0x8b81, LINK_STATUS = 0x8b82, ACTIVE_UNIFORMS = 0x8b86;

interface Shader { id: number; type: number; source: string }
interface Prog { id: number; shaders: Shader[] }

/** A WebGL2 stand-in: logs every call; `fail` makes shaders whose source holds "BAD" fail to compile (and their programs to link), "NOLINK" fail to link. */
function fakeGl(opts: { lost?: boolean; uniforms?: string[] } = {}) {
  const log: string[] = [];
  let next = 1;
  const gl = {
    VERTEX_SHADER, FRAGMENT_SHADER, COMPILE_STATUS, LINK_STATUS, ACTIVE_UNIFORMS,
    createShader(type: number): Shader {
      const s = { id: next++, type, source: '' };
      log.push(`createShader ${type === VERTEX_SHADER ? 'vs' : 'fs'}`);
      return s;
    },
    shaderSource(s: Shader, src: string) { s.source = src; log.push(`shaderSource ${s.id}`); },
    compileShader(s: Shader) { log.push(`compileShader ${s.id}`); },
    createProgram(): Prog { log.push('createProgram'); return { id: next++, shaders: [] }; },
    attachShader(p: Prog, s: Shader) { p.shaders.push(s); log.push(`attachShader ${p.id} ${s.id}`); },
    linkProgram(p: Prog) { log.push(`linkProgram ${p.id}`); },
    detachShader(p: Prog, s: Shader) { log.push(`detachShader ${p.id} ${s.id}`); },
    deleteShader(s: Shader) { log.push(`deleteShader ${s.id}`); },
    deleteProgram(p: Prog) { log.push(`deleteProgram ${p.id}`); },
    isContextLost: () => opts.lost ?? false,
    getShaderParameter(s: Shader, pname: number) {
      log.push(`query shader ${s.id} ${pname === COMPILE_STATUS ? 'COMPILE_STATUS' : pname}`);
      return opts.lost ? null : !s.source.includes('BAD');
    },
    getShaderInfoLog: (s: Shader) => `log of ${s.id}`,
    getProgramParameter(p: Prog, pname: number) {
      log.push(`query program ${p.id} ${pname === LINK_STATUS ? 'LINK_STATUS' : pname === ACTIVE_UNIFORMS ? 'ACTIVE_UNIFORMS' : pname}`);
      if (opts.lost) return null;
      if (pname === LINK_STATUS) return !p.shaders.some((s) => s.source.includes('BAD') || s.source.includes('NOLINK'));
      return (opts.uniforms ?? []).length;
    },
    getProgramInfoLog: (p: Prog) => `link log of ${p.id}`,
    getActiveUniform: (_p: Prog, i: number) => ({ name: (opts.uniforms ?? [])[i] }),
    getUniformLocation: (_p: Prog, name: string) => ({ name }),
  };
  return { gl: gl as unknown as WebGL2RenderingContext, log };
}

const queries = (log: string[]) => log.filter((l) => l.startsWith('query'));

describe('createProgram and prepareProgram (program.ts)', () => {
  it('prepareProgram issues the compiles and the link and no query; createProgram then only asks for the link status and the uniforms', () => {
    const { gl, log } = fakeGl({ uniforms: ['uM', 'uA[0]'] });
    prepareProgram(gl, 'vs', 'fs');
    expect(log).toEqual(['createShader vs', 'createShader fs', 'createProgram', 'shaderSource 1', 'compileShader 1', 'shaderSource 2', 'compileShader 2', 'attachShader 3 1', 'attachShader 3 2', 'linkProgram 3']);
    log.length = 0;
    const p = createProgram(gl, 'vs', 'fs');
    expect(log.filter((l) => /compile|link|create/i.test(l) && !l.startsWith('query'))).toEqual([]);
    expect(queries(log)).toEqual(['query program 3 LINK_STATUS', 'query program 3 ACTIVE_UNIFORMS']);
    expect(log).toContain('deleteShader 1');
    expect(log).toContain('deleteShader 2');
    expect([...p.uniforms.keys()]).toEqual(['uM', 'uA']);
    expect((p.program as unknown as Prog).id).toBe(3);
  });

  it('a prepared program is taken once: the next createProgram for the same sources compiles anew; preparing twice starts one', () => {
    const { gl, log } = fakeGl();
    prepareProgram(gl, 'vs', 'fs');
    prepareProgram(gl, 'vs', 'fs');
    expect(log.filter((l) => l.startsWith('linkProgram'))).toEqual(['linkProgram 3']);
    expect((createProgram(gl, 'vs', 'fs').program as unknown as Prog).id).toBe(3);
    log.length = 0;
    expect((createProgram(gl, 'vs', 'fs').program as unknown as Prog).id).toBe(6);
    expect(log.filter((l) => l.startsWith('linkProgram'))).toEqual(['linkProgram 6']);
  });

  it('keeps programs prepared on one context apart from another context and from other sources', () => {
    const a = fakeGl(), b = fakeGl();
    prepareProgram(a.gl, 'vs', 'fs');
    b.log.length = 0;
    createProgram(b.gl, 'vs', 'fs');
    expect(b.log.filter((l) => l.startsWith('linkProgram'))).toHaveLength(1);
    a.log.length = 0;
    createProgram(a.gl, 'vs', 'other fs');
    expect(a.log.filter((l) => l.startsWith('linkProgram'))).toEqual(['linkProgram 6']);
    a.log.length = 0;
    createProgram(a.gl, 'vs', 'fs');
    expect(a.log.filter((l) => l.startsWith('linkProgram'))).toEqual([]);
  });

  it('without prepareProgram: both compiles and the link are issued before the one status query', () => {
    const { gl, log } = fakeGl();
    createProgram(gl, 'vs', 'fs');
    const firstQuery = log.findIndex((l) => l.startsWith('query'));
    expect(log.indexOf('linkProgram 3')).toBeLessThan(firstQuery);
    expect(queries(log)).toEqual(['query program 3 LINK_STATUS', 'query program 3 ACTIVE_UNIFORMS']);
  });

  it('names the stage that failed to compile (vertex first), else the link, and deletes what it made', () => {
    for (const prepared of [false, true]) {
      const { gl, log } = fakeGl();
      if (prepared) prepareProgram(gl, 'BAD vs', 'BAD fs');
      expect(() => createProgram(gl, 'BAD vs', 'BAD fs')).toThrow('WebGL: vertex shader failed to compile:\nlog of 1');
      expect(log).toEqual(expect.arrayContaining(['deleteShader 1', 'deleteShader 2', 'deleteProgram 3']));
      expect(() => createProgram(gl, 'vs', 'BAD fs')).toThrow('WebGL: fragment shader failed to compile:\nlog of 5');
      expect(() => createProgram(gl, 'vs', 'NOLINK fs')).toThrow('WebGL: program failed to link:\nlink log of 9');
    }
  });

  it('forgetPrepared drops what was started on a context (a restored one compiles anew)', () => {
    const { gl, log } = fakeGl();
    prepareProgram(gl, 'vs', 'fs');
    forgetPrepared(gl);
    log.length = 0;
    expect((createProgram(gl, 'vs', 'fs').program as unknown as Prog).id).toBe(6);
    expect(log.filter((l) => l.startsWith('linkProgram'))).toEqual(['linkProgram 6']);
  });

  it('on a lost context nothing throws and the program has no uniforms', () => {
    const { gl } = fakeGl({ lost: true });
    prepareProgram(gl, 'BAD vs', 'fs');
    expect(createProgram(gl, 'BAD vs', 'fs').uniforms.size).toBe(0);
    expect(createProgram(gl, 'vs', 'fs').uniforms.size).toBe(0);
  });
});
