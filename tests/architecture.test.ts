// Layering check: src/math, src/anim, src/scene, src/io and src/cli must run
// in Node, so they import nothing from src/ui and touch no DOM or WebGL
// global. io may read the pure built-in mesh generator of render (no WebGL
// there) to write built-in meshes into glTF; nothing else of render.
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
