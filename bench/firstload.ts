// The studio's first load: the JavaScript index.html pulls in before anything
// is lazily imported (module scripts, modulepreloads and their static
// imports), raw and gzipped at level 9, in KiB. The budget is 60 KiB gzipped.
// `npm run size` builds the production page into a temporary folder and prints
// the figure; tests/firstload.test.ts holds the budget; bench/page.bench.ts
// reports it beside a three.js page.
// Invariants: counts every JS file reachable by static import from the page,
// never a lazily imported chunk; CSS is reported apart.
// Cost: one vite build (~20 s on 2 cores).
import { mkdtempSync, readFileSync, readdirSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { gzipSync } from 'node:zlib';
import { build } from 'vite';

/** The first-load budget in KiB (gzip -9). */
export const FIRST_LOAD_BUDGET_KIB = 60;

/** What a page loads before its first lazy import. */
export interface Size {
  files: number;
  raw: number;
  gzip: number;
  /** file -> gzipped bytes */
  byFile: Record<string, number>;
}

/** Sums the JS files an HTML page loads (module scripts, modulepreloads and their static imports). */
export function pageJs(outDir: string, html: string): Size {
  const text = readFileSync(join(outDir, html), 'utf8');
  const refs = [...text.matchAll(/(?:src|href)="\.?\/?([^"]+\.js)"/g)].map((m) => m[1]);
  const seen = new Set<string>();
  const queue = [...refs];
  while (queue.length > 0) {
    const file = queue.pop()!;
    if (seen.has(file)) continue;
    seen.add(file);
    const code = readFileSync(join(outDir, file), 'utf8');
    for (const m of code.matchAll(/(?:import|from)\s*["']\.\/([^"']+\.js)["']/g)) queue.push(join(file, '..', m[1]));
  }
  const size: Size = { files: seen.size, raw: 0, gzip: 0, byFile: {} };
  for (const file of seen) {
    const bytes = readFileSync(join(outDir, file));
    const gz = gzipSync(bytes, { level: 9 }).length;
    size.raw += bytes.length;
    size.gzip += gz;
    size.byFile[file] = gz;
  }
  return size;
}

/** Gzipped size of the studio's CSS files. */
export function cssGzip(outDir: string): number {
  const dir = join(outDir, 'assets');
  return readdirSync(dir).filter((f) => f.endsWith('.css')).reduce((sum, f) => sum + gzipSync(readFileSync(join(dir, f)), { level: 9 }).length, 0);
}

/** Builds the studio (production) into outDir and measures its first load. */
export async function buildStudio(outDir: string): Promise<Size> {
  const root = resolve(import.meta.dirname, '..');
  await build({ root, configFile: join(root, 'vite.config.ts'), logLevel: 'silent', build: { outDir, emptyOutDir: true } });
  return pageJs(outDir, 'index.html');
}

/** KiB with one decimal. */
export const kib = (bytes: number): number => Math.round(bytes / 102.4) / 10;

async function main(): Promise<void> {
  const dir = mkdtempSync(join(tmpdir(), 'inbetween-size-'));
  try {
    const size = await buildStudio(dir);
    for (const [file, gz] of Object.entries(size.byFile).sort((a, b) => b[1] - a[1])) console.log(`${kib(gz).toFixed(1).padStart(6)} KiB  ${file}`);
    console.log(`first load: ${size.files} JS files, ${kib(size.raw)} KiB raw, ${kib(size.gzip)} KiB gzipped (budget ${FIRST_LOAD_BUDGET_KIB}); CSS ${kib(cssGzip(dir))} KiB gzipped`);
    if (size.gzip > FIRST_LOAD_BUDGET_KIB * 1024) process.exitCode = 1;
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

if (process.argv[1] && resolve(process.argv[1]) === resolve(import.meta.filename)) await main();
