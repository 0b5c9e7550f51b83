// The graph editor's ease controls as data, without DOM: the preset select's
// option values (design.md 3.10), which one shows for an ease, the four
// numbers shown for it, and reading four typed numbers into a curve with a
// message that names the field and the allowed range.
// Invariants: `custom` shows for every curve (also one that equals a CSS
// preset's numbers: it is saved as numbers); a parsed curve is a valid ease.
// Cost: O(1).
import { CURVE_WHAT, EASE_PRESETS, curveRangeProblem, type Ease, type EaseCurve, type EasePreset } from '../../../anim';
import { handleCurve } from './view';

/** A value of the preset select: a preset, or `custom` for typed / dragged curves. */
export type PresetChoice = EasePreset | 'custom';

/** The select's option values, in order. */
export const PRESET_CHOICES: readonly PresetChoice[] = [...EASE_PRESETS, 'custom'];

/** The field names of the four numbers. */
export const CURVE_FIELDS = ['x1', 'y1', 'x2', 'y2'] as const;

/** The select value an ease shows as. */
export function presetChoice(e: Ease): PresetChoice {
  return typeof e === 'string' ? e : 'custom';
}

/** The four numbers shown for an ease (its handles), as text with at most 3 decimals. */
export function curveTexts(e: Ease): string[] {
  return handleCurve(e).map((v) => String(Math.round(v * 1000) / 1000));
}

/** A typed curve: the curve, or what is wrong and in which field (0-3). */
export type ParsedCurve = { ok: true; curve: EaseCurve } | { ok: false; field: number; message: string };

/** Reads four typed numbers as a cubic-bezier curve (x in [0, 1], y in [-1, 2]). */
export function parseCurve(texts: readonly string[]): ParsedCurve {
  const values: number[] = [];
  for (let i = 0; i < 4; i++) {
    const text = (texts[i] ?? '').trim();
    const v = text === '' ? NaN : Number(text);
    if (!Number.isFinite(v)) {
      return { ok: false, field: i, message: `${CURVE_FIELDS[i]}: "${text}" is not a number; the curve is ${CURVE_WHAT}` };
    }
    values.push(v);
  }
  const problem = curveRangeProblem(values);
  if (problem !== null) {
    const field = CURVE_FIELDS.findIndex((_, i) => !(values[i] >= (i % 2 === 0 ? 0 : -1) && values[i] <= (i % 2 === 0 ? 1 : 2)));
    return { ok: false, field, message: `${problem.replace(/ \(element \d\)/, '')}; the curve is ${CURVE_WHAT}` };
  }
  return { ok: true, curve: [values[0], values[1], values[2], values[3]] };
}
