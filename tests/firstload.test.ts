// Holds the studio's first-load budget: the JavaScript index.html loads before
// any lazy import stays within 60 KiB gzipped (level 9). A size, not a timing:
// it does not depend on the machine's speed. Heavy, rarely used parts (glTF,
// video, zip, the dope sheet and graph editor panels, the scene validator,
// ...) must load on demand.
import { mkdtempSync, readFileSync, readdirSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { FIRST_LOAD_BUDGET_KIB, buildStudio, kib } from '../bench/firstload';

const dir = mkdtempSync(join(tmpdir(), 'inbetween-firstload-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

describe('studio first load', () => {
  it(`stays within ${FIRST_LOAD_BUDGET_KIB} KiB gzipped`, async () => {
    const size = await buildStudio(dir);
    const detail = Object.entries(size.byFile).map(([f, gz]) => `${f} ${kib(gz)} KiB`).join(', ');
    expect(size.files, detail).toBeGreaterThan(0);
    expect(size.gzip, `first load ${kib(size.gzip)} KiB: ${detail}`).toBeLessThanOrEqual(FIRST_LOAD_BUDGET_KIB * 1024);
    // The export controls load right after start, in a chunk of their own.
    const firstLoad = Object.keys(size.byFile).map((f) => readFileSync(join(dir, f), 'utf8')).join('\n');
    expect(firstLoad).not.toContain('export-progress');
    expect(readdirSync(join(dir, 'assets')).some((f) => f.endsWith('.js') && readFileSync(join(dir, 'assets', f), 'utf8').includes('export-progress'))).toBe(true);
    // The validator arrives with the first scene the page reads itself (ui/files/open.ts), in a chunk of its own.
    const validator = 'is this an Inbetween scene file?';
    expect(firstLoad).not.toContain(validator);
    expect(readdirSync(join(dir, 'assets')).some((f) => f.endsWith('.js') && readFileSync(join(dir, 'assets', f), 'utf8').includes(validator))).toBe(true);
  });
});
