// The bake command: options, output shape and numbers, and its failures
// (exit 2, nothing on stdout, one line per problem on stderr), both through
// main() with injected I/O and as a spawned process.
import { describe, expect, it } from 'vitest';
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { type BakeIO, main } from '../../src/cli/bake';
import { parseArgs } from '../../src/cli/args';
import { bakeFrames } from '../../src/cli/output';

const I = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
const RZ180 = [-1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1, 0, 4, 0, 0, 1];
const SCENE = JSON.stringify({
  format: 'inbetween-scene', version: 1,
  timeline: { fps: 24, start: 0, end: 4 },
  objects: [
    { name: 'Spin', parent: null, mesh: 'Cube', matrix: I, keyframes: [{ frame: 0, matrix: I }, { frame: 4, matrix: RZ180 }] },
    { name: 'Moon', parent: 'Spin', mesh: 'Sphere', matrix: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 2, 0, 1] },
  ],
});

interface Run {
  code: number;
  out: string;
  err: string;
  files: Map<string, string>;
}

function run(argv: string[], files: Record<string, string> = { 'scene.json': SCENE }): Run {
  const r: Run = { code: -1, out: '', err: '', files: new Map(Object.entries(files)) };
  const io: BakeIO = {
    stdout: (t) => { r.out += t; },
    stderr: (t) => { r.err += t; },
    readFile: (p) => {
      const text = r.files.get(p);
      if (text === undefined) throw Object.assign(new Error(`ENOENT: ${p}`), { code: 'ENOENT' });
      return text;
    },
    writeFile: (p, t) => { r.files.set(p, t); },
  };
  r.code = main(argv, io);
  return r;
}

describe('bake main()', () => {
  it('bakes local matrices over the timeline range by default', () => {
    const r = run(['scene.json']);
    expect([r.code, r.err]).toEqual([0, '']);
    const json = JSON.parse(r.out);
    expect(Object.keys(json)).toEqual(['frames', 'objects']);
    expect(json.frames).toEqual([0, 1, 2, 3, 4]);
    expect(Object.keys(json.objects)).toEqual(['Spin', 'Moon']);
    expect(json.objects.Spin[0]).toEqual(I);
    expect(json.objects.Spin[4]).toEqual(RZ180);
    expect(json.objects.Spin[2].slice(12, 15)).toEqual([2, 0, 0]);
    expect(json.objects.Moon).toHaveLength(5);
  });

  it('--mode overrides every object; --frames and --step choose frames; --world adds world matrices', () => {
    const r = run(['scene.json', '--mode', 'linear-matrix', '--frames=-2:2', '--step=2', '--world']);
    expect(r.code).toBe(0);
    const json = JSON.parse(r.out);
    expect(json.frames).toEqual([-2, 0, 2]);
    expect(json.objects.Spin[2]).toEqual([0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 2, 0, 0, 1]);
    expect(json.world.Moon[2]).toEqual([0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 2, 0, 0, 1]);
    expect(json.world.Moon[0]).toEqual([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 2, 0, 1]);
  });

  it('writes plain JSON numbers (no -0) and sub-frames', () => {
    const r = run(['scene.json', '--frames', '0:1', '--step', '0.25']);
    expect(r.out).not.toMatch(/-0[,\]]/);
    expect(JSON.parse(r.out).frames).toEqual([0, 0.25, 0.5, 0.75, 1]);
  });

  it('honours per-key eases (design.md 3.3): ease-in-out, hold, and step ignoring them', () => {
    const eased = JSON.stringify({
      format: 'inbetween-scene', version: 2,
      timeline: { fps: 24, start: 0, end: 8 },
      objects: [{ name: 'Box', parent: null, mesh: 'Cube', matrix: I, keyframes: [
        { frame: 0, matrix: I, ease: 'ease-in-out' },
        { frame: 4, matrix: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 8, 0, 0, 1], ease: 'hold' },
        { frame: 8, matrix: I },
      ] }],
    });
    const r = run(['e.json', '--frames', '0:8'], { 'e.json': eased });
    expect([r.code, r.err]).toEqual([0, '']);
    const x = JSON.parse(r.out).objects.Box.map((m: number[]) => m[12]);
    // 8 x ease-in-out(1/4), exact value 8 x 0.12916193104731981164
    expect(Math.abs(x[1] - 1.0332954483785584931)).toBeLessThan(1e-11);
    expect(Math.abs(x[2] - 4)).toBeLessThan(1e-11);
    expect(Math.abs(x[3] - 6.9667045516214415069)).toBeLessThan(1e-11);
    expect(x.slice(4)).toEqual([8, 8, 8, 8, 0]);
    const step = JSON.parse(run(['e.json', '--mode', 'step'], { 'e.json': eased }).out).objects.Box.map((m: number[]) => m[12]);
    expect(step).toEqual([0, 0, 0, 0, 8, 8, 8, 8, 0]);
  });

  it('--out writes the file and nothing to stdout', () => {
    const r = run(['--out', 'baked.json', 'scene.json']);
    expect([r.code, r.out, r.err]).toEqual([0, '', '']);
    expect(JSON.parse(r.files.get('baked.json') as string).frames).toHaveLength(5);
  });

  it('an invalid scene: exit 2, nothing on stdout, one line per problem', () => {
    const bad = JSON.parse(SCENE);
    bad.objects[0].keyframes[1].matrix = I.slice(1);
    bad.objects[1].parent = 'Sun';
    const r = run(['robot.json'], { 'robot.json': JSON.stringify(bad) });
    expect([r.code, r.out]).toEqual([2, '']);
    expect(r.err).toBe([
      'robot.json: objects[0].keyframes[1].matrix: expected 16 finite numbers, got 15',
      'robot.json: objects[1].parent: no object named "Sun"',
      '',
    ].join('\n'));
  });

  it('not JSON and missing files are clear one-line errors', () => {
    const r = run(['x.json'], { 'x.json': '{"format": ' });
    expect([r.code, r.out, r.err]).toEqual([2, '', 'x.json: (root): not valid JSON: line 1, column 12: expected a value, found the end of the file\n']);
    const missing = run(['nope.json']);
    expect([missing.code, missing.out, missing.err]).toEqual([2, '', 'bake: cannot read nope.json: no such file or directory\n']);
  });

  it('usage errors exit 2 with the usage text on stderr', () => {
    for (const argv of [['scene.json', '--speed', '2'], ['scene.json', '--step', '0'], ['scene.json', '--step=-1'], ['--mode', 'slerp', 'scene.json'], [], ['a.json', 'b.json'], ['scene.json', '--frames', '5:1'], ['scene.json', '--world=yes'], ['scene.json', '--out']]) {
      const r = run(argv);
      expect([r.code, r.out]).toEqual([2, '']);
      expect(r.err).toMatch(/^bake: .+\nusage: npm run --silent bake -- SCENE\.json/);
    }
    expect(run(['--help']).code).toBe(0);
  });
});

