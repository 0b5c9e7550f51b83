// Build and unit-test configuration. Two pages share one build: the studio
// (index.html) and the 2D interpolation lab (lab.html).
import { defineConfig } from 'vitest/config';
import { resolve } from 'node:path';

export default defineConfig({
  base: './',
  build: {
    target: 'es2022',
    // every browser with WebGL2 and ES2022 has <link rel=modulepreload>: no polyfill
    modulePreload: { polyfill: false },
    // terser with module-level compression shaves ~0.8 KiB gzipped off the
    // first load against the default minifier (the 60 KiB budget is tight)
    minify: 'terser',
    terserOptions: {
      module: true,
      toplevel: true,
      ecma: 2020,
      compress: { passes: 3, unsafe_arrows: true, unsafe_methods: true, unsafe_symbols: true, unsafe_regexp: true, keep_fargs: false },
      format: { comments: false },
    },
    rollupOptions: {
      input: {
        studio: resolve(import.meta.dirname, 'index.html'),
        lab: resolve(import.meta.dirname, 'lab.html'),
      },
    },
  },
  server: { watch: { ignored: ['**/dist*/**', '**/test-results*/**', '**/coverage/**'] } },
  preview: { port: 4173, strictPort: true },
  test: {
    include: ['tests/**/*.test.ts'],
    environment: 'node',
    // a hang guard, not a speed limit: spawned CLI tests take long on a loaded machine
    testTimeout: 180_000,
    coverage: {
      provider: 'v8',
      include: ['src/math/**', 'src/anim/**', 'src/scene/**'],
      reporter: ['text-summary', 'json-summary'],
      thresholds: { 'src/math/**': { lines: 95 } },
    },
  },
});
