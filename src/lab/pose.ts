// The lab's 2x2 poses as text: parsing "a b c d" (row-major, as a person writes
// a matrix), formatting for display, and the preset pairs of Written Problem 1.
// Invariants: in memory a 2x2 matrix is column-major like every matrix in the
// project ([a, c, b, d] for the rows "a b / c d", gl-matrix's mat2 order); only
// the text is row-major. Formatting rounds to 4 decimals, trims trailing zeros
// and never prints "-0". Cost: parsing allocates (it runs on input events only).

/** A 2x2 matrix, column-major: `[m00, m10, m01, m11]`. */
export type Mat2 = Float64Array;

/** Decimals shown for matrix entries (the text hooks and the factor tables). */
export const DECIMALS = 4;

/** A named pair of poses; `m0`/`m1` are the row-major texts shown in the inputs. */
export interface Preset {
  readonly id: string;
  readonly label: string;
  readonly m0: string;
  readonly m1: string;
  /** One sentence on what to look for. */
  readonly hint: string;
}

/** The presets, in menu order. The first is the page's initial pose pair. */
export const PRESETS: readonly Preset[] = [
  {
    id: 'turn90', label: '90° turn', m0: '1 0 0 1', m1: '0 -1 1 0',
    hint: 'Elementwise blending shrinks the square on the way; R·S keeps it rigid and turns it.',
  },
  {
    id: 'turn180', label: '180° turn', m0: '1 0 0 1', m1: '-1 0 0 -1',
    hint: 'Elementwise blending collapses the square to a point at t = 0.5; R·S turns it half way round.',
  },
  {
    id: 'stretch-turned', label: 'stretch vs turned stretch', m0: '1.5 0 0 0.5', m1: '0 -0.5 1.5 0',
    hint: 'The same stretch, turned 90°: R·S keeps its shape and turns it; elementwise blending squashes it.',
  },
  {
    id: 'stretch-swap', label: 'stretch x vs stretch y', m0: '1.5 0 0 0.5', m1: '0.5 0 0 1.5',
    hint: 'No rotation in either pose: both blends agree exactly.',
  },
  {
    id: 'shear', label: 'shear', m0: '1 0 0 1', m1: '1 1 0 1',
    hint: 'A shear holds a hidden rotation: R·S turns a little while it stretches; elementwise is a pure shear.',
  },
  {
    id: 'mirror', label: 'mirror', m0: '1 0 0 1', m1: '-1 0 0 1',
    hint: 'No rotation turns a square into its mirror image: both blends must flatten it on the way.',
  },
];

/** The preset whose texts parse to these matrices (within 1e-12), or undefined. */
export function findPreset(m0: Mat2, m1: Mat2): Preset | undefined {
  return PRESETS.find((p) => sameMatrix(parseMatrix(p.m0), m0) && sameMatrix(parseMatrix(p.m1), m1));
}

function sameMatrix(a: Mat2 | string, b: Mat2): boolean {
  return typeof a !== 'string' && a.every((v, i) => Math.abs(v - b[i]) <= 1e-12);
}

/**
 * Parses "a b c d" (row-major; spaces and/or commas between numbers, optional
 * brackets) into a new column-major matrix, or returns the reason as text.
 */
export function parseMatrix(text: string): Mat2 | string {
  const trimmed = text.replace(/[[\]()]/g, ' ').trim();
  const parts = trimmed === '' ? [] : trimmed.split(/[\s,;]+/);
  const values = parts.map(Number);
  if (parts.length !== 4 || values.some((v) => !Number.isFinite(v))) {
    return `expected four numbers, got "${text.trim()}"`;
  }
  const [a, b, c, d] = values;
  return Float64Array.of(a, c, b, d);
}

/** One entry rounded to `DECIMALS`, trailing zeros trimmed, never "-0". */
export function formatNumber(v: number): string {
  const fixed = v.toFixed(DECIMALS);
  const trimmed = fixed.includes('.') ? fixed.replace(/\.?0+$/, '') : fixed;
  return trimmed === '-0' ? '0' : trimmed;
}

/** A column-major matrix as the row-major text "a b c d". */
export function formatMatrix(m: Mat2): string {
  return `${formatNumber(m[0])} ${formatNumber(m[2])} ${formatNumber(m[1])} ${formatNumber(m[3])}`;
}
