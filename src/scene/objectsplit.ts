// Splits scene text, as it arrives in chunks, into the elements of its root
// "objects" array (each handed over as its own text the moment its closing
// brace arrives) and the rest of the file (`root()`: the text with that array
// emptied, `"objects":[]`), so a parser can work on the objects while the
// rest is still downloading. Counts every ':' and notes any backslash on the
// way (packscene.ts finds repeated keys with them).
// Invariants: the pieces are exactly the source text (elements and root
// together hold every character but the whitespace and commas between
// elements, which are checked here: only JSON whitespace, one comma between
// two elements, none after the last); an element starts with "{"; anything
// else (an element that is not an object, a second "objects" array at the
// root, an array that never closes) marks the split failed, and root() is
// then null. It only splits: whether each piece is JSON is JSON.parse's call.
// Cost: one pass over the text, O(text) (inside an element, runs of numbers
// are skipped by a native regex scan to the next quote, brace, bracket or
// colon); no copy but the pieces.

const QUOTE = 0x22, BACKSLASH = 0x5c, COLON = 0x3a, COMMA = 0x2c;
const OPEN_BRACE = 0x7b, CLOSE_BRACE = 0x7d, OPEN_BRACKET = 0x5b, CLOSE_BRACKET = 0x5d;
/** The characters that matter inside an element outside its strings (test() with lastIndex: no match array). */
const STRUCTURE = /["{}[\]:]/g;
/** Where the split is: before the objects array, inside it, after it. */
const BEFORE = 0, IN = 1, AFTER = 2;
/** Inside the array at its own depth: next comes an element or "]", an element, or "," or "]". */
const FIRST = 0, NEXT = 1, SEPARATOR = 2;

/** Receives each element of the root's "objects" array, in order. */
export type ElementSink = (text: string) => void;

/** Feeds on chunks of scene text; see the header. */
export class ObjectSplitter {
  /** Every ':' in the text so far (in strings too). */
  colons = 0;
  /** Whether the text so far holds a backslash (so a string may hold an escape). */
  backslash = false;
  /** Set when the text cannot be split as the header says. */
  failed = false;
  private depth = 0;
  private inString = false;
  private escaped = false;
  private state = BEFORE;
  private expect = FIRST;
  private started = false;
  /** The last significant character outside strings at the root's own depth, and the last string there. */
  private lastSignificant = 0;
  private lastString = '';
  private stringParts: string[] = [];
  private stringStart = 0;
  private readonly prefix: string[] = [];
  private readonly suffix: string[] = [];
  private element: string[] = [];

  constructor(private readonly sink: ElementSink) {}

  /** Takes the next chunk (a leading byte-order mark of the first one is dropped, as a decoder would). */
  push(chunk: string): void {
    if (this.failed) return;
    if (!this.started) {
      this.started = true;
      if (chunk.charCodeAt(0) === 0xfeff) chunk = chunk.slice(1);
    }
    let seg = 0; // where this chunk's part of the current piece starts
    for (let i = 0; i < chunk.length; i++) {
      if (this.depth > 2 && !this.inString) {
        // Inside an element, outside strings, only these characters matter: jump over number runs.
        STRUCTURE.lastIndex = i;
        if (!STRUCTURE.test(chunk)) break;
        i = STRUCTURE.lastIndex - 1;
      }
      const c = chunk.charCodeAt(i);
      if (this.inString) {
        if (this.escaped) this.escaped = false;
        else if (c === BACKSLASH) this.escaped = this.backslash = true;
        else if (c === QUOTE) {
          this.inString = false;
          if (this.depth === 1) this.closeString(chunk, i);
        } else if (c === COLON) this.colons++;
        continue;
      }
      if (this.depth === 2 && this.state === IN) {
        if (c === 0x20 || c === 0x0a || c === 0x0d || c === 0x09) continue;
        if (c === COMMA && this.expect === SEPARATOR) this.expect = NEXT;
        else if (c === OPEN_BRACE && this.expect !== SEPARATOR) {
          this.depth = 3;
          seg = i;
        } else if (c === CLOSE_BRACKET && this.expect !== NEXT) {
          this.depth = 1;
          this.state = AFTER;
          this.lastSignificant = c;
          seg = i;
        } else return this.fail();
        continue;
      }
      if (c === QUOTE) {
        this.inString = true;
        if (this.depth === 1) {
          this.stringParts = [];
          this.stringStart = i + 1;
        }
      } else if (c === COLON) {
        this.colons++;
        if (this.depth === 1) this.lastSignificant = c;
      } else if (c === OPEN_BRACE || c === OPEN_BRACKET) {
        if (this.depth === 1 && c === OPEN_BRACKET && this.lastSignificant === COLON && this.lastString === 'objects') {
          if (this.state !== BEFORE) return this.fail();
          this.prefix.push(chunk.slice(seg, i + 1));
          this.state = IN;
          this.expect = FIRST;
        } else if (this.depth === 1) this.lastSignificant = c;
        this.depth++;
      } else if (c === CLOSE_BRACE || c === CLOSE_BRACKET) {
        this.depth--;
        if (this.depth === 2 && this.state === IN) {
          this.element.push(chunk.slice(seg, i + 1));
          const text = this.element.length === 1 ? this.element[0] : this.element.join('');
          this.element = [];
          this.expect = SEPARATOR;
          this.sink(text);
          if (this.failed) return;
        } else if (this.depth === 1) this.lastSignificant = c;
      } else if (this.depth === 1 && c > 0x20) this.lastSignificant = c;
    }
    if (this.inString && this.depth === 1) {
      this.stringParts.push(chunk.slice(this.stringStart));
      this.stringStart = 0;
    }
    if (this.state === BEFORE) this.prefix.push(seg === 0 ? chunk : chunk.slice(seg));
    else if (this.state === AFTER) this.suffix.push(seg === 0 ? chunk : chunk.slice(seg));
    else if (this.depth > 2) this.element.push(seg === 0 ? chunk : chunk.slice(seg));
  }

  /** Marks the split failed (the sink may call it too, to stop the split). */
  fail(): void {
    this.failed = true;
  }

  /** The text without the objects' elements (`"objects":[]`), or null when the split failed or is not complete. */
  root(): string | null {
    if (this.failed || this.state !== AFTER || this.inString) return null;
    return this.prefix.join('') + this.suffix.join('');
  }

  private closeString(chunk: string, i: number): void {
    const tail = chunk.slice(this.stringStart, i);
    this.lastString = this.stringParts.length === 0 ? tail : this.stringParts.join('') + tail;
    this.lastSignificant = QUOTE;
  }
}
