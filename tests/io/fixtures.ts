// Fixtures for the io tests, built in the test with glTF-Transform's Document
// API (never read from the course samples): a unit triangle mesh, nodes with channels,
// and helpers to write them as .glb or .gltf + .bin, to patch the JSON of a
// written file, to import, to validate with the Khronos validator and to
// compare world matrices.
import { Document, type Node, WebIO } from '@gltf-transform/core';
// @ts-expect-error the validator ships no types
import validator from 'gltf-validator';
import { DOMParser } from '@xmldom/xmldom';
import { type ImportResult, type InputFile, type XmlNode, importFiles } from '../../src/io';
import { type Scene, createEngine } from '../../src/scene';

export const io = new WebIO();

/** A document with one buffer and a scene. */
export function newDoc(): { doc: Document; buffer: ReturnType<Document['createBuffer']>; scene: ReturnType<Document['createScene']> } {
  const doc = new Document();
  return { doc, buffer: doc.createBuffer(), scene: doc.createScene('s') };
}

/** A one-triangle mesh. */
export function triangle(doc: Document, buffer: ReturnType<Document['createBuffer']>, name = 'tri'): ReturnType<Document['createMesh']> {
  const pos = doc.createAccessor().setType('VEC3').setBuffer(buffer).setArray(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]));
  return doc.createMesh(name).addPrimitive(doc.createPrimitive().setAttribute('POSITION', pos));
}

/** Adds a channel animating `node`'s `path` with the given times (seconds) and flat values. */
export function channel(doc: Document, buffer: ReturnType<Document['createBuffer']>, node: Node, path: 'translation' | 'rotation' | 'scale', interpolation: 'STEP' | 'LINEAR' | 'CUBICSPLINE', times: number[], values: number[]): void {
  const anim = doc.getRoot().listAnimations()[0] ?? doc.createAnimation('a');
  const input = doc.createAccessor().setType('SCALAR').setBuffer(buffer).setArray(new Float32Array(times));
  const output = doc.createAccessor().setType(path === 'rotation' ? 'VEC4' : 'VEC3').setBuffer(buffer).setArray(new Float32Array(values));
  const sampler = doc.createAnimationSampler().setInput(input).setOutput(output).setInterpolation(interpolation);
  anim.addSampler(sampler).addChannel(doc.createAnimationChannel().setTargetNode(node).setTargetPath(path).setSampler(sampler));
}

/** The document as GLB bytes. */
export async function glb(doc: Document): Promise<Uint8Array> {
  return io.writeBinary(doc);
}

/** The document as .gltf JSON (object, to patch) and its resources. */
export async function gltfJson(doc: Document, basename = 'model'): Promise<{ json: Record<string, any>; resources: Record<string, Uint8Array> }> {
  const out = await io.writeJSON(doc, { basename });
  return { json: out.json as Record<string, any>, resources: out.resources };
}

/** Input files for a .gltf JSON and its resources. */
export function gltfFiles(json: unknown, resources: Record<string, Uint8Array>, name = 'model.gltf'): InputFile[] {
  return [{ name, bytes: new TextEncoder().encode(JSON.stringify(json)) }, ...Object.entries(resources).map(([n, bytes]) => ({ name: n, bytes }))];
}

/** The page's and Node's XML parsing, as the convert command does it. */
export function parseXml(text: string): { documentElement: XmlNode | null } {
  const parser = new DOMParser({ onError: (level: string, message: string) => { if (level !== 'warning') throw new Error(message); } });
  return parser.parseFromString(text, 'application/xml') as unknown as { documentElement: XmlNode | null };
}

/** Imports and expects success. */
export async function load(files: InputFile[], fps?: number): Promise<Extract<ImportResult, { ok: true }>> {
  const r = await importFiles(files, { fps, parseXml });
  if (!r.ok) throw new Error(r.errors.join('\n'));
  return r;
}

/** Khronos validator report of GLB bytes. */
export async function validate(bytes: Uint8Array): Promise<{ issues: { numErrors: number; numWarnings: number; messages: { code: string; message: string; pointer?: string }[] } }> {
  return validator.validateBytes(bytes);
}

/** Largest relative difference of the world matrices of the objects `names` between two scenes at frames (f in a, f + shift in b). */
export function worldDifference(a: Scene, b: Scene, names: readonly string[], frames: readonly number[], shift = 0): number {
  const ea = createEngine(a);
  const eb = createEngine(b);
  const wa = new Float64Array(16);
  const wb = new Float64Array(16);
  let worst = 0;
  for (const name of names) {
    const ia = ea.indexOf(name);
    const ib = eb.indexOf(name);
    if (ia < 0 || ib < 0) throw new Error(`no object ${name}`);
    for (const f of frames) {
      ea.evaluateWorld(wa, ia, f);
      eb.evaluateWorld(wb, ib, f + shift);
      let d = 0;
      let m = 1;
      for (let i = 0; i < 16; i++) {
        d = Math.max(d, Math.abs(wa[i] - wb[i]));
        m = Math.max(m, Math.abs(wa[i]));
      }
      worst = Math.max(worst, d / m);
    }
  }
  return worst;
}

/** Frames from a to b inclusive (step 1, or the given step). */
export function range(a: number, b: number, step = 1): number[] {
  const out: number[] = [];
  for (let f = a; f <= b + 1e-9; f += step) out.push(f);
  return out;
}

/** A world matrix of the named object at frame f. */
export function worldAt(scene: Scene, name: string, f: number): number[] {
  const e = createEngine(scene);
  return Array.from(e.evaluateWorld(new Float64Array(16), e.indexOf(name), f));
}
