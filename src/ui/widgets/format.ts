// Number formatting and parsing for the inspector's fields and the toolbar.
// Invariants: formatting never shows "-0" or exponent noise for small values;
// parsing accepts only a finite decimal number (an empty field is not 0).
// Cost: O(length of the text).

/** `v` with at most `digits` decimals, trailing zeros trimmed ("1.5", "0", "-2.125"). */
export function formatNumber(v: number, digits = 4): string {
  if (!Number.isFinite(v)) return String(v);
  let text = v.toFixed(digits);
  if (text.includes('.')) text = text.replace(/0+$/, '').replace(/\.$/, '');
  return text === '-0' ? '0' : text;
}

/** The number a field holds, or null when it is not a finite number. */
export function parseNumber(text: string): number | null {
  const trimmed = text.trim();
  if (trimmed === '' || !/^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(trimmed)) return null;
  const v = Number(trimmed);
  return Number.isFinite(v) ? v : null;
}

/** A file name for a scene: its name without characters file systems reject, plus ".json". */
export function sceneFileName(name: string): string {
  const base = name.replace(/[\\/:*?"<>|\u0000-\u001f]/g, '_').trim().replace(/^\.+/, '');
  return `${base || 'scene'}.json`;
}
