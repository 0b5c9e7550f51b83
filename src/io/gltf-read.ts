// Reading a glTF 2.0 file (.gltf with its .bin and images, or .glb) into a
// glTF-Transform Document, after checking what glTF-Transform would trust
// blindly: the GLB header and chunks, that every buffer's file was given and
// is long enough, that buffer views and accessors stay inside their data,
// that node indices exist and the node graph is a forest (no cycles, one
// parent each). Problems become InputError (`FILE: json.path: problem`).
// Invariants: never returns a Document built from inconsistent data.
// Cost: O(file size): the JSON is parsed once here and once by glTF-Transform.
import { type JSONDocument, WebIO, type Document } from '@gltf-transform/core';
import { InputError, type NoteList } from './notes';

/** A file handed to the importer. */
export interface InputFile {
  name: string;
  bytes: Uint8Array;
}

/** The raw JSON (as parsed) and the Document built from it. */
export interface GltfRead {
  json: GltfJson;
  doc: Document;
}

/** The parts of the glTF JSON the importer reads directly. */
export interface GltfJson {
  asset?: { version?: unknown };
  nodes?: { name?: unknown; matrix?: unknown; children?: unknown; mesh?: unknown; camera?: unknown; skin?: unknown }[];
  buffers?: { uri?: unknown; byteLength?: unknown }[];
  bufferViews?: { buffer?: unknown; byteOffset?: unknown; byteLength?: unknown; byteStride?: unknown }[];
  accessors?: { bufferView?: unknown; byteOffset?: unknown; count?: unknown; type?: unknown; componentType?: unknown }[];
  images?: { uri?: unknown }[];
  extensionsUsed?: unknown;
  extensionsRequired?: unknown;
  [key: string]: unknown;
}

const GLB_MAGIC = 0x46546c67;
const CHUNK_JSON = 0x4e4f534a;
const CHUNK_BIN = 0x004e4942;

/** Reads `main` (.gltf or .glb); `others` supply .bin files and images by name. Throws InputError. */
export async function readGltf(main: InputFile, others: readonly InputFile[], notes: NoteList): Promise<GltfRead> {
  const isGlb = /\.glb$/i.test(main.name);
  const jsonDoc = isGlb ? splitGlb(main) : { json: parseJson(main, main.bytes), resources: {} };
  const json = jsonDoc.json as GltfJson;
  checkAsset(main.name, json);
  attachResources(main.name, json, jsonDoc.resources, others, notes);
  checkBuffers(main.name, json, jsonDoc.resources);
  checkNodes(main.name, json);
  const io = new WebIO().setLogger({ debug() {}, info() {}, warn() {}, error() {} });
  try {
    const doc = await io.readJSON({ json: jsonDoc.json, resources: jsonDoc.resources } as JSONDocument);
    return { json, doc };
  } catch (e) {
    throw new InputError(main.name, '(root)', `glTF-Transform could not read the file: ${e instanceof Error ? e.message : String(e)}`);
  }
}

