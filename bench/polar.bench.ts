// Polar decomposition benchmark (`npm run bench -- polar`): iterations and
// decompositions per second of our scaled Newton iteration against the original
// framework's unscaled one, for condition numbers 1, 1e2, 1e4, 1e8; and the
// rotation error of gl-matrix's mat4.getRotation (column normalisation) on
// stretched and sheared matrices, measured against our polar rotation.
// Inputs come from a fixed-seed generator, so runs are comparable.
import { mat4 as glMat4, quat as glQuat } from 'gl-matrix';
import { mat3f, mat3FromQuat, polarDecompose, polarDecomposeUnscaled, quatf, quatFromMat3 } from '../src/math/index';
import type { BenchReport } from './report';

const CONDITIONS = [1, 1e2, 1e4, 1e8];
const COUNT = 2000;
const MIN_MS = 200;

/** mulberry32: a small deterministic PRNG in [0, 1). */
function rng(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

function randomRotation(rand: () => number): Float64Array {
  const q = quatf([rand() - 0.5, rand() - 0.5, rand() - 0.5, rand() - 0.5]);
  return mat3FromQuat(mat3f(), q);
}

function mul3(a: ArrayLike<number>, b: ArrayLike<number>): Float64Array {
  const out = new Float64Array(9);
  for (let c = 0; c < 3; c++) {
    for (let r = 0; r < 3; r++) out[c * 3 + r] = a[r] * b[c * 3] + a[3 + r] * b[c * 3 + 1] + a[6 + r] * b[c * 3 + 2];
  }
  return out;
}

function transpose3(a: ArrayLike<number>): Float64Array {
  return Float64Array.of(a[0], a[3], a[6], a[1], a[4], a[7], a[2], a[5], a[8]);
}

/** Rotation × symmetric stretch with singular values (1, κ^u, κ) along random axes. */
function sample(rand: () => number, kappa: number): Float64Array {
  const v = randomRotation(rand);
  const d = [1, 0, 0, 0, kappa ** rand(), 0, 0, 0, kappa];
  return mul3(randomRotation(rand), mul3(mul3(v, d), transpose3(v)));
}

type Polar = (r: Float64Array, s: Float64Array, m: Float64Array) => number;

function measure(fn: Polar, inputs: Float64Array[]) {
  const R = mat3f(), S = mat3f();
  let maxIt = 0, sumIt = 0;
  for (const m of inputs) {
    const it = fn(R, S, m);
    maxIt = Math.max(maxIt, it);
    sumIt += it;
  }
  let n = 0;
  const start = performance.now();
  let elapsed = 0;
  while (elapsed < MIN_MS) {
    for (const m of inputs) fn(R, S, m);
    n += inputs.length;
    elapsed = performance.now() - start;
  }
  return { meanIt: sumIt / inputs.length, maxIt, perSecond: (n / elapsed) * 1000 };
}

function iterationTable() {
  const rows: Record<string, string | number>[] = [];
  const json: Record<string, unknown> = {};
  for (const kappa of CONDITIONS) {
    const rand = rng(1234 + Math.log10(kappa));
    const inputs = Array.from({ length: COUNT }, () => sample(rand, kappa));
    const ours = measure(polarDecompose, inputs);
    const peer = measure(polarDecomposeUnscaled, inputs);
    rows.push({
      condition: kappa.toExponential(0),
      'ours iters mean': ours.meanIt,
      'ours iters max': ours.maxIt,
      'unscaled iters mean': peer.meanIt,
      'unscaled iters max': peer.maxIt,
      'ours decomp/s': Math.round(ours.perSecond),
      'unscaled decomp/s': Math.round(peer.perSecond),
      'speed ratio': ours.perSecond / peer.perSecond,
    });
    json[kappa.toExponential(0)] = {
      oursIterationsMean: ours.meanIt, oursIterationsMax: ours.maxIt,
      unscaledIterationsMean: peer.meanIt, unscaledIterationsMax: peer.maxIt,
      oursPerSecond: Math.round(ours.perSecond), unscaledPerSecond: Math.round(peer.perSecond),
      speedRatio: ours.perSecond / peer.perSecond,
    };
  }
  return { rows, json };
}

/** 3x3 block of `m3` as a 4x4 affine matrix. */
function affine(m3: ArrayLike<number>): Float64Array {
  const m = new Float64Array(16);
  for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) m[c * 4 + r] = m3[c * 3 + r];
  m[15] = 1;
  return m;
}

/** Rotation angle between unit-normalised a and b, accurate near 0 (atan2 form). */
function angleDeg(a: ArrayLike<number>, b: ArrayLike<number>): number {
  const na = Math.hypot(a[0], a[1], a[2], a[3]), nb = Math.hypot(b[0], b[1], b[2], b[3]);
  const sign = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] < 0 ? -1 : 1;
  let diff = 0, sum = 0;
  for (let i = 0; i < 4; i++) {
    const x = a[i] / na, y = (sign * b[i]) / nb;
    diff += (x - y) ** 2;
    sum += (x + y) ** 2;
  }
  return (4 * Math.atan2(Math.sqrt(diff), Math.sqrt(sum)) * 180) / Math.PI;
}

