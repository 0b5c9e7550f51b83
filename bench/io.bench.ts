// Interchange benchmark (`npm run bench -- io`): importing a glTF file into a
// scene and exporting the scene back to .glb, in Node. The file is built here
// with the shape of the Khronos CesiumMilkTruck sample (6 nodes, 2 meshes of
// 828 and 2366 + 151 + 650 vertices with positions, normals and UVs, 4
// materials, 2 rotation channels of 31 LINEAR keys), so a fresh clone can run
// it. Set IO_BENCH_FILE=path/to/model.glb (a .glb, or a .gltf with its
// buffers beside it) to also measure a real file. Budget (issue 11): at most
// 200 ms each. Reports the median of 15 runs after 3 warm-up runs.
import { readFileSync, existsSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { Document, WebIO } from '@gltf-transform/core';
import { type InputFile, exportGlb, importFiles } from '../src/io';
import type { BenchReport } from './report';

const RUNS = 15;
/** Runs before measuring, so the JIT has compiled the OBJ reader and the writers. */
const WARMUP = 3;

function grid(doc: Document, buffer: ReturnType<Document['createBuffer']>, vertices: number, indices: number) {
  const pos = new Float32Array(vertices * 3);
  const nrm = new Float32Array(vertices * 3);
  const uv = new Float32Array(vertices * 2);
  for (let i = 0; i < vertices; i++) {
    const a = i * 0.7853;
    pos.set([Math.cos(a) * (1 + i / vertices), Math.sin(a * 0.37), Math.sin(a) * 0.5], i * 3);
    nrm.set([Math.cos(a), 0, Math.sin(a)], i * 3);
    uv.set([i / vertices, (i * 7) % 13 / 13], i * 2);
  }
  const idx = new Uint16Array(indices);
  for (let i = 0; i < indices; i++) idx[i] = (i * 31 + (i % 3)) % vertices;
  return doc.createPrimitive()
    .setAttribute('POSITION', doc.createAccessor().setType('VEC3').setBuffer(buffer).setArray(pos))
    .setAttribute('NORMAL', doc.createAccessor().setType('VEC3').setBuffer(buffer).setArray(nrm))
    .setAttribute('TEXCOORD_0', doc.createAccessor().setType('VEC2').setBuffer(buffer).setArray(uv))
    .setIndices(doc.createAccessor().setType('SCALAR').setBuffer(buffer).setArray(idx));
}

/** A GLB with CesiumMilkTruck's node, mesh, material and animation counts. */
async function truckLike(): Promise<Uint8Array> {
  const doc = new Document();
  const buffer = doc.createBuffer();
  const mats = ['wheels', 'truck', 'glass', 'window_trim'].map((n, i) => doc.createMaterial(n).setBaseColorFactor([0.2 * i, 0.5, 0.5, 1]));
  const wheels = doc.createMesh('Wheels').addPrimitive(grid(doc, buffer, 828, 2304).setMaterial(mats[0]));
  const body = doc.createMesh('Cesium_Milk_Truck');
  [[2366, 5232], [151, 168], [650, 864]].forEach(([v, i], k) => body.addPrimitive(grid(doc, buffer, v, i).setMaterial(mats[k + 1])));
  const root = doc.createNode('Yup2Zup').setRotation([0.5, -0.5, 0.5, 0.5]);
  const truck = doc.createNode('Cesium_Milk_Truck').setMesh(body);
  root.addChild(truck);
  const anim = doc.createAnimation('Wheels');
  const times = Float32Array.from({ length: 31 }, (_, k) => k / 24);
  const input = doc.createAccessor().setType('SCALAR').setBuffer(buffer).setArray(times);
  for (const [name, x] of [['Node', 1.43], ['Node.001', -1.35]] as const) {
    const axle = doc.createNode(name).setTranslation([x, 0, -0.43]);
    const wheel = doc.createNode(name === 'Node' ? 'Wheels' : 'Wheels.001').setMesh(wheels);
    axle.addChild(wheel);
    truck.addChild(axle);
    const q = new Float32Array(31 * 4);
    for (let k = 0; k < 31; k++) q.set([0, Math.sin(-k * 0.1), 0, Math.cos(-k * 0.1)], k * 4);
    const sampler = doc.createAnimationSampler().setInput(input).setInterpolation('LINEAR')
      .setOutput(doc.createAccessor().setType('VEC4').setBuffer(buffer).setArray(q));
    anim.addSampler(sampler).addChannel(doc.createAnimationChannel().setTargetNode(wheel).setTargetPath('rotation').setSampler(sampler));
  }
  doc.createScene('truck').addChild(root);
  return new WebIO().writeBinary(doc);
}

function filesFrom(path: string): InputFile[] {
  const main = { name: path, bytes: new Uint8Array(readFileSync(path)) };
  if (!path.toLowerCase().endsWith('.gltf')) return [main];
  const json = JSON.parse(new TextDecoder().decode(main.bytes)) as { buffers?: { uri?: string }[]; images?: { uri?: string }[] };
  const uris = [...(json.buffers ?? []), ...(json.images ?? [])].map((b) => b.uri).filter((u): u is string => !!u && !u.startsWith('data:'));
  return [main, ...uris.filter((u) => existsSync(join(dirname(path), u))).map((u) => ({ name: u, bytes: new Uint8Array(readFileSync(join(dirname(path), u))) }))];
}

function median(xs: number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.floor(s.length / 2)];
}

async function measure(label: string, files: InputFile[]): Promise<Record<string, string | number>> {
  const importMs: number[] = [];
  const exportMs: number[] = [];
  let objects = 0;
  let bytes = 0;
  for (let run = 0; run < WARMUP + RUNS; run++) {
    const t0 = performance.now();
    const r = await importFiles(files);
    const t1 = performance.now();
    if (!r.ok) throw new Error(r.errors.join('\n'));
    const out = await exportGlb(r.scene);
    const t2 = performance.now();
    if (run < WARMUP) continue;
    importMs.push(t1 - t0);
    exportMs.push(t2 - t1);
    objects = r.scene.objects.length;
    bytes = out.bytes.length;
  }
  return { file: label, objects, 'glb bytes': bytes, 'import ms (median)': median(importMs), 'export ms (median)': median(exportMs), 'budget ms': 200 };
}

/** Runs the benchmark. */
export async function run(): Promise<BenchReport> {
  const rows = [await measure('CesiumMilkTruck-shaped (built here)', [{ name: 'truck.glb', bytes: await truckLike() }])];
  const extra = process.env.IO_BENCH_FILE;
  if (extra) rows.push(await measure(extra, filesFrom(extra)));
  return {
    title: 'Interchange: glTF import and .glb export (Node)',
    rows,
    notes: [`median of ${RUNS} runs after ${WARMUP} warm-up runs; IO_BENCH_FILE=path adds a real file`],
    json: { io: rows },
  };
}
