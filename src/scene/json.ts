// A strict JSON (RFC 8259) reader for scene files. Unlike JSON.parse it
// reports the line and column of a syntax error in words, collects duplicate
// keys, and returns objects as Maps, so keys such as "__proto__" or
// "constructor" are plain data that can never reach a prototype.
// Invariants: accepts exactly the JSON grammar (plus one leading byte-order
// mark); numbers convert with Number(), so values equal JSON.parse's.
// Cost: one pass over the text, O(length); recursion depth is capped.

/** A parsed JSON value; objects are Maps in source order. */
export type Json = null | boolean | number | string | Json[] | JsonObject;
/** A JSON object: keys in source order (a repeated key keeps its last value). */
export type JsonObject = Map<string, Json>;
/** One step of a path into a JSON document: a key or an array index. */
export type PathStep = string | number;

/** A key that appeared twice in one object. */
export interface DuplicateKey {
  path: PathStep[];
  key: string;
}

/** Result of {@link readJson}. */
export type JsonResult =
  | { ok: true; value: Json; duplicates: DuplicateKey[] }
  | { ok: false; line: number; column: number; message: string };

const MAX_DEPTH = 512;

class SyntaxFault {
  constructor(readonly pos: number, readonly message: string) {}
}

class Reader {
  pos = 0;
  depth = 0;
  readonly path: PathStep[] = [];
  readonly duplicates: DuplicateKey[] = [];
  constructor(readonly text: string) {}

  fail(message: string, pos = this.pos): never {
    throw new SyntaxFault(pos, message);
  }

  found(): string {
    if (this.pos >= this.text.length) return 'the end of the file';
    const c = this.text.codePointAt(this.pos) ?? 0;
    return c < 0x20 ? `a control character (U+${c.toString(16).toUpperCase().padStart(4, '0')})` : `"${String.fromCodePoint(c)}"`;
  }

  skipSpace(): void {
    const t = this.text;
    let p = this.pos;
    for (;;) {
      const c = t.charCodeAt(p);
      if (c === 0x20 || c === 0x0a || c === 0x0d || c === 0x09) p++;
      else break;
    }
    this.pos = p;
  }

  value(): Json {
    this.skipSpace();
    const c = this.text[this.pos];
    if (c === '{') return this.object();
    if (c === '[') return this.array();
    if (c === '"') return this.string();
    if (c === '-' || (c >= '0' && c <= '9')) return this.number();
    if (this.text.startsWith('true', this.pos)) return this.word(4, true);
    if (this.text.startsWith('false', this.pos)) return this.word(5, false);
    if (this.text.startsWith('null', this.pos)) return this.word(4, null);
    return this.fail(`expected a value, found ${this.found()}`);
  }

  word<T>(length: number, v: T): T {
    this.pos += length;
    return v;
  }

  enter(): void {
    if (++this.depth > MAX_DEPTH) this.fail(`nested more than ${MAX_DEPTH} levels deep`);
    this.pos++;
  }

  object(): JsonObject {
    this.enter();
    const map: JsonObject = new Map();
    this.skipSpace();
    if (this.text[this.pos] === '}') return this.close(map);
    for (;;) {
      this.skipSpace();
      if (this.text[this.pos] !== '"') this.fail(`expected a property name in double quotes, found ${this.found()}`);
      const key = this.string();
      this.skipSpace();
      if (this.text[this.pos] !== ':') this.fail(`expected ":" after the property name "${key}", found ${this.found()}`);
      this.pos++;
      if (map.has(key)) this.duplicates.push({ path: this.path.slice(), key });
      this.path.push(key);
      map.set(key, this.value());
      this.path.pop();
      this.skipSpace();
      const c = this.text[this.pos];
      if (c === '}') return this.close(map);
      if (c !== ',') this.fail(`expected "," or "}" after a property value, found ${this.found()}`);
      this.pos++;
    }
  }

  array(): Json[] {
    this.enter();
    const list: Json[] = [];
    this.skipSpace();
    if (this.text[this.pos] === ']') return this.close(list);
    for (;;) {
      this.path.push(list.length);
      list.push(this.value());
      this.path.pop();
      this.skipSpace();
      const c = this.text[this.pos];
      if (c === ']') return this.close(list);
      if (c !== ',') this.fail(`expected "," or "]" after an array element, found ${this.found()}`);
      this.pos++;
    }
  }

  close<T>(v: T): T {
    this.depth--;
    this.pos++;
    return v;
  }

