// The parse worker's fast path (scene/packscene.ts) against the reference
// path (parseScene + toWire): for random valid scenes (versions 1 and 2,
// eased keys, objects without keyframes, -0 in the last row, names with
// colons, quotes and backslashes, OBJ text) the wire is the same bit for
// bit; for every bad file, and for tricks JSON.parse alone would let
// through (repeated keys, escaped colons, a byte-order mark), the fast path
// gives up and the reply carries parseScene's own errors.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { EASE_PRESETS, MODES } from '../../src/anim';
import { parseScene } from '../../src/scene';
import { ScenePacker, packScene } from '../../src/scene/packscene';
import { parseReply } from '../../src/scene/reply';
import { fromWire, type SceneWire, toWire } from '../../src/scene/wire';
import { ARC, DT, M, STRIDE, fillTangents } from '../../src/anim/keys';
import { cases, textOf } from './badfiles';
import { I, base, tr } from './fixtures';

const finite = fc.double({ noNaN: true, noDefaultInfinity: true });
const zero = fc.constantFrom(0, -0);
const affine = fc.tuple(fc.array(finite, { minLength: 12, maxLength: 12 }), zero).map(([v, z]) => [
  v[0], v[1], v[2], z, v[3], v[4], v[5], 0, v[6], v[7], v[8], z, v[9], v[10], v[11], 1,
]);
const name = fc.oneof(fc.string({ minLength: 1, maxLength: 6, unit: 'grapheme' }), fc.constantFrom('a:b', 'q"x', 'back\\slash', '::'));
const ease = fc.oneof(
  { weight: 3, arbitrary: fc.constant('linear') },
  fc.constantFrom(...EASE_PRESETS),
  fc.tuple(fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: -1, max: 2, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: -1, max: 2, noNaN: true })),
);
/** One object's keyframes: absent, empty, or increasing frames, each with a matrix and (version 2) maybe an ease. */
const keyframes = fc.oneof(
  { weight: 1, arbitrary: fc.constantFrom(undefined, []) },
  { weight: 6, arbitrary: fc.array(fc.tuple(fc.integer({ min: 1, max: 30 }), affine, fc.option(ease, { nil: undefined })), { minLength: 1, maxLength: 6 }) },
);

