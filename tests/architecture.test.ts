// Layering checks: src/math, src/anim, src/scene, src/io and src/cli must run
// in Node, so they import nothing from src/ui and touch no DOM or WebGL
// global (io may read render's pure built-in mesh generator to write
// built-in meshes into glTF; nothing else of render); the folders of src/ui
// import only the folders below them (ui/session has no DOM either); and no
// module anywhere in src is part of an import cycle.
import { describe, expect, it } from 'vitest';
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';

const root = join(import.meta.dirname, '..');

function sourceFiles(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) return sourceFiles(path);
    return path.endsWith('.ts') ? [path] : [];
  });
}

const allowedImports: Record<string, string[]> = {
  math: ['math'],
  anim: ['anim', 'math'],
  scene: ['scene', 'anim', 'math'],
  io: ['io', 'scene', 'anim', 'math'],
  cli: ['cli', 'io', 'scene', 'anim', 'math'],
};
/** Single files of another layer a layer may import (pure modules). */
const allowedFiles: Record<string, string[]> = {
  io: ['render/primitives.ts', 'render/mesh.ts'],
};
/** npm packages per layer (gl-matrix everywhere). */
const allowedPackages: Record<string, string[]> = {
  io: ['@gltf-transform/core'],
  cli: ['@xmldom/xmldom'],
};
const domGlobals = /\b(document|window|navigator|localStorage|indexedDB|WebGL2RenderingContext|WebGLRenderingContext|HTMLElement|HTMLCanvasElement|requestAnimationFrame)\b/;

function stripComments(text: string): string {
  return text.replace(/\/\*[\s\S]*?\*\//g, '').replace(/(^|[^:])\/\/.*$/gm, '$1');
}

describe('layering', () => {
  for (const [layer, allowed] of Object.entries(allowedImports)) {
    const dir = join(root, 'src', layer);
    let files: string[] = [];
    try { files = sourceFiles(dir); } catch { files = []; }
    for (const file of files) {
      const name = relative(root, file);
      it(`${name} imports only ${allowed.join(', ')} and uses no DOM/WebGL`, () => {
        const code = stripComments(readFileSync(file, 'utf8'));
        for (const match of code.matchAll(/(?:import|export)[^'"]*?from\s*['"]([^'"]+)['"]|import\(\s*['"]([^'"]+)['"]\s*\)/g)) {
          const spec = match[1] ?? match[2];
          if (!spec.startsWith('.')) {
            const packages = ['gl-matrix', ...(allowedPackages[layer] ?? [])];
            expect(packages.includes(spec) || spec.startsWith('node:'), `${name} imports package ${spec}`).toBe(true);
            if (spec.startsWith('node:')) expect(layer, `${name} imports ${spec}`).toBe('cli');
            continue;
          }
          const targetPath = relative(join(root, 'src'), join(file, '..', spec)).split(/[\\/]/).join('/');
          const target = targetPath.split('/')[0];
          if ((allowedFiles[layer] ?? []).includes(`${targetPath}.ts`)) continue;
          expect(allowed, `${name} imports ${spec}`).toContain(target);
        }
        expect(code, `${name} touches a DOM or WebGL global`).not.toMatch(domGlobals);
      });
    }
  }
  it('checks some files once the layers exist', () => {
    expect(sourceFiles(join(root, 'src')).length).toBeGreaterThan(0);
  });
});

/** The folders of src/ui and the ui folders each may import (besides math, anim, scene, render). */
const uiLayers: Record<string, string[]> = {
  widgets: ['widgets'],
  session: ['session'],
  input: ['input', 'widgets'],
  files: ['files', 'session', 'widgets'],
  panels: ['panels', 'input', 'session', 'widgets'],
  viewport: ['viewport', 'input', 'session', 'widgets'],
  viz: ['viz', 'viewport', 'session', 'widgets'],
  storage: ['storage', 'session'],
  actions: ['actions', 'files', 'input', 'panels', 'session', 'viewport', 'viz', 'widgets'],
};

/** Relative import specifiers of a file (static, re-exports and dynamic imports). */
function importsOf(file: string): string[] {
  const code = stripComments(readFileSync(file, 'utf8'));
  const out: string[] = [];
  for (const match of code.matchAll(/(?:import|export)[^'"]*?from\s*['"]([^'"]+)['"]|import\(\s*['"]([^'"]+)['"]\s*\)|^import\s+['"]([^'"]+)['"]/gm)) {
    const spec = match[1] ?? match[2] ?? match[3];
    if (spec.startsWith('.')) out.push(spec);
  }
  return out;
}

/** The .ts file an import specifier names, or null (CSS and other assets). */
function resolveImport(from: string, spec: string): string | null {
  const base = join(from, '..', spec);
  for (const candidate of [base, `${base}.ts`, join(base, 'index.ts')]) {
    try {
      if (statSync(candidate).isFile() && candidate.endsWith('.ts')) return candidate;
    } catch { /* try the next form */ }
  }
  return null;
}

describe('ui folders', () => {
  const uiRoot = join(root, 'src', 'ui');
  const files = sourceFiles(uiRoot);
  it('every ui file sits in a known folder', () => {
    for (const file of files) expect(Object.keys(uiLayers), relative(root, file)).toContain(relative(uiRoot, file).split(/[\\/]/)[0]);
  });
  for (const file of files) {
    const folder = relative(uiRoot, file).split(/[\\/]/)[0];
    const allowed = uiLayers[folder] ?? [];
    const name = relative(root, file);
    it(`${name} imports only ui/${allowed.join(', ui/')}`, () => {
      for (const spec of importsOf(file)) {
        const target = relative(join(root, 'src'), join(file, '..', spec)).split(/[\\/]/);
        expect(target[0], `${name} imports ${spec}`).not.toBe('app');
        if (target[0] === 'ui') expect(allowed, `${name} imports ${spec}`).toContain(target[1]);
      }
      if (folder === 'session') expect(stripComments(readFileSync(file, 'utf8')), `${name} touches the DOM`).not.toMatch(domGlobals);
    });
  }
  it('panels do not import one another', () => {
    for (const file of files.filter((f) => relative(uiRoot, f).startsWith('panels'))) {
      const own = relative(join(uiRoot, 'panels'), file).split(/[\\/]/);
      for (const spec of importsOf(file)) {
        const target = relative(join(uiRoot, 'panels'), join(file, '..', spec)).split(/[\\/]/);
        if (target[0].startsWith('..') || target.length === 1) continue; // outside panels, or a shared panels/*.ts
        expect(target[0], `${relative(root, file)} imports ${spec}`).toBe(own.length > 1 ? own[0] : target[0]);
      }
    }
  });
});

describe('import graph', () => {
  it('has no cycle anywhere in src', () => {
    const files = sourceFiles(join(root, 'src'));
    const edges = new Map(files.map((f) => [f, importsOf(f).map((s) => resolveImport(f, s)).filter((t): t is string => t !== null)]));
    const state = new Map<string, 'open' | 'done'>();
    const cycles: string[] = [];
    const visit = (f: string, path: string[]): void => {
      state.set(f, 'open');
      for (const t of edges.get(f) ?? []) {
        if (state.get(t) === 'open') cycles.push([...path, f, t].slice([...path, f].indexOf(t)).map((p) => relative(root, p)).join(' -> '));
        else if (!state.has(t)) visit(t, [...path, f]);
      }
      state.set(f, 'done');
    };
    for (const f of files) if (!state.has(f)) visit(f, []);
    expect(cycles).toEqual([]);
  });
});
