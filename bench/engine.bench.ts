// Engine benchmark: per-frame evaluation (local matrices of every object in
// each mode, then world matrices) of a 1,000-object scene with 10 keys per
// object, against three.js's AnimationMixer playing the same poses as
// position / quaternion / scale tracks on 1,000 Object3Ds plus
// scene.updateMatrixWorld(): same objects, same hierarchy, same frames.
// The same scene with every key eased (the four CSS presets and an
// overshooting custom curve, in turn) runs in each mode too: the eases are
// switched on and off on the same timelines between alternating chunks, so
// eased and linear evaluation read the same memory, and eased ns/object over
// linear is the cost of easing (the goal: at most 1.2x).
// Reports ns per object per frame (best of interleaved rounds, each loop
// timed in process CPU time after a full GC, so other processes' load and
// garbage from the previous loop do not land on it), the three.js ratio as
// the median of per-round ratios (with its range) from paired rounds in which
// the two loops alternate in short chunks (pairedRatios), the cost per object
// for 10 to 10,000 keys per timeline (the goal: flat, at most 1.3x), and bytes
// allocated per frame (V8's sampling heap profiler; the goal is 0).
import { Session } from 'node:inspector';
import { availableParallelism, loadavg } from 'node:os';
import { setFlagsFromString } from 'node:v8';
import { runInNewContext } from 'node:vm';
import * as THREE from 'three';
import { type Ease, Engine, type EngineNode, MODES, type Mode, Timeline } from '../src/anim';
import { composeTransform } from '../src/math';
import type { BenchReport } from './report';

const OBJECTS = 1000;
const KEYS = 10;
const SPACING = 10; // frames between keys
const FPS = 24;
const GROUP = 10; // each group: one root, nine children
const FRAMES = 4000;

