// The convert command (design.md 3.7, docs/convert.md): IN -> OUT between
// Inbetween scenes (.json), glTF 2.0 (.gltf, .glb) and, for IN only, the
// course framework's scene XML (.xml).
//   npm run --silent convert -- IN OUT [--fps N] [--report FILE]
// Reads the files IN names (a .gltf's buffers and images beside it; an XML's
// OBJ files from the folder holding data/, then the XML's folder), converts
// through src/io, writes OUT (a .gltf with its .bin beside it), prints one
// note per line on stderr and, with --report, writes the fidelity report.
// Exit codes: 0 OUT written (notes or not); 2 invalid input or usage
// (`FILE: json.path: problem` lines); 1 an I/O error (cannot read or write).
// Cost: one import and one export.
import { readFileSync, writeFileSync, existsSync, statSync } from 'node:fs';
import { basename, dirname, join, resolve, sep } from 'node:path';
import { pathToFileURL } from 'node:url';
import { DOMParser } from '@xmldom/xmldom';
import { type InputFile, type Note, exportGlb, exportGltf, formatNote, importFiles } from '../io';
import type { XmlNode } from '../io';
import { serializeScene } from '../scene';

/** Where the command reads and writes; injectable for tests. */
export interface ConvertIO {
  stdout(text: string): void;
  stderr(text: string): void;
  readFile(path: string): Uint8Array;
  exists(path: string): boolean;
  writeFile(path: string, data: Uint8Array | string): void;
}

/** The process's streams and the file system. */
export const nodeIO: ConvertIO = {
  stdout: (text) => void process.stdout.write(text),
  stderr: (text) => void process.stderr.write(text),
  readFile: (path) => new Uint8Array(readFileSync(path)),
  exists: (path) => existsSync(path) && statSync(path).isFile(),
  writeFile: (path, data) => writeFileSync(path, data),
};

/** The usage text. */
export const USAGE = [
  'usage: npm run --silent convert -- IN OUT [--fps N] [--report FILE]',
  '',
  '  IN             .json (Inbetween), .gltf or .glb (glTF 2.0), .xml (course framework scene)',
  '  OUT            .json, .gltf (with OUT.bin beside it) or .glb',
  '  --fps N        frame rate for a glTF input (default: the smallest of 24, 25, 30, 50, 60 that fits)',
  '  --report FILE  write the fidelity report as JSON',
  '  --help         show this text',
].join('\n');

interface Options { input: string; output: string; fps?: number; report?: string }

/** Parses the arguments; a string is a usage error. */
export function parseConvertArgs(argv: readonly string[]): Options | string | 'help' {
  const positional: string[] = [];
  const o: Partial<Options> = {};
  for (let i = 0; i < argv.length; i++) {
    let arg = argv[i];
    if (arg === '--') { positional.push(...argv.slice(i + 1)); break; }
    if (arg === '--help' || arg === '-h') return 'help';
    if (!arg.startsWith('--')) { positional.push(arg); continue; }
    let value: string | undefined;
    const eq = arg.indexOf('=');
    if (eq >= 0) { value = arg.slice(eq + 1); arg = arg.slice(0, eq); } else value = argv[++i];
    if (value === undefined) return `${arg} needs a value`;
    if (arg === '--fps') {
      const fps = Number(value);
      if (!(Number.isFinite(fps) && fps > 0)) return `--fps: expected a positive number, got "${value}"`;
      o.fps = fps;
    } else if (arg === '--report') o.report = value;
    else return `unknown option ${arg}`;
  }
  if (positional.length !== 2) return `expected IN and OUT, got ${positional.length} file name(s)`;
  [o.input, o.output] = positional;
  if (!/\.(json|gltf|glb|xml)$/i.test(o.input)) return `IN must end in .json, .gltf, .glb or .xml: ${o.input}`;
  if (!/\.(json|gltf|glb)$/i.test(o.output)) return `OUT must end in .json, .gltf or .glb: ${o.output}`;
  return o as Options;
}

/** XML through xmldom; errors (not warnings) throw. */
export function parseXmlNode(text: string): { documentElement: XmlNode | null } {
  const parser = new DOMParser({ onError: (level: string, message: string) => { if (level !== 'warning') throw new Error(message); } });
  return parser.parseFromString(text, 'application/xml') as unknown as { documentElement: XmlNode | null };
}

