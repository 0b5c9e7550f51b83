// The few DOM members the XML importer reads, so that one code path serves
// the page's DOMParser and @xmldom/xmldom in Node (the caller picks the parser
// and passes it in; io itself touches no DOM global). Also the walk over a
// parsed tree: child elements, leaf text, numbers, with error paths such as
// `scene.object[2].data.matrix`.
// Invariants: element names compare case-insensitively (the framework's
// reflection parser does). Cost: O(children) per lookup.
import { InputError } from './notes';

/** A DOM node as both parsers give it. */
export interface XmlNode {
  nodeType: number;
  nodeName: string;
  textContent: string | null;
  childNodes: ArrayLike<XmlNode>;
  getAttribute?(name: string): string | null;
}

/** Parses XML text into a tree (DOMParser.parseFromString(text, 'application/xml') or xmldom's); may throw. */
export type XmlParse = (text: string) => { documentElement: XmlNode | null };

const ELEMENT = 1;
const TEXT = 3;
const CDATA = 4;

/** An element with its path for messages. */
export interface Located {
  node: XmlNode;
  path: string;
}

/** Child elements with paths `parent.tag[i]` (i counts same-named siblings). */
export function children(parent: Located): Located[] {
  const counts = new Map<string, number>();
  const out: Located[] = [];
  const list = parent.node.childNodes;
  for (let i = 0; i < list.length; i++) {
    const n = list[i];
    if (n.nodeType !== ELEMENT) continue;
    const tag = n.nodeName;
    const k = counts.get(tag.toLowerCase()) ?? 0;
    counts.set(tag.toLowerCase(), k + 1);
    out.push({ node: n, path: `${parent.path}.${tag}[${k}]` });
  }
  return out;
}

/** The lower-case tag name. */
export function tag(e: Located): string {
  return e.node.nodeName.toLowerCase();
}

/** The element's text as the framework reads it: the first child's text, verbatim (no trimming). */
export function text(e: Located): string {
  const first = e.node.childNodes[0];
  if (!first) return '';
  if (first.nodeType === TEXT || first.nodeType === CDATA) return first.textContent ?? '';
  return '';
}

/** Whitespace-separated numbers; throws InputError unless there are `count` of them (any count when count is 0). */
export function numbers(file: string, e: Located, count: number): number[] {
  const words = text(e).trim().split(/\s+/).filter((w) => w.length > 0);
  const values = words.map(Number);
  const bad = words.findIndex((w, i) => !Number.isFinite(values[i]));
  if (bad >= 0) throw new InputError(file, e.path, `"${words[bad]}" is not a number`);
  if (count > 0 && values.length !== count) throw new InputError(file, e.path, `expected ${count} numbers, got ${values.length}`);
  return values;
}

/** The attribute's value or null. */
export function attribute(e: Located, name: string): string | null {
  return e.node.getAttribute?.(name) ?? null;
}

/** Parses text with the given parser into the root element; malformed XML throws InputError. */
export function parseRoot(file: string, source: string, parse: XmlParse): Located {
  let root: XmlNode | null;
  try {
    root = parse(source.replace(/^\uFEFF/, '')).documentElement;
  } catch (e) {
    throw new InputError(file, '(root)', `malformed XML: ${firstLine(e)}`);
  }
  if (!root) throw new InputError(file, '(root)', 'malformed XML: no root element');
  const error = root.nodeName === 'parsererror' ? root : findParserError(root);
  if (error) throw new InputError(file, '(root)', `malformed XML: ${(error.textContent ?? '').trim().split('\n')[0]}`);
  return { node: root, path: root.nodeName };
}

function findParserError(root: XmlNode): XmlNode | null {
  const list = root.childNodes;
  for (let i = 0; i < list.length; i++) if (list[i].nodeName === 'parsererror') return list[i];
  return null;
}

function firstLine(e: unknown): string {
  const message = e instanceof Error ? e.message : String(e);
  return message.trim().split('\n')[0];
}