/** A small deterministic generator (mulberry32). */
function random(seed: number): () => number {
  let a = seed;
  return () => {
    a = (a + 0x6d2b79f5) | 0;
    let t = Math.imul(a ^ (a >>> 15), 1 | a);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

interface Pose {
  t: [number, number, number];
  q: [number, number, number, number];
  s: [number, number, number];
}

/** Random poses: translation, rotation (unit quaternion), positive axis scale. */
function poses(rand: () => number): Pose[][] {
  return Array.from({ length: OBJECTS }, () => Array.from({ length: KEYS }, () => {
    const q = [rand() - 0.5, rand() - 0.5, rand() - 0.5, rand() - 0.5];
    const n = Math.hypot(...q);
    return {
      t: [rand() * 10 - 5, rand() * 10 - 5, rand() * 10 - 5] as Pose['t'],
      q: q.map((x) => x / n) as Pose['q'],
      s: [0.5 + rand(), 0.5 + rand(), 0.5 + rand()] as Pose['s'],
    };
  }));
}

const parentOf = (i: number) => (i % GROUP === 0 ? -1 : i - (i % GROUP));

/** Frame k of the playback: sub-frame steps through the keyed range, wrapping. */
const frameAt = (k: number) => (k * 0.37) % ((KEYS - 1) * SPACING);

/** The eases of the eased scene, key k of object i taking EASES[(i + k) % 5]. */
const EASES: Ease[] = ['ease', 'ease-in', 'ease-out', 'ease-in-out', [0.3, -0.4, 0.6, 1.5]];

/** Key k of object i as a Timeline key. */
function keyInput(m: Float64Array, p: Pose, k: number, ease: Ease) {
  return { frame: k * SPACING, matrix: composeTransform(m, Float64Array.from(p.t), Float64Array.from(p.q), Float64Array.from([p.s[0], 0, 0, 0, p.s[1], 0, 0, 0, p.s[2]])), ease };
}

/**
 * Gives every key of the engine's timelines the eased scene's ease (key k of
 * object i: EASES[(i + k) % 5]) or, with eased false, linear again, then
 * updates once. A timeline re-packs into the arrays it already has, so
 * eased and linear playback of one engine read the same memory: built as
 * two scenes, the first-built had run up to ~10% faster even in step mode,
 * which ignores eases, and that was charged to easing.
 */
function setEases(engine: Engine, eased: boolean): void {
  for (let i = 0; i < engine.size; i++) {
    const timeline = engine.timelineOf(i);
    timeline.frames().forEach((frame, k) => timeline.setEase(frame, eased ? EASES[(i + k) % EASES.length] : 'linear'));
  }
  engine.update();
}

/** Chunks per round of the eased / linear comparison, frames per chunk, and untimed frames after each switch. */
const EASE_CHUNKS = 4;
const EASE_FRAMES = 500;
const EASE_WARM = 50;

/**
 * Eased / linear on one engine in `mode`: per round (a GC first),
 * EASE_CHUNKS pairs of chunks, eases off, then on, each after EASE_WARM
 * untimed frames; CPU time summed per side; the per-round ratios and each
 * side's best ns per object. (A GC before each chunk had cost the next
 * chunk ~20 ns per object on both sides alike, which hid part of easing's
 * cost in the ratio.)
 */
function easeRatios(engine: Engine, mode: Mode): { ratios: number[]; linear: number; eased: number } {
  engine.setMode(mode);
  const play = (k: number) => {
    engine.setFrame(frameAt(k));
    engine.update();
  };
  for (const eased of [false, true]) {
    setEases(engine, eased);
    for (let k = 0; k < 1000; k++) play(k);
  }
  const ratios: number[] = [];
  let linear = Infinity;
  let eased = Infinity;
  for (let r = 0; r < ROUNDS; r++) {
    const time = [0, 0];
    collect();
    for (let c = 0; c < EASE_CHUNKS; c++) {
      const k0 = (r * EASE_CHUNKS + c) * EASE_FRAMES;
      for (const side of [0, 1]) {
        setEases(engine, side === 1);
        for (let k = k0 - EASE_WARM; k < k0; k++) play(k);
        const t0 = cpuNs();
        for (let k = k0; k < k0 + EASE_FRAMES; k++) play(k);
        time[side] += cpuNs() - t0;
      }
    }
    ratios.push(time[1] / time[0]);
    linear = Math.min(linear, time[0] / (EASE_CHUNKS * EASE_FRAMES * engine.size));
    eased = Math.min(eased, time[1] / (EASE_CHUNKS * EASE_FRAMES * engine.size));
  }
  setEases(engine, false);
  return { ratios, linear, eased };
}

/** The linear scene on its own, as the studio builds one (its rows and the three.js ratio). */
function buildEngine(all: Pose[][]): Engine {
  const m = new Float64Array(16);
  const nodes: EngineNode[] = all.map((keys, i) => ({ name: `o${i}`, parent: parentOf(i), mode: null, timeline: new Timeline(keys.map((p, k) => keyInput(m, p, k, 'linear'))) }));
  return new Engine(nodes, { start: 0, end: (KEYS - 1) * SPACING, fps: FPS, mode: 'polar-slerp' });
}

function buildThree(all: Pose[][]): { mixer: THREE.AnimationMixer; scene: THREE.Scene } {
  const scene = new THREE.Scene();
  const objects = all.map((_, i) => {
    const o = new THREE.Object3D();
    o.name = `o${i}`;
    return o;
  });
  objects.forEach((o, i) => (parentOf(i) < 0 ? scene : objects[parentOf(i)]).add(o));
  const times = Array.from({ length: KEYS }, (_, k) => (k * SPACING) / FPS);
  const tracks = all.flatMap((keys, i) => [
    new THREE.VectorKeyframeTrack(`o${i}.position`, times, keys.flatMap((p) => p.t)),
    new THREE.QuaternionKeyframeTrack(`o${i}.quaternion`, times, keys.flatMap((p) => p.q)),
    new THREE.VectorKeyframeTrack(`o${i}.scale`, times, keys.flatMap((p) => p.s)),
  ]);
  const mixer = new THREE.AnimationMixer(scene);
  mixer.clipAction(new THREE.AnimationClip('bench', -1, tracks)).play();
  return { mixer, scene };
}

interface Measure {
  nsPerObject: number;
  bytesPerFrame: number;
}

/** A frame loop under test. */
type Loop = (k: number) => void;

const ROUNDS = 11;

setFlagsFromString('--expose-gc');
/** A full collection (V8's gc() from a fresh context, the flag set above). */
const collect = runInNewContext('gc') as () => void;

/** Process CPU time in ns (user + system): descheduling by other processes does not count. */
function cpuNs(): number {
  const u = process.cpuUsage();
  return (u.user + u.system) * 1000;
}

/** One timed round of a loop after a GC, ns of CPU. */
function timeRound(loop: Loop, frames = FRAMES): number {
  collect();
  const t0 = cpuNs();
  for (let k = 0; k < frames; k++) loop(k);
  return cpuNs() - t0;
}

/**
 * Times each loop over FRAMES frames, ROUNDS times interleaved (so load from
 * other processes hits all alike), each round after a GC and in CPU time;
 * keeps every round (for per-round ratios) and each loop's best, then
 * measures what each loop allocates per frame. `objects[i]` is loop i's object count.
 */
function measureAll(loops: Loop[], objects: number[] = loops.map(() => OBJECTS), withAllocations = true, frames = FRAMES): (Measure & { rounds: number[] })[] {
  const rounds = loops.map(() => [] as number[]);
  for (const loop of loops) for (let k = 0; k < frames; k++) loop(k);
  for (let r = 0; r < ROUNDS; r++) loops.forEach((loop, i) => rounds[i].push(timeRound(loop, frames) / (frames * objects[i])));
  return loops.map((loop, i) => ({
    nsPerObject: Math.min(...rounds[i]), rounds: rounds[i], bytesPerFrame: withAllocations ? allocated(loop) : NaN,
  }));
}

/** Chunks per paired round, and frames per chunk. */
const PAIR_CHUNKS = 20;
const PAIR_FRAMES = 100;

/**
 * Per-round ratios of loop b's CPU time to loop a's, the two timed in
 * alternating chunks of PAIR_FRAMES frames (PAIR_CHUNKS of each per round,
 * a GC before each round): both loops see the same load within tens of
 * milliseconds, so a burst of other work or a slower core moves both, and
 * the ratio stays put where separately timed rounds (seconds apart) swing.
 */
function pairedRatios(a: Loop, b: Loop): number[] {
  const ratios: number[] = [];
  for (let r = 0; r < ROUNDS; r++) {
    collect();
    let ta = 0;
    let tb = 0;
    for (let c = 0; c < PAIR_CHUNKS; c++) {
      const k0 = (r * PAIR_CHUNKS + c) * PAIR_FRAMES;
      let t0 = cpuNs();
      for (let k = k0; k < k0 + PAIR_FRAMES; k++) a(k);
      ta += cpuNs() - t0;
      t0 = cpuNs();
      for (let k = k0; k < k0 + PAIR_FRAMES; k++) b(k);
      tb += cpuNs() - t0;
    }
    ratios.push(tb / ta);
  }
  return ratios;
}

const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

/** Objects and key counts of the flatness rows (20 objects so 10,000 keys each stays small). */
const FLAT_OBJECTS = 20;
const FLAT_KEYS = [10, 100, 1000, 10_000];

/** polar-slerp cost per object for each key count in FLAT_KEYS, playing forward like the main loops. */
function flatness(rand: () => number): Measure[] {
  const m = new Float64Array(16), s3 = new Float64Array(9), q = new Float64Array(4), t = new Float64Array(3);
  const engines = FLAT_KEYS.map((keys) => {
    const nodes: EngineNode[] = Array.from({ length: FLAT_OBJECTS }, (_, i) => ({
      name: `f${i}`, parent: -1, mode: null,
      timeline: new Timeline(Array.from({ length: keys }, (_, k) => {
        const a = rand() * Math.PI;
        t[0] = rand(); t[1] = rand(); t[2] = rand();
        q[0] = 0; q[1] = Math.sin(a); q[2] = 0; q[3] = Math.cos(a);
        s3.fill(0); s3[0] = 0.5 + rand(); s3[4] = 0.5 + rand(); s3[8] = 0.5 + rand();
        return { frame: k * SPACING, matrix: composeTransform(m, t, q, s3).slice() };
      })),
    }));
    return new Engine(nodes, { start: 0, end: (keys - 1) * SPACING, fps: FPS, mode: 'polar-slerp' });
  });
  const loops: Loop[] = engines.map((e, j) => (k) => {
    e.setFrame((k * 0.37) % ((FLAT_KEYS[j] - 1) * SPACING));
    e.update();
  });
  // As many evaluations per round as the main loops (FRAMES x OBJECTS), so a round is long enough to time.
  return measureAll(loops, loops.map(() => FLAT_OBJECTS), false, (FRAMES * OBJECTS) / FLAT_OBJECTS);
}

/** Calls an inspector method; in-process sessions answer synchronously. */
function post<T>(session: Session, method: string, params: object = {}): T {
  let result: T | undefined;
  let failure: Error | null = null;
  session.post(method, params, (err, r) => {
    failure = err;
    result = r as T;
  });
  if (failure) throw failure;
  return result as T;
}

interface SampleNode {
  callFrame: { functionName: string };
  selfSize: number;
  children: SampleNode[];
}

/**
 * Bytes allocated per frame by the loop, from V8's sampling heap profiler
 * (every allocation counts, also those a GC has already collected), over
 * 2,000 frames, counting only allocations made inside the loop's frames.
 */
function allocated(loop: Loop): number {
  const session = new Session();
  session.connect();
  post(session, 'HeapProfiler.enable');
  post(session, 'HeapProfiler.startSampling', { samplingInterval: 32, includeObjectsCollectedByMajorGC: true, includeObjectsCollectedByMinorGC: true });
  const window = 2000;
  sampledWindow(loop, window);
  const { profile } = post<{ profile: { head: SampleNode } }>(session, 'HeapProfiler.stopSampling');
  post(session, 'HeapProfiler.disable');
  session.disconnect();
  const inWindow = (n: SampleNode, inside: boolean): number => {
    const now = inside || n.callFrame.functionName === 'sampledWindow';
    return (now ? n.selfSize : 0) + n.children.reduce((sum, c) => sum + inWindow(c, now), 0);
  };
  return Math.round(inWindow(profile.head, false) / window);
}

/** The frames whose allocations are counted (found by name in the profile). */
function sampledWindow(loop: Loop, frames: number): void {
  for (let k = 0; k < frames; k++) loop(k + 7);
}

/** Runs the benchmark. */
export async function run(): Promise<BenchReport> {
  const loadBefore = loadavg()[0];
  const all = poses(random(42));
  const engine = buildEngine(all);
  const three = buildThree(all);
  const modes = {} as Record<Mode, { nsPerObject: number; bytesPerFrame: number }>;
  const eased = {} as Record<Mode, { nsPerObject: number; linearNsPerObject: number; bytesPerFrame: number; ratio: number; range: number[] }>;
  const play = (e: Engine, mode: Mode): Loop => (k) => {
    e.setMode(mode);
    e.setFrame(frameAt(k));
    e.update();
  };
  const loops: Loop[] = MODES.map((mode) => play(engine, mode));
  const THREE_LOOP = loops.length;
  loops.push((k) => {
    three.mixer.setTime(frameAt(k) / FPS);
    three.scene.updateMatrixWorld();
  });
  const results = measureAll(loops);
  const rows: BenchReport['rows'] = MODES.map((mode, i) => {
    modes[mode] = { nsPerObject: round(results[i].nsPerObject), bytesPerFrame: results[i].bytesPerFrame };
    return { engine: 'inbetween', mode, 'ns/object': results[i].nsPerObject, 'bytes/frame': results[i].bytesPerFrame, 'eased / linear': '' };
  });
  const t = results[THREE_LOOP];
  rows.push({ engine: 'three.js AnimationMixer', mode: 'linear + slerp', 'ns/object': t.nsPerObject, 'bytes/frame': t.bytesPerFrame, 'eased / linear': '' });
  const threeRatio = round(t.nsPerObject / modes['polar-slerp'].nsPerObject);
  const polar = MODES.indexOf('polar-slerp');
  const perRound = pairedRatios(loops[polar], loops[THREE_LOOP]);
  const threeRatioMedian = round(median(perRound));
  const threeRatioRange = [round(Math.min(...perRound)), round(Math.max(...perRound))];
  // Easing: one more scene of the same poses, its eases switched on and off between chunks.
  const toggled = buildEngine(all);
  for (const mode of MODES) {
    const r = easeRatios(toggled, mode);
    setEases(toggled, true);
    const bytesPerFrame = allocated(play(toggled, mode));
    setEases(toggled, false);
    const ratio = round(median(r.ratios));
    const range = [round(Math.min(...r.ratios)), round(Math.max(...r.ratios))];
    eased[mode] = { nsPerObject: round(r.eased), linearNsPerObject: round(r.linear), bytesPerFrame, ratio, range };
    rows.push({ engine: 'inbetween, every key eased', mode, 'ns/object': r.eased, 'bytes/frame': bytesPerFrame, 'eased / linear': `${ratio}x (${range[0]}-${range[1]}) over ${round(r.linear)} ns linear` });
  }
  const flat = flatness(random(7));
  const flatRatio = round(Math.max(...flat.map((f) => f.nsPerObject)) / Math.min(...flat.map((f) => f.nsPerObject)));
  FLAT_KEYS.forEach((keys, j) => rows.push({
    engine: `inbetween, ${FLAT_OBJECTS} objects x ${keys.toLocaleString('en-US')} keys`, mode: 'polar-slerp',
    'ns/object': flat[j].nsPerObject, 'bytes/frame': '', 'eased / linear': '',
  }));
  return {
    title: `Engine: ${OBJECTS} objects x ${KEYS} keys, local + world matrices per frame (${FRAMES} frames)`,
    rows,
    notes: [
      `three.js ratio (our polar-slerp speed / three.js speed): best rounds ${threeRatio}x; median of ${ROUNDS} paired rounds (the two loops alternating in ${PAIR_CHUNKS} chunks of ${PAIR_FRAMES} frames) ${threeRatioMedian}x (range ${threeRatioRange[0]}x to ${threeRatioRange[1]}x)`,
      `keys per timeline, 10 to 10,000: slowest / fastest ns/object = ${flatRatio}x (goal <= 1.3x)`,
      `eased: keys cycle through ${EASES.map((e) => JSON.stringify(e)).join(', ')}; eased / linear is the median (range) of ${ROUNDS} rounds, each ${EASE_CHUNKS} pairs of ${EASE_FRAMES}-frame chunks with the eases off, then on, on the same timelines (a GC before each round, ${EASE_WARM} untimed frames after each switch); step ignores eases (its ratio is the control); the goal is eased / linear <= 1.2x`,
      `load average (1 min) ${round(loadBefore)} at the start, ${round(loadavg()[0])} at the end, on ${availableParallelism()} cores`,
      `ns/object: best of ${ROUNDS} interleaved rounds in process CPU time, a full GC before each; bytes/frame: all allocations in the frame loop (sampling heap profiler, 2,000 frames)`,
    ],
    json: { loadAverage: [round(loadBefore), round(loadavg()[0])], threeRatio, threeRatioMedian, threeRatioRange, flatKeys: Object.fromEntries(FLAT_KEYS.map((k, j) => [k, round(flat[j].nsPerObject)])), flatRatio, modes, eased, three: { nsPerObject: round(t.nsPerObject), bytesPerFrame: t.bytesPerFrame } },
  };
}

function round(x: number): number {
  return Math.round(x * 100) / 100;
}
