// The export choices and progress arithmetic the export controls need at
// first load (design.md 3.8): size and format option values, and how far
// along a job is. Pure: unit-tested in Node. The rest of the plan (range,
// sizes in pixels, file names, timestamps) is in exportplan.ts, which loads
// with the jobs.
// Cost: O(1) per call.

/** The size choices of `[data-testid=export-size]`, in menu order. */
export const EXPORT_SIZES = ['viewport', '1280x720', '1920x1080'] as const;
export type ExportSizeChoice = (typeof EXPORT_SIZES)[number];

/** The container choices of `[data-testid=export-format]`. */
export const EXPORT_FORMATS = ['webm', 'mp4'] as const;
export type ExportFormat = (typeof EXPORT_FORMATS)[number];

/** True for one of EXPORT_SIZES. */
export function isSizeChoice(x: string): x is ExportSizeChoice {
  return (EXPORT_SIZES as readonly string[]).includes(x);
}

/** Whole percent done, 0..100: 100 only when every frame is done. */
export function progressPercent(done: number, total: number): number {
  if (!(total > 0)) return 0;
  return Math.max(0, Math.min(100, Math.floor((100 * done) / total)));
}

/** The progress text: "12 / 48 frames". */
export function progressText(done: number, total: number): string {
  return `${done} / ${total} frame${total === 1 ? '' : 's'}`;
}
