// Shared shape of a benchmark report and a plain-text table formatter.
export interface BenchReport {
  title: string;
  rows: Record<string, string | number>[];
  notes?: string[];
  /** Merged into the object printed by `npm run bench -- --json`. */
  json?: Record<string, unknown>;
}

/** Formats rows as an aligned text table; numbers are right-aligned. */
export function formatTable(rows: Record<string, string | number>[]): string {
  if (rows.length === 0) return '(no rows)';
  const cols = Object.keys(rows[0]);
  const cell = (v: string | number | undefined) => (typeof v === 'number' ? formatNumber(v) : String(v ?? ''));
  const widths = cols.map((c) => Math.max(c.length, ...rows.map((r) => cell(r[c]).length)));
  const line = (vals: string[], nums: boolean[]) =>
    '| ' + vals.map((v, i) => (nums[i] ? v.padStart(widths[i]) : v.padEnd(widths[i]))).join(' | ') + ' |';
  const head = line(cols, cols.map(() => false));
  const sep = '|' + widths.map((w) => '-'.repeat(w + 2)).join('|') + '|';
  const body = rows.map((r) => line(cols.map((c) => cell(r[c])), cols.map((c) => typeof r[c] === 'number')));
  return [head, sep, ...body].join('\n');
}

function formatNumber(v: number): string {
  if (!Number.isFinite(v)) return String(v);
  if (Number.isInteger(v)) return v.toLocaleString('en-US');
  const abs = Math.abs(v);
  return abs >= 100 ? v.toFixed(0) : abs >= 1 ? v.toFixed(2) : v.toPrecision(3);
}
