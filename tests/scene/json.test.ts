// The scene JSON reader agrees with JSON.parse on values and on validity,
// locates syntax errors by line and column, and keeps keys as Map data.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { type Json, formatPath, lineColumn, readJson } from '../../src/scene/json';

function plain(v: Json): unknown {
  if (Array.isArray(v)) return v.map(plain);
  if (v instanceof Map) return Object.fromEntries([...v].map(([k, x]) => [k, plain(x)]));
  return v;
}

function jsonParses(text: string): boolean {
  try {
    JSON.parse(text);
    return true;
  } catch {
    return false;
  }
}

describe('readJson', () => {
  it('reads what JSON.parse reads, to the same values', () => {
    fc.assert(fc.property(fc.json({ depthSize: 'medium' }), (text) => {
      const r = readJson(text);
      expect(r.ok).toBe(true);
      if (r.ok) expect(plain(r.value)).toEqual(JSON.parse(text));
    }), { numRuns: 300 });
  });

  it('accepts exactly the texts JSON.parse accepts (random edits of JSON)', () => {
    const edited = fc.tuple(fc.json(), fc.nat(), fc.constantFrom('', ',', '"', '}', ']', ':', '\\', '0', '-', 'e', '.', ' ', '\u0001', 'tru'))
      .map(([text, at, insert]) => {
        const i = text.length === 0 ? 0 : at % text.length;
        return text.slice(0, i) + insert + text.slice(i + (at % 2));
      });
    fc.assert(fc.property(edited, (text) => {
      expect(readJson(text).ok).toBe(jsonParses(text));
    }), { numRuns: 1000 });
  });

  it('accepts exactly the texts JSON.parse accepts (arbitrary strings)', () => {
    fc.assert(fc.property(fc.string({ maxLength: 12 }), (text) => {
      fc.pre(!text.startsWith('\ufeff'));
      expect(readJson(text).ok).toBe(jsonParses(text));
    }), { numRuns: 1000 });
  });

  it('decodes escapes and keeps -0 and big exponents like JSON.parse', () => {
    const text = '["a\\u00e9\\n\\"\\/\\ud83d\\ude00", -0, 1e308, 5e-324, 0.1]';
    const r = readJson(text);
    expect(r.ok && plain(r.value)).toEqual(JSON.parse(text));
    expect(r.ok && Object.is((r.value as number[])[1], -0)).toBe(true);
  });

  it('skips one leading byte-order mark', () => {
    expect(readJson('\ufeff{"a": 1}').ok).toBe(true);
  });

  it('reports line and column', () => {
    expect(readJson('{\n  "a": 1,\n  "b": tru\n}')).toEqual({ ok: false, line: 3, column: 8, message: 'expected a value, found "t"' });
    expect(readJson('[1, 2')).toEqual({ ok: false, line: 1, column: 6, message: 'expected "," or "]" after an array element, found the end of the file' });
    expect(readJson('"abc')).toEqual({ ok: false, line: 1, column: 1, message: 'unterminated string (missing the closing ")' });
    expect(readJson('"a\tb"')).toEqual({ ok: false, line: 1, column: 3, message: 'a control character (U+0009) inside a string (write it as an escape such as \\n)' });
    expect(readJson('01')).toEqual({ ok: false, line: 1, column: 2, message: 'unexpected "1" after the end of the JSON value' });
    expect(readJson('1.')).toEqual({ ok: false, line: 1, column: 3, message: 'expected a digit after the decimal point' });
    expect(readJson('"\\x"')).toEqual({ ok: false, line: 1, column: 2, message: 'invalid escape sequence in a string' });
  });

  it('caps nesting instead of overflowing the stack', () => {
    const r = readJson('['.repeat(100000));
    expect(r).toEqual({ ok: false, line: 1, column: 513, message: 'nested more than 512 levels deep' });
  });

  it('collects duplicate keys with their paths', () => {
    const r = readJson('{"a": [{"x": 1, "x": 2}], "a": 3}');
    expect(r.ok && r.duplicates).toEqual([{ path: ['a', 0], key: 'x' }, { path: [], key: 'a' }]);
  });

  it('keeps __proto__ as a key, never as a prototype', () => {
    const r = readJson('{"__proto__": {"polluted": true}}');
    expect(r.ok).toBe(true);
    if (r.ok && r.value instanceof Map) expect(r.value.get('__proto__')).toBeInstanceOf(Map);
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
  });

  it('formats paths and positions', () => {
    expect(formatPath([])).toBe('(root)');
    expect(formatPath(['objects', 2, 'keyframes', 1, 'matrix'])).toBe('objects[2].keyframes[1].matrix');
    expect(formatPath(['a b', 0, 'c-d'])).toBe('["a b"][0]["c-d"]');
    expect(lineColumn('ab\ncd\r\nef', 8)).toEqual({ line: 3, column: 2 });
  });
});
