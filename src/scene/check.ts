// Field readers for validation: each reads one JSON value, returns it typed
// when it is right, and otherwise records one error in words a user
// understands, at the value's JSON path. Readers never throw.
// Invariants: a reader records at most one error per value it reads; messages
// follow two shapes, "missing; expected X" and "expected X, got Y".
// Cost: proportional to the value read.
import { type Json, type JsonObject, type PathStep, describeType, formatPath } from './json';

/** One problem found in a scene file, at a JSON path such as `objects[2].matrix`. */
export interface SceneError {
  path: string;
  message: string;
}

/** What a matrix must be. */
export const MATRIX = '16 finite numbers';
/** What a colour must be. */
export const COLOR = 'a colour of 3 numbers between 0 and 1';

/** Collects errors; the readers below report through it. */
export class Checker {
  readonly errors: SceneError[] = [];

  /** Records a problem at `path`. */
  add(path: readonly PathStep[], message: string): void {
    this.errors.push({ path: formatPath(path), message });
  }

  /** Records "expected X, got Y" (or "missing; expected X" when v is undefined). */
  expected(path: readonly PathStep[], what: string, v: Json | undefined): undefined {
    this.add(path, v === undefined ? `missing; expected ${what}` : `expected ${what}, got ${describeType(v)}`);
    return undefined;
  }

  /** An object, or undefined (error recorded). */
  object(v: Json | undefined, path: readonly PathStep[]): JsonObject | undefined {
    return v instanceof Map ? v : this.expected(path, 'an object', v);
  }

  /** An array, or undefined. */
  array(v: Json | undefined, path: readonly PathStep[], what = 'an array'): Json[] | undefined {
    return Array.isArray(v) ? v : this.expected(path, what, v);
  }

  /** A string, or undefined. */
  string(v: Json | undefined, path: readonly PathStep[], what = 'a string'): string | undefined {
    return typeof v === 'string' ? v : this.expected(path, what, v);
  }

  /** A non-empty string, or undefined. */
  name(v: Json | undefined, path: readonly PathStep[]): string | undefined {
    const what = 'a non-empty string';
    return typeof v === 'string' && v.length > 0 ? v : this.expected(path, what, v);
  }

  /** A string or null (undefined for a wrong value); missing values give `fallback` when defined. */
  nullableName(v: Json | undefined, path: readonly PathStep[], fallback?: null): string | null | undefined {
    if (v === undefined && fallback === null) return null;
    if (v === null || (typeof v === 'string' && v.length > 0)) return v;
    return this.expected(path, 'a non-empty string or null', v);
  }

  /** A finite number passing `ok`, or undefined; `what` describes the rule. */
  number(v: Json | undefined, path: readonly PathStep[], what: string, ok: (x: number) => boolean): number | undefined {
    return typeof v === 'number' && Number.isFinite(v) && ok(v) ? v : this.expected(path, what, v);
  }

  /** An integer, or undefined. */
  integer(v: Json | undefined, path: readonly PathStep[], what = 'an integer frame'): number | undefined {
    return this.number(v, path, what, Number.isInteger);
  }

  /** One of `options` (strings), or undefined. */
  choice<T extends string>(v: Json | undefined, path: readonly PathStep[], kind: string, options: readonly T[]): T | undefined {
    if (typeof v === 'string' && (options as readonly string[]).includes(v)) return v as T;
    const list = `one of ${options.join(', ')}`;
    if (typeof v === 'string') this.add(path, `unknown ${kind} "${v}"; expected ${list}`);
    else this.expected(path, list, v);
    return undefined;
  }

  /** 16 finite numbers with last row 0 0 0 1 (an affine transform), or undefined. */
  matrix(v: Json | undefined, path: readonly PathStep[]): Float64Array | undefined {
    const values = this.numbers(v, path, MATRIX, 16);
    if (!values) return undefined;
    if (values[3] !== 0 || values[7] !== 0 || values[11] !== 0 || values[15] !== 1) {
      const row = [values[3], values[7], values[11], values[15]].join(', ');
      this.add(path, `the last row (elements 3, 7, 11, 15) must be 0, 0, 0, 1 for an affine transform, got ${row}`);
      return undefined;
    }
    return Float64Array.from(values);
  }

  /** Three finite numbers, or undefined. */
  vec3(v: Json | undefined, path: readonly PathStep[]): [number, number, number] | undefined {
    const values = this.numbers(v, path, '3 finite numbers', 3);
    return values ? [values[0], values[1], values[2]] : undefined;
  }

  /** Three numbers in [0, 1], or undefined. */
  color(v: Json | undefined, path: readonly PathStep[]): [number, number, number] | undefined {
    const values = this.numbers(v, path, COLOR, 3);
    if (!values) return undefined;
    const bad = values.findIndex((x) => x < 0 || x > 1);
    if (bad >= 0) return this.fail(path, `expected ${COLOR}, element ${bad} is ${values[bad]}`);
    return [values[0], values[1], values[2]];
  }

  /**
   * Reports every key of `obj` not in `allowed`, suggesting a near spelling;
   * keys in `newer` (fields of scene file version 2 read in a version 1 file)
   * are reported as needing version 2.
   */
  knownKeys(obj: JsonObject, path: readonly PathStep[], allowed: readonly string[], newer: readonly string[] = []): void {
    for (const key of obj.keys()) {
      if (allowed.includes(key)) continue;
      if (newer.includes(key)) {
        this.add([...path, key], 'a version 2 field, but the file says "version": 1; set "version": 2 to use it');
        continue;
      }
      const near = allowed.find((a) => editDistance(a.toLowerCase(), key.toLowerCase()) <= 2);
      const hint = near ? `did you mean "${near}"?` : `expected one of ${allowed.join(', ')}`;
      this.add([...path, key], `unknown field; ${hint}`);
    }
  }

  /** `count` finite numbers, or undefined; `what` describes the whole value. */
  numbers(v: Json | undefined, path: readonly PathStep[], what: string, count: number): number[] | undefined {
    if (!Array.isArray(v)) return this.expected(path, what, v);
    if (v.length !== count) return this.fail(path, `expected ${what}, got ${v.length}`);
    const bad = v.findIndex((x) => typeof x !== 'number' || !Number.isFinite(x));
    if (bad >= 0) return this.fail(path, `expected ${what}, element ${bad} is ${describeType(v[bad])}`);
    return v as number[];
  }

  private fail(path: readonly PathStep[], message: string): undefined {
    this.add(path, message);
    return undefined;
  }
}

/** Levenshtein distance of two short strings. */
function editDistance(a: string, b: string): number {
  let prev = Array.from({ length: b.length + 1 }, (_, j) => j);
  for (let i = 1; i <= a.length; i++) {
    const row = [i];
    for (let j = 1; j <= b.length; j++) {
      row[j] = Math.min(prev[j] + 1, row[j - 1] + 1, prev[j - 1] + (a[i - 1] === b[j - 1] ? 0 : 1));
    }
    prev = row;
  }
  return prev[b.length];
}