/** Runs the command and returns the exit code. */
export async function main(argv: readonly string[], io: ConvertIO = nodeIO): Promise<number> {
  const o = parseConvertArgs(argv);
  if (o === 'help') { io.stdout(`${USAGE}\n`); return 0; }
  if (typeof o === 'string') { io.stderr(`convert: ${o}\n${USAGE}\n`); return 2; }
  let files: InputFile[];
  try {
    files = readInputs(o.input, io);
  } catch (e) {
    io.stderr(`convert: cannot read ${o.input}: ${describe(e)}\n`);
    return 1;
  }
  const result = await importFiles(files, { fps: o.fps, parseXml: parseXmlNode });
  if (!result.ok) {
    io.stderr(result.errors.map((l) => `${l}\n`).join(''));
    return 2;
  }
  const notes: Note[] = [...result.notes];
  try {
    if (/\.json$/i.test(o.output)) io.writeFile(o.output, serializeScene(result.scene));
    else if (/\.glb$/i.test(o.output)) {
      const out = await exportGlb(result.scene);
      notes.push(...out.notes);
      io.writeFile(o.output, out.bytes);
    } else {
      const base = basename(o.output).replace(/\.gltf$/i, '');
      const out = await exportGltf(result.scene, base);
      notes.push(...out.notes);
      io.writeFile(o.output, out.json);
      for (const [uri, bytes] of Object.entries(out.resources)) io.writeFile(join(dirname(o.output), uri), bytes);
    }
    if (o.report) io.writeFile(o.report, `${JSON.stringify({ source: o.input, target: o.output, notes }, null, 2)}\n`);
  } catch (e) {
    io.stderr(`convert: cannot write ${o.output}: ${describe(e)}\n`);
    return 1;
  }
  io.stderr(notes.map((n) => `${formatNote(n)}\n`).join(''));
  return 0;
}

/** The main file plus the files it names that exist (a missing one is reported by the importer). */
function readInputs(input: string, io: ConvertIO): InputFile[] {
  const main = io.readFile(input);
  const files: InputFile[] = [{ name: input, bytes: main }];
  const dir = dirname(input);
  if (/\.gltf$/i.test(input)) {
    for (const uri of gltfUris(main)) {
      const path = join(dir, decodeURIComponent(uri));
      if (io.exists(path)) files.push({ name: uri, bytes: io.readFile(path) });
    }
  } else if (/\.xml$/i.test(input)) {
    const roots = [frameworkRoot(input), dir].filter((r): r is string => r !== null);
    for (const path of xmlFiles(main)) {
      const found = roots.map((r) => join(r, path)).find((p) => io.exists(p));
      if (found) files.push({ name: path, bytes: io.readFile(found) });
    }
  }
  return files;
}

/** Relative URIs of a .gltf's buffers and images (an unparsable file yields none; the importer reports it). */
function gltfUris(bytes: Uint8Array): string[] {
  try {
    const json = JSON.parse(new TextDecoder().decode(bytes).replace(/^\uFEFF/, '')) as { buffers?: { uri?: unknown }[]; images?: { uri?: unknown }[] };
    return [...(json.buffers ?? []), ...(json.images ?? [])].map((x) => x?.uri).filter((u): u is string => typeof u === 'string' && !u.startsWith('data:'));
  } catch {
    return [];
  }
}

/** Paths in an XML's <file> elements. */
function xmlFiles(bytes: Uint8Array): string[] {
  const text = new TextDecoder().decode(bytes);
  return [...text.matchAll(/<file>\s*([^<]*?)\s*<\/file>/gi)].map((m) => m[1]).filter((p) => !p.endsWith('/'));
}

/** The folder that holds the `data` folder the XML lies in (the framework's working directory), or null. */
function frameworkRoot(xml: string): string | null {
  for (const path of [xml, resolve(xml)]) {
    const parts = path.split(/[\\/]/);
    const i = parts.lastIndexOf('data', parts.length - 2);
    if (i === 0) return '.';
    if (i > 0) return parts.slice(0, i).join(sep) || sep;
  }
  return null;
}

function describe(e: unknown): string {
  const code = (e as { code?: string }).code;
  if (code === 'ENOENT') return 'no such file or directory';
  if (code === 'EISDIR') return 'it is a directory';
  if (code === 'EACCES' || code === 'EPERM') return 'permission denied';
  return e instanceof Error ? e.message : String(e);
}

if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  process.exitCode = await main(process.argv.slice(2));
}