/** A random valid scene document with every object's keys in frame order. */
const sceneDoc = fc.record({
  names: fc.uniqueArray(name, { minLength: 1, maxLength: 5 }),
  v2: fc.boolean(), obj: fc.boolean(), start: fc.integer({ min: -20, max: 20 }),
  matrices: fc.array(affine, { minLength: 5, maxLength: 5 }),
  keys: fc.array(keyframes, { minLength: 5, maxLength: 5 }),
  modes: fc.array(fc.option(fc.constantFrom(...MODES), { nil: null }), { minLength: 5, maxLength: 5 }),
}).map((r) => ({
  format: 'inbetween-scene', version: r.v2 ? 2 : 1, name: r.names[0],
  timeline: { fps: 30, start: r.start, end: r.start + 100, interpolation: 'polar-slerp', ...(r.v2 ? { loop: 'ping-pong', playRange: [r.start, r.start + 5] } : {}) },
  meshes: r.obj ? [{ name: 'Tri', obj: 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' }] : [],
  materials: [{ name: 'M:1', color: [1, 0.5, 0], shininess: 4 }],
  objects: r.names.map((n, i) => {
    const list = r.keys[i];
    let frame = r.start - 10;
    const kf = list?.map(([step, matrix, e]) => ({ frame: (frame += step), matrix, ...(r.v2 && e !== undefined ? { ease: e } : {}) }));
    return {
      name: n, parent: i > 0 ? r.names[i - 1] : null, mesh: r.obj && i % 2 ? 'Tri' : 'Cube', material: i % 2 ? 'M:1' : null,
      matrix: r.matrices[i], ...(kf === undefined ? {} : { keyframes: kf }), interpolation: r.modes[i],
    };
  }),
  cameras: [{ name: 'Cam', matrix: tr(0, 1, 5), fovY: 40, near: 0.1, far: 50 }],
  lights: [{ name: 'L', position: [1, 2, 3], color: [1, 1, 1], intensity: 1 }],
}));

/** JSON.stringify writes -0 as 0; put the -0s back so the text holds them. */
function text(doc: unknown): string {
  return JSON.stringify(doc, (_, v) => (Array.isArray(v) && v.length === 16 ? v.map((x) => (Object.is(x, -0) ? '@-0@' : x)) : v)).replace(/"@-0@"/g, '-0');
}

function reference(t: string): SceneWire {
  const r = parseScene(t, 'gen.json');
  if (!r.ok) throw new Error(r.errors.map((e) => `${e.path}: ${e.message}`).join('\n'));
  return toWire(r.scene).wire;
}

/** Every string in a JSON value, names included. */
function strings(v: unknown): string[] {
  if (typeof v === 'string') return [v];
  if (Array.isArray(v)) return v.flatMap(strings);
  if (v && typeof v === 'object') return Object.entries(v).flatMap(([k, x]) => [k, ...strings(x)]);
  return [];
}

const bytes = (a: ArrayBufferView) => new Uint8Array(a.buffer, a.byteOffset, a.byteLength);

/** The bytes of every key's matrix, packed data or flips, the wire's blocks joined (each block's keys only, in order, covering every key). */
function joined(w: SceneWire, field: 'matrices' | 'data' | 'flips'): Uint8Array {
  const per = field === 'matrices' ? 16 : field === 'data' ? STRIDE : 1;
  const size = field === 'flips' ? 1 : 8;
  const out = new Uint8Array(size * per * w.keyFrames.length);
  let next = 0;
  for (const b of w.keyBlocks) {
    expect(b.first).toBe(next);
    out.set(bytes(b[field].subarray(0, per * b.count)), size * per * next);
    next += b.count;
  }
  expect(next).toBe(w.keyFrames.length);
  return out;
}

/**
 * A wire packed without tangents (the fast path's, `tangents: false`) with
 * each object's filled in (keys.ts fillTangents, as its timelines do when
 * first evaluated in catmull-rom), after checking that it did leave them
 * out: every Catmull-Rom and squad field still zero. Any other wire as it
 * is. Copies; the wire is not written.
 */
function withTangents(w: SceneWire): SceneWire {
  if (w.tangents !== false) return w;
  const blocks = w.keyBlocks.map((b) => ({ ...b, data: b.data.slice() }));
  let block = 0;
  for (let i = 0; i + 1 < w.keyStart.length; i++) {
    const a = w.keyStart[i], e = w.keyStart[i + 1];
    while (a >= blocks[block].first + blocks[block].count) block++;
    const b = blocks[block], view = b.data.subarray(STRIDE * (a - b.first), STRIDE * (e - b.first));
    for (let k = 0; k < e - a; k++) {
      for (let f = DT; f < M; f++) expect(view[k * STRIDE + f]).toBe(0);
      expect(view[k * STRIDE + ARC + 2]).toBe(0);
      expect(view[k * STRIDE + ARC + 3]).toBe(0);
    }
    fillTangents(view, Array.from(w.keyFrames.subarray(a, e)));
  }
  const { tangents: _left, ...rest } = w;
  return { ...rest, keyBlocks: blocks };
}

/** The two wires hold the same scene and the same keys, bit for bit, fields in the same order (the fast one's tangents filled in). */
function expectSame(first: SceneWire, second: SceneWire): void {
  const fast = withTangents(first), slow = withTangents(second);
  expect(fast.scene).toEqual(slow.scene);
  expect(Object.keys(fast.scene)).toEqual(Object.keys(slow.scene));
  fast.scene.objects.forEach((o, i) => expect(Object.keys(o)).toEqual(Object.keys(slow.scene.objects[i])));
  for (const k of ['keyStart', 'keyFrames'] as const) expect(bytes(fast[k])).toEqual(bytes(slow[k]));
  expect(joined(fast, 'matrices')).toEqual(joined(slow, 'matrices'));
  expect(joined(fast, 'data')).toEqual(joined(slow, 'data'));
  expect(joined(fast, 'flips')).toEqual(joined(slow, 'flips'));
  expect(fast.keyEases).toEqual(slow.keyEases);
}

/** The fast path gives up on `text`, which parseScene rejects, and the worker's reply carries parseScene's own errors. */
function expectLeftToParseScene(text: string, name: string, label: string): void {
  expect(packScene(text, name), label).toBeNull();
  const slow = parseScene(text, name);
  expect(slow.ok, label).toBe(false);
  expect(parseReply(text, name).reply, label).toEqual({ ok: false, errors: slow.ok ? [] : slow.errors });
}

describe('packScene (the parse worker fast path)', () => {
  it('packs random valid scenes exactly as parseScene + toWire do', () => {
    fc.assert(fc.property(sceneDoc, (doc) => {
      const t = text(doc);
      const fast = packScene(t, 'gen.json');
      // the one case of a valid file it leaves to parseScene: escapes in the text and a colon in some string
      const unsure = t.includes('\\') && strings(doc).some((x) => x.includes(':'));
      expect(fast === null).toBe(unsure);
      const reply = parseReply(t, 'gen.json').reply;
      if (!reply.ok) throw new Error('a valid scene was refused');
      if (fast) expect(fast.wire.tangents).toBe(false);
      if (fast) expectSame(fast.wire, reference(t));
      expectSame(reply.wire, reference(t));
    }), { numRuns: 200 });
  });

  it('gives the same wire, or the same giving up, whatever the chunks the text arrives in', () => {
    const texts = fc.oneof(sceneDoc.map(text), fc.constantFrom(...cases.map(textOf)), sceneDoc.map((d) => text(d).replace('},{', '}{')), sceneDoc.map((d) => text(d).replace(/\]\}$/, ',]}')));
    fc.assert(fc.property(texts, fc.array(fc.double({ min: 0, max: 1, noNaN: true }), { maxLength: 12 }), (t, cuts) => {
      const at = [...new Set(cuts.map((x) => Math.floor(x * t.length)))].sort((a, b) => a - b);
      const p = new ScenePacker();
      let from = 0;
      for (const c of [...at, t.length]) {
        p.push(t.slice(from, c));
        from = c;
      }
      const whole = packScene(t, 'gen.json');
      const chunked = p.finish('gen.json');
      expect(chunked === null).toBe(whole === null);
      if (whole && chunked) expectSame(chunked.wire, whole.wire);
    }), { numRuns: 300 });
  });

  it('splits keys into blocks without splitting an object, and the page rebuilds the same timelines', async () => {
    const d = base();
    d.objects = Array.from({ length: 1500 }, (_, i) => ({
      name: `o${i}`, parent: null, mesh: 'Cube', matrix: tr(i, 0, 0),
      ...(i % 97 === 0 ? {} : { keyframes: Array.from({ length: 7 }, (_, k) => ({ frame: 3 * k, matrix: tr(i, k * k, -k) })) }),
    }));
    const t = JSON.stringify(d);
    const fast = packScene(t, 'big.json');
    expect(fast).not.toBeNull();
    expect(fast!.wire.keyBlocks.length).toBe(2);
    const [one, two] = fast!.wire.keyBlocks;
    expect(fast!.wire.keyStart).toContain(two.first); // the second block starts at an object's first key
    expect(one.count).toBeLessThanOrEqual(8192);
    expect(fast!.transfer.length).toBe(8);
    expectSame(fast!.wire, reference(t));
    const r = parseScene(t, 'big.json');
    if (!r.ok) throw new Error('invalid');
    const back = await fromWire(structuredClone(fast!.wire, { transfer: fast!.transfer }), async () => {});
    const x = new Float64Array(16), y = new Float64Array(16);
    for (const i of [0, 1169, 1170, 1171, 1499]) {
      expect(back.objects[i].timeline.keys()).toEqual(r.scene.objects[i].timeline.keys());
      for (let f = -1; f < 20; f += 0.9) expect(back.objects[i].timeline.evaluate(y, f, 'catmull-rom')).toEqual(r.scene.objects[i].timeline.evaluate(x, f, 'catmull-rom'));
    }
  });

  it('fromWire(parseReply(text)) has the keys of parseScene(text): frames, matrices (-0 last row stored as 0), eases', async () => {
    const d = base();
    d.version = 2;
    d.objects[0].keyframes = [
      { frame: 0, matrix: I, ease: 'ease-in' }, { frame: 10, matrix: tr(1, 2, 3), ease: [0.1, -0.5, 0.9, 1.5] }, { frame: 20, matrix: tr(4, 0, 0), ease: 'linear' },
    ];
    const t = JSON.stringify(d).replace('"matrix":[1,0,0,0,', '"matrix":[1,0,0,-0,');
    const r = parseScene(t, 'e.json');
    if (!r.ok) throw new Error('invalid');
    const reply = parseReply(t, 'e.json').reply;
    if (!reply.ok) throw new Error('invalid');
    expect(packScene(t, 'e.json')).not.toBeNull();
    const back = await fromWire(reply.wire, async () => {});
    back.objects.forEach((o, i) => expect(o.timeline.keys()).toEqual(r.scene.objects[i].timeline.keys()));
    expect(back.objects[0].timeline.keys().map((k) => k.ease)).toEqual(['ease-in', [0.1, -0.5, 0.9, 1.5], 'linear']);
    expect(Object.is(back.objects[0].matrix[3], -0)).toBe(true); // the object's own matrix is kept as written
    expect(Object.is(back.objects[0].timeline.matrixAt(0)![3], 0)).toBe(true);
  });

  it('leaves keys out of frame order to parseScene, which sorts them; the reply is the same', () => {
    const d = base();
    d.objects[0].keyframes.reverse();
    const t = JSON.stringify(d);
    expect(packScene(t, 'r.json')).toBeNull();
    const reply = parseReply(t, 'r.json').reply;
    expect(reply.ok).toBe(true);
    if (reply.ok) expectSame(reply.wire, reference(t));
  });

  it('gives up on every bad file; the reply carries the errors parseScene gives', () => {
    for (const c of cases) expectLeftToParseScene(textOf(c), 'bad.json', c.name);
  });

  it('sees repeated keys JSON.parse would silently drop, even with colons and escapes in strings', () => {
    const t = JSON.stringify(base());
    const repeats = [
      t.replace('{"frame":24,', '{"frame":24,"frame":25,'),
      t.replace('"name":"Test"', '"name":"x","name":"Test"'),
      t.replace('"name":"Test"', '"name":"a:b","name":"Test"'),
      // an escaped colon in a kept string balances the count of a dropped property: the fast path must still give up
      t.replace('"name":"Test"', '"name":"dropped","name":"T\\u003aest"'),
    ];
    for (const r of repeats) expectLeftToParseScene(r, 'dup.json', r.slice(0, 80));
  });

  it('gives up on objects arrays that are not JSON between their elements, or not objects, or twice at the root', () => {
    const t = JSON.stringify(base());
    const broken = [
      t.replace('},{"name":"Arm"', '}{"name":"Arm"'),
      t.replace('},{"name":"Arm"', '},,{"name":"Arm"'),
      t.replace('}],"cameras"', '},],"cameras"'),
      t.replace('"objects":[', '"objects":[,'),
      t.replace('"objects":[', '"objects":[1,'),
      t.replace('"objects":[', '"objects":[\u000b'),
      t.replace('"cameras":', '"objects":[],"cameras":'),
      t.slice(0, t.indexOf('"cameras"')),
    ];
    for (const b of broken) {
      expect(packScene(b, 'b.json'), b.slice(0, 60)).toBeNull();
      expect(parseReply(b, 'b.json').reply.ok).toBe(false);
    }
  });

  it('reads escapes, a byte-order mark and __proto__-like names as parseScene does', () => {
    const d = base();
    d.name = 'tab\there "quoted" \u00e9';
    d.objects[2].name = '__proto__';
    d.objects[1].name = 'constructor';
    d.objects[2].parent = 'constructor';
    const t = '\ufeff' + JSON.stringify(d).replace('"name":"Red"', '"name":"R\\u0065d"');
    const fast = packScene(t, 'esc.json');
    expect(fast).not.toBeNull();
    expectSame(fast!.wire, reference(t));
    expect(fast!.wire.scene.materials[0].name).toBe('Red');
    const colon = JSON.stringify({ ...d, name: 'a:b\n' });
    expect(packScene(colon, 'esc.json')).toBeNull(); // a colon in a text with escapes: the count cannot be trusted
    expect(parseReply(colon, 'esc.json').reply.ok).toBe(true);
  });
});