const CASES: { name: string; build: (rand: () => number) => Float64Array }[] = [
  { name: 'rotation × uniform scale (1..3)', build: (r) => { const k = 1 + 2 * r(); return mul3(randomRotation(r), [k, 0, 0, 0, k, 0, 0, 0, k]); } },
  { name: 'rotation × axis-aligned scale (1..3)', build: (r) => mul3(randomRotation(r), [1 + 2 * r(), 0, 0, 0, 1 + 2 * r(), 0, 0, 0, 1 + 2 * r()]) },
  {
    name: 'rotation × stretch 1:2 on turned axes',
    build: (r) => { const v = randomRotation(r); return mul3(randomRotation(r), mul3(mul3(v, [1, 0, 0, 0, 1.5, 0, 0, 0, 2]), transpose3(v))); },
  },
  {
    name: 'rotation × stretch 1:5 on turned axes',
    build: (r) => { const v = randomRotation(r); return mul3(randomRotation(r), mul3(mul3(v, [1, 0, 0, 0, 3, 0, 0, 0, 5]), transpose3(v))); },
  },
  { name: 'rotation × shear 0.5', build: (r) => mul3(randomRotation(r), [1, 0, 0, 0.5, 1, 0, 0, 0, 1]) },
  { name: 'rotation × shear 1 × scale (2, 1, 1)', build: (r) => mul3(randomRotation(r), mul3([1, 0, 0, 1, 1, 0, 0, 0, 1], [2, 0, 0, 0, 1, 0, 0, 0, 1])) },
];

/** What getRotation means to do: divide each column by its length, read a quaternion off. */
function columnNormalisedRotation(out: Float64Array, m3: ArrayLike<number>): Float64Array {
  const n = mat3f();
  for (let c = 0; c < 3; c++) {
    const l = Math.hypot(m3[c * 3], m3[c * 3 + 1], m3[c * 3 + 2]);
    for (let r = 0; r < 3; r++) n[c * 3 + r] = m3[c * 3 + r] / l;
  }
  return quatFromMat3(out, n);
}

function getRotationTable() {
  const rows: Record<string, string | number>[] = [];
  const json: Record<string, unknown> = {};
  const R = mat3f(), S = mat3f(), ours = quatf(), q = quatf();
  const t = new Float64Array(3), sc = new Float64Array(3);
  for (const { name, build } of CASES) {
    const rand = rng(99);
    const err = { getRotation: [0, 0], decompose: [0, 0], columns: [0, 0] };
    const add = (k: keyof typeof err, e: number) => { err[k][0] += e / COUNT; err[k][1] = Math.max(err[k][1], e); };
    for (let i = 0; i < COUNT; i++) {
      const m3 = build(rand);
      polarDecompose(R, S, m3);
      quatFromMat3(ours, R);
      glMat4.getRotation(q, affine(m3));
      add('getRotation', angleDeg(ours, glQuat.normalize(q, q)));
      glMat4.decompose(q, t, sc, affine(m3));
      add('decompose', angleDeg(ours, glQuat.normalize(q, q)));
      add('columns', angleDeg(ours, columnNormalisedRotation(q, m3)));
    }
    rows.push({
      matrix: name,
      'getRotation mean°': err.getRotation[0], 'getRotation max°': err.getRotation[1],
      'decompose mean°': err.decompose[0],
      'column-normalised mean°': err.columns[0], 'column-normalised max°': err.columns[1],
    });
    json[name] = {
      getRotationMeanDeg: err.getRotation[0], getRotationMaxDeg: err.getRotation[1],
      decomposeMeanDeg: err.decompose[0], decomposeMaxDeg: err.decompose[1],
      columnNormalisedMeanDeg: err.columns[0], columnNormalisedMaxDeg: err.columns[1],
    };
  }
  return { rows, json };
}

/** Runs both tables; see the module header. */
export async function run(): Promise<BenchReport[]> {
  const it = iterationTable();
  const gr = getRotationTable();
  return [
    {
      title: `Polar decomposition: scaled vs unscaled Newton (${COUNT} matrices per condition number)`,
      rows: it.rows,
      notes: [
        'Matrices: random rotation × symmetric stretch with singular values (1, κ^u, κ), u uniform, random axes.',
        'Both stop at 1e-12 relative change; "speed ratio" = ours / unscaled, measured in the same run.',
      ],
      json: { polar: { byCondition: it.json } },
    },
    {
      title: 'gl-matrix mat4.getRotation / mat4.decompose vs our polar rotation',
      rows: gr.rows,
      notes: [
        'Angle (degrees) between each method’s rotation and our polar R, 2000 matrices per row.',
        'gl-matrix 3.4.4 getRotation/decompose divide the rows of each column by the three different',
        'column lengths (sm12 = m[1]/s2, ...), so they are right only for a uniform scale;',
        'getRotation also keeps the scales in a Float32Array (~1e-6° even then).',
        '"column-normalised" is what they intend (each column over its own length): exact for an',
        'axis-aligned scale, still wrong under shear and stretches along turned axes.',
      ],
      json: { polarGetRotationError: gr.json },
    },
  ];
}
