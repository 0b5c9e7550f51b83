// The render layer imports only itself, math, anim and gl-matrix (never scene or ui), and its
// pure modules (everything but the GL files) touch no DOM or WebGL global, so Node can test them.
import { describe, expect, it } from 'vitest';
import { readdirSync, readFileSync } from 'node:fs';
import { join, relative } from 'node:path';

const root = join(import.meta.dirname, '..', '..');
const dir = join(root, 'src', 'render');
const files = readdirSync(dir).filter((f) => f.endsWith('.ts'));
/** Files that call WebGL or the DOM (through the `gl` they are given, or the canvas). */
const glFiles = new Set(['buffer.ts', 'geometry.ts', 'gpu.ts', 'offscreen.ts', 'outline.ts', 'overlay.ts', 'painter.ts', 'picking.ts', 'program.ts', 'renderer.ts', 'shading.ts']);

describe('render layering', () => {
  for (const file of files) {
    const code = readFileSync(join(dir, file), 'utf8').replace(/\/\*[\s\S]*?\*\//g, '').replace(/(^|[^:])\/\/.*$/gm, '$1');
    it(`${file} imports only render, math, anim and gl-matrix`, () => {
      for (const m of code.matchAll(/(?:import|export)[^'"]*?from\s*['"]([^'"]+)['"]/g)) {
        const spec = m[1];
        if (!spec.startsWith('.')) {
          expect(spec, `${file} imports ${spec}`).toBe('gl-matrix');
          continue;
        }
        const target = relative(join(root, 'src'), join(dir, spec)).split(/[\\/]/)[0];
        expect(['render', 'math', 'anim'], `${file} imports ${spec}`).toContain(target);
      }
    });
    if (!glFiles.has(file)) {
      it(`${file} is pure (no DOM or WebGL globals)`, () => {
        expect(code).not.toMatch(/\b(document|window|navigator|WebGL2RenderingContext|HTMLCanvasElement|requestAnimationFrame|gl\.)\b/);
      });
    }
  }
});
