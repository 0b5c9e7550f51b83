// Benchmark runner (`npm run bench`, `npm run bench -- --json`). Discovers
// bench/*.bench.ts; each exports `run(): Promise<BenchReport>`. Prints every
// report's table, or with --json one merged JSON object of their `json` parts.
// Never part of `npm test`'s pass/fail.
import { readdirSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import type { BenchReport } from './report';
import { formatTable } from './report';

const json = process.argv.includes('--json');
const only = process.argv.slice(2).filter((a) => !a.startsWith('--'));
const dir = import.meta.dirname;
const files = readdirSync(dir)
  .filter((f) => f.endsWith('.bench.ts'))
  .filter((f) => only.length === 0 || only.some((o) => f.includes(o)))
  .sort();

const merged: Record<string, unknown> = {};
for (const file of files) {
  const mod = (await import(pathToFileURL(join(dir, file)).href)) as { run: () => Promise<BenchReport | BenchReport[]> };
  const reports = [await mod.run()].flat();
  for (const report of reports) {
    if (json) Object.assign(merged, report.json ?? {});
    else {
      console.log(`\n## ${report.title}\n`);
      console.log(formatTable(report.rows));
      for (const note of report.notes ?? []) console.log(`  ${note}`);
    }
  }
}
if (json) process.stdout.write(JSON.stringify(merged, null, 2) + '\n');