  number(): number {
    const t = this.text;
    const start = this.pos;
    let p = start;
    if (t[p] === '-') p++;
    if (t[p] === '0') p++;
    else if (t[p] >= '1' && t[p] <= '9') p = digits(t, p);
    else this.fail('expected a digit in the number', p);
    if (t[p] === '.') {
      if (!(t[p + 1] >= '0' && t[p + 1] <= '9')) this.fail('expected a digit after the decimal point', p + 1);
      p = digits(t, p + 1);
    }
    if (t[p] === 'e' || t[p] === 'E') {
      p++;
      if (t[p] === '+' || t[p] === '-') p++;
      if (!(t[p] >= '0' && t[p] <= '9')) this.fail('expected a digit in the exponent', p);
      p = digits(t, p);
    }
    this.pos = p;
    return Number(t.slice(start, p));
  }

  string(): string {
    const t = this.text;
    const start = ++this.pos;
    let p = start;
    for (;;) {
      const c = t.charCodeAt(p);
      if (c === 0x22) break;
      if (c === 0x5c || c < 0x20 || Number.isNaN(c)) return this.escapedString(start, p);
      p++;
    }
    this.pos = p + 1;
    return t.slice(start, p);
  }

  escapedString(start: number, from: number): string {
    const t = this.text;
    let out = t.slice(start, from);
    let p = from;
    for (;;) {
      if (p >= t.length) this.fail('unterminated string (missing the closing ")', start - 1);
      const c = t.charCodeAt(p);
      if (c === 0x22) break;
      if (c < 0x20) {
        this.pos = p;
        this.fail(`${this.found()} inside a string (write it as an escape such as \\n)`);
      }
      if (c !== 0x5c) {
        out += t[p++];
        continue;
      }
      const e = t[p + 1];
      const simple = ESCAPES[e];
      if (simple !== undefined) {
        out += simple;
        p += 2;
      } else if (e === 'u' && /^[0-9a-fA-F]{4}$/.test(t.slice(p + 2, p + 6))) {
        out += String.fromCharCode(parseInt(t.slice(p + 2, p + 6), 16));
        p += 6;
      } else this.fail(`invalid escape sequence in a string`, p);
    }
    this.pos = p + 1;
    return out;
  }
}

const ESCAPES: Record<string, string> = Object.assign(Object.create(null) as Record<string, string>, {
  '"': '"', '\\': '\\', '/': '/', b: '\b', f: '\f', n: '\n', r: '\r', t: '\t',
});

function digits(t: string, p: number): number {
  while (t[p] >= '0' && t[p] <= '9') p++;
  return p;
}

/** The 1-based line and column of a UTF-16 offset in text. */
export function lineColumn(text: string, pos: number): { line: number; column: number } {
  let line = 1;
  let lineStart = 0;
  for (let i = 0; i < pos && i < text.length; i++) {
    if (text.charCodeAt(i) === 0x0a) {
      line++;
      lineStart = i + 1;
    }
  }
  return { line, column: pos - lineStart + 1 };
}

/** Reads one JSON document; never throws. */
export function readJson(text: string): JsonResult {
  const reader = new Reader(text);
  if (text.charCodeAt(0) === 0xfeff) reader.pos = 1;
  try {
    const value = reader.value();
    reader.skipSpace();
    if (reader.pos < text.length) reader.fail(`unexpected ${reader.found()} after the end of the JSON value`);
    return { ok: true, value, duplicates: reader.duplicates };
  } catch (e) {
    if (!(e instanceof SyntaxFault)) throw e;
    return { ok: false, ...lineColumn(text, e.pos), message: e.message };
  }
}

const IDENTIFIER = /^[A-Za-z_$][A-Za-z0-9_$]*$/;

/** Formats a path as `objects[2].keyframes[1].matrix`; the empty path is `(root)`. */
export function formatPath(path: readonly PathStep[]): string {
  let out = '';
  for (const step of path) {
    if (typeof step === 'number') out += `[${step}]`;
    else if (IDENTIFIER.test(step)) out += out === '' ? step : `.${step}`;
    else out += `[${JSON.stringify(step)}]`;
  }
  return out === '' ? '(root)' : out;
}

/** Describes a JSON value's type for a message: "a string", "an array", "null". */
export function describeType(v: Json | undefined): string {
  if (v === undefined) return 'nothing';
  if (v === null) return 'null';
  if (Array.isArray(v)) return 'an array';
  if (v instanceof Map) return 'an object';
  if (typeof v === 'boolean') return `${v}`;
  if (typeof v === 'string') return v === '' ? 'an empty string' : 'a string';
  return Number.isFinite(v) ? `the number ${v}` : 'a number too large to represent';
}