describe('bake arguments', () => {
  it('parses both forms and reports problems in words', () => {
    const ok = parseArgs(['s.json', '--mode=step', '--frames', '-5:20', '--step', '0.5', '--world', '--out=o.json']);
    expect(ok).toEqual({ ok: true, options: { scene: 's.json', mode: 'step', frames: [-5, 20], step: 0.5, world: true, out: 'o.json', help: false } });
    expect(parseArgs(['--', '-odd.json'])).toMatchObject({ ok: true, options: { scene: '-odd.json' } });
    expect(parseArgs(['s.json', '--frames=1'])).toEqual({ ok: false, message: '--frames needs A:B with two numbers, got "1"' });
    expect(parseArgs(['s.json', '--mode', 'x'])).toEqual({ ok: false, message: 'unknown mode "x" (modes: step, linear-matrix, polar-slerp, catmull-rom)' });
    expect(parseArgs(['s.json', '-x'])).toEqual({ ok: false, message: 'unknown option -x' });
    expect(parseArgs(['s.json', '--step', 'abc'])).toEqual({ ok: false, message: '--step needs a positive number, got "abc"' });
  });

  it('computes frames on a grid without drift', () => {
    expect(bakeFrames(0, 1, 0.1)).toEqual([0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1]);
    expect(bakeFrames(-5, -3, 1)).toEqual([-5, -4, -3]);
    expect(bakeFrames(0, 10, 4)).toEqual([0, 4, 8]);
    expect(bakeFrames(3, 3, 1)).toEqual([3]);
  });
});

describe('bake as a process', () => {
  const dir = mkdtempSync(join(tmpdir(), 'bake-'));
  const scene = join(dir, 'scene.json');
  writeFileSync(scene, SCENE);
  const bake = (args: string[]) => spawnSync('npx', ['tsx', 'src/cli/bake.ts', ...args], { encoding: 'utf8', cwd: join(import.meta.dirname, '../..') });

  it('prints JSON and exits 0; writes --out files', () => {
    const out = join(dir, 'out.json');
    const r = bake([scene, '--frames=-1:1', '--world', `--out=${out}`]);
    expect([r.status, r.stdout, r.stderr]).toEqual([0, '', '']);
    expect(JSON.parse(readFileSync(out, 'utf8')).frames).toEqual([-1, 0, 1]);
    const text = execFileSync('npx', ['tsx', 'src/cli/bake.ts', scene, '--step', '2'], { encoding: 'utf8', cwd: join(import.meta.dirname, '../..') });
    expect(JSON.parse(text).frames).toEqual([0, 2, 4]);
  });

  it('fails with exit 2 and no stack trace for a bad scene, a missing file and a bad option', () => {
    const bad = join(dir, 'bad.json');
    writeFileSync(bad, SCENE.replace('"version":1', '"version":3'));
    const r = bake([bad]);
    expect([r.status, r.stdout, r.stderr]).toEqual([2, '', `${bad}: version: unsupported version 3 (supported versions: 1, 2)\n`]);
    const missing = bake([join(dir, 'missing.json')]);
    expect([missing.status, missing.stdout]).toEqual([2, '']);
    expect(missing.stderr).toBe(`bake: cannot read ${join(dir, 'missing.json')}: no such file or directory\n`);
    const option = bake([scene, '--fast']);
    expect([option.status, option.stdout]).toEqual([2, '']);
    expect(option.stderr).not.toMatch(/\bat .+:\d+:\d+/);
  });
});