function parseJson(file: InputFile, bytes: Uint8Array): JSONDocument['json'] {
  let text: string;
  try {
    text = new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch {
    throw new InputError(file.name, '(root)', 'not UTF-8 text (a .gltf file is JSON)');
  }
  try {
    const value: unknown = JSON.parse(text.replace(/^\uFEFF/, ''));
    if (typeof value !== 'object' || value === null || Array.isArray(value)) throw new Error('expected a JSON object');
    return value as JSONDocument['json'];
  } catch (e) {
    throw new InputError(file.name, '(root)', `not valid JSON: ${e instanceof Error ? e.message : String(e)}`);
  }
}

/** Splits a GLB into its JSON and binary chunk, checking the header. */
function splitGlb(file: InputFile): { json: JSONDocument['json']; resources: Record<string, Uint8Array> } {
  const b = file.bytes;
  const fail = (problem: string) => new InputError(file.name, '(root)', problem);
  if (b.byteLength < 12) throw fail(`truncated GLB: ${b.byteLength} bytes, shorter than the 12-byte header`);
  const view = new DataView(b.buffer, b.byteOffset, b.byteLength);
  if (view.getUint32(0, true) !== GLB_MAGIC) {
    const head = Array.from(b.subarray(0, 4), (c) => (c >= 32 && c < 127 ? String.fromCharCode(c) : '?')).join('');
    throw fail(`not a GLB file: it starts with "${head}", expected "glTF"`);
  }
  const version = view.getUint32(4, true);
  if (version !== 2) throw fail(`GLB version ${version}, expected 2`);
  const length = view.getUint32(8, true);
  if (length > b.byteLength) throw fail(`truncated GLB: the header says ${length} bytes, the file has ${b.byteLength}`);
  if (length < 20) throw fail(`GLB without a JSON chunk (length ${length})`);
  const jsonLength = view.getUint32(12, true);
  if (view.getUint32(16, true) !== CHUNK_JSON) throw fail('the first GLB chunk is not JSON');
  if (20 + jsonLength > length) throw fail(`truncated GLB: the JSON chunk needs ${jsonLength} bytes, ${length - 20} remain`);
  const json = parseJson(file, b.subarray(20, 20 + jsonLength));
  const resources: Record<string, Uint8Array> = {};
  let at = 20 + jsonLength;
  if (at + 8 <= length) {
    const binLength = view.getUint32(at, true);
    if (view.getUint32(at + 4, true) === CHUNK_BIN) {
      if (at + 8 + binLength > length) throw fail(`truncated GLB: the BIN chunk needs ${binLength} bytes, ${length - at - 8} remain`);
      resources['@glb.bin'] = b.slice(at + 8, at + 8 + binLength);
    }
    at += 8 + binLength;
  }
  return { json, resources };
}

function checkAsset(file: string, json: GltfJson): void {
  const version = json.asset?.version;
  if (typeof version !== 'string') throw new InputError(file, 'asset.version', 'missing (is this a glTF 2.0 file?)');
  if (!/^2\.\d+$/.test(version)) throw new InputError(file, 'asset.version', `glTF ${version} is not supported, only 2.x`);
}

/** The last path part of a URI, decoded (a dropped file's name). */
function baseName(uri: string): string {
  const last = uri.split(/[\\/]/).pop() ?? uri;
  try {
    return decodeURIComponent(last);
  } catch {
    return last;
  }
}

/** Puts every external buffer and image the JSON names into `resources`, under its URI. */
function attachResources(file: string, json: GltfJson, resources: Record<string, Uint8Array>, others: readonly InputFile[], notes: NoteList): void {
  const find = (uri: string) => others.find((f) => f.name === uri || baseName(f.name) === baseName(uri));
  (json.buffers ?? []).forEach((buffer, i) => {
    const uri = buffer.uri;
    if (uri === undefined) {
      if (resources['@glb.bin'] === undefined && (buffer.byteLength ?? 0) !== 0) throw new InputError(file, `buffers[${i}]`, 'has no uri and the file has no GLB binary chunk');
      return;
    }
    if (typeof uri !== 'string') throw new InputError(file, `buffers[${i}].uri`, 'expected a string');
    if (uri.startsWith('data:')) return;
    const found = find(uri);
    if (!found) throw new InputError(file, `buffers[${i}].uri`, `the file "${uri}" is missing (open or drop it together with ${baseName(file)})`);
    resources[uri] = found.bytes;
  });
  (json.images ?? []).forEach((image, i) => {
    const uri = image.uri;
    if (typeof uri !== 'string' || uri.startsWith('data:')) return;
    const found = find(uri);
    if (!found) notes.add(null, 'missing-image', `images[${i}]: the file "${uri}" is missing (textures are not used anyway)`);
    resources[uri] = found ? found.bytes : new Uint8Array(0);
  });
}

const COMPONENT_BYTES: Record<number, number> = { 5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4 };
const TYPE_SIZE: Record<string, number> = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4, MAT2: 4, MAT3: 9, MAT4: 16 };

function nonNegativeInt(x: unknown, fallback: number): number {
  return Number.isInteger(x) && (x as number) >= 0 ? (x as number) : x === undefined ? fallback : NaN;
}

/** Byte lengths of the buffers' data (decoded data: URIs by their base64 length). */
function bufferLength(json: GltfJson, i: number, resources: Record<string, Uint8Array>): number {
  const uri = json.buffers?.[i]?.uri;
  if (uri === undefined) return resources['@glb.bin']?.byteLength ?? 0;
  if (typeof uri === 'string' && uri.startsWith('data:')) {
    const comma = uri.indexOf(',');
    const data = uri.slice(comma + 1);
    return Math.floor((data.length * 3) / 4) - (data.endsWith('==') ? 2 : data.endsWith('=') ? 1 : 0);
  }
  return resources[uri as string]?.byteLength ?? 0;
}

function checkBuffers(file: string, json: GltfJson, resources: Record<string, Uint8Array>): void {
  const buffers = json.buffers ?? [];
  buffers.forEach((buffer, i) => {
    const declared = nonNegativeInt(buffer.byteLength, 0);
    if (Number.isNaN(declared)) throw new InputError(file, `buffers[${i}].byteLength`, 'expected a non-negative integer');
    const actual = bufferLength(json, i, resources);
    if (actual < declared) throw new InputError(file, `buffers[${i}]`, `byteLength is ${declared} but the data has only ${actual} bytes`);
  });
  const views = json.bufferViews ?? [];
  views.forEach((view, i) => {
    const b = view.buffer;
    if (!Number.isInteger(b) || (b as number) < 0 || (b as number) >= buffers.length) throw new InputError(file, `bufferViews[${i}].buffer`, `no buffer ${String(b)} (the file has ${buffers.length})`);
    const offset = nonNegativeInt(view.byteOffset, 0);
    const length = nonNegativeInt(view.byteLength, NaN);
    const size = nonNegativeInt(buffers[b as number].byteLength, 0);
    if (!(offset + length <= size)) throw new InputError(file, `bufferViews[${i}]`, `bytes ${offset} to ${offset + length} are outside buffer ${String(b)} (${size} bytes)`);
  });
  (json.accessors ?? []).forEach((acc, i) => checkAccessor(file, json, acc, i));
}

function checkAccessor(file: string, json: GltfJson, acc: NonNullable<GltfJson['accessors']>[number], i: number): void {
  const path = `accessors[${i}]`;
  const component = COMPONENT_BYTES[acc.componentType as number];
  const size = TYPE_SIZE[acc.type as string];
  const count = nonNegativeInt(acc.count, NaN);
  if (!component) throw new InputError(file, `${path}.componentType`, `unknown component type ${String(acc.componentType)}`);
  if (!size) throw new InputError(file, `${path}.type`, `unknown type ${JSON.stringify(acc.type)}`);
  if (!(count >= 1)) throw new InputError(file, `${path}.count`, 'expected a positive integer');
  if (acc.bufferView === undefined) return;
  const views = json.bufferViews ?? [];
  const v = acc.bufferView as number;
  if (!Number.isInteger(v) || v < 0 || v >= views.length) throw new InputError(file, `${path}.bufferView`, `no bufferView ${String(v)} (the file has ${views.length})`);
  const view = views[v];
  const element = component * size;
  const stride = nonNegativeInt(view.byteStride, element) || element;
  const offset = nonNegativeInt(acc.byteOffset, 0);
  const need = offset + (count - 1) * stride + element;
  const have = nonNegativeInt(view.byteLength, 0);
  if (!(need <= have)) throw new InputError(file, path, `${count} elements of ${String(acc.type)} need ${need} bytes of bufferView ${v}, which has ${have}`);
}

/** Node indices in range, one parent per node, no cycles. */
function checkNodes(file: string, json: GltfJson): void {
  const nodes = json.nodes ?? [];
  const parent = new Int32Array(nodes.length).fill(-1);
  nodes.forEach((node, i) => {
    const children = node.children ?? [];
    if (!Array.isArray(children)) throw new InputError(file, `nodes[${i}].children`, 'expected an array of node indices');
    children.forEach((c: unknown, j: number) => {
      if (!Number.isInteger(c) || (c as number) < 0 || (c as number) >= nodes.length) throw new InputError(file, `nodes[${i}].children[${j}]`, `no node ${String(c)} (the file has ${nodes.length})`);
      const k = c as number;
      if (k === i) throw new InputError(file, `nodes[${i}].children[${j}]`, `node ${i} is its own child (a cycle)`);
      if (parent[k] >= 0) throw new InputError(file, `nodes[${i}].children[${j}]`, `node ${k} already has parent ${parent[k]} (a node has at most one parent)`);
      parent[k] = i;
    });
  });
  for (let i = 0; i < nodes.length; i++) {
    let p = parent[i];
    for (let steps = 0; p >= 0; steps++) {
      if (p === i || steps > nodes.length) throw new InputError(file, `nodes[${i}]`, `node ${i} is its own ancestor (a cycle in nodes[].children)`);
      p = parent[p];
    }
  }
}

/** The parent index of every node (-1 for roots); call after readGltf. */
export function nodeParents(json: GltfJson): Int32Array {
  const nodes = json.nodes ?? [];
  const parent = new Int32Array(nodes.length).fill(-1);
  nodes.forEach((node, i) => ((node.children ?? []) as number[]).forEach((c) => (parent[c] = i)));
  return parent;
}
