// The convert command (design.md 3.7) through main() with an in-memory file
// system: exit codes 0 / 1 / 2, notes on stderr one per line, the report's
// shape, .gltf written with its .bin, XML OBJ paths resolved against the
// folder holding data/.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { type ConvertIO, main } from '../../src/cli/convert';
import { validate } from '../io/fixtures';

function memory(files: Record<string, Uint8Array | string>): ConvertIO & { files: Map<string, Uint8Array | string>; out: string; err: string } {
  const fs = new Map(Object.entries(files));
  const io = {
    files: fs, out: '', err: '',
    stdout: (t: string) => void (io.out += t),
    stderr: (t: string) => void (io.err += t),
    readFile: (p: string) => {
      const v = fs.get(p);
      if (v === undefined) throw Object.assign(new Error('nope'), { code: 'ENOENT' });
      return typeof v === 'string' ? new TextEncoder().encode(v) : v;
    },
    exists: (p: string) => fs.has(p),
    writeFile: (p: string, d: Uint8Array | string) => void fs.set(p, d),
  };
  return io;
}

const turn = readFileSync(join(import.meta.dirname, '../../public/scenes/turn.json'), 'utf8');

describe('convert', () => {
  it('json -> glb: exit 0, a valid file, one note per stderr line, the report', async () => {
    const io = memory({ 'turn.json': turn });
    expect(await main(['turn.json', 'out/turn.glb', '--report', 'r.json'], io)).toBe(0);
    const bytes = io.files.get('out/turn.glb') as Uint8Array;
    expect((await validate(bytes)).issues.numErrors).toBe(0);
    const report = JSON.parse(io.files.get('r.json') as string);
    expect(Object.keys(report)).toEqual(['source', 'target', 'notes']);
    expect([report.source, report.target]).toEqual(['turn.json', 'out/turn.glb']);
    expect(report.notes.map((n: { object: string; kind: string }) => `${n.object}:${n.kind}`)).toEqual([
      'Linear matrix:keyed-every-frame', 'Polar slerp:keyed-every-frame', 'Catmull-Rom:keyed-every-frame', 'Key:light', 'Fill:light',
    ]);
    expect(report.notes[0].maxError).toBeGreaterThan(0);
    expect(io.err.trim().split('\n')).toHaveLength(5);
    expect(io.err.split('\n')[3]).toBe('Key: light: lights are not written (core glTF 2.0 has none; KHR_lights_punctual is not used)');
  });

  it('glb -> json -> gltf with its .bin, and back', async () => {
    const io = memory({ 'turn.json': turn });
    expect(await main(['turn.json', 't.glb'], io)).toBe(0);
    expect(await main(['t.glb', 't.json', '--fps=24'], io)).toBe(0);
    expect(await main(['t.json', 'dir/t.gltf'], io)).toBe(0);
    const json = JSON.parse(io.files.get('dir/t.gltf') as string);
    expect(json.buffers[0].uri).toBe('t.bin');
    expect(io.files.has('dir/t.bin')).toBe(true);
    expect(await main(['dir/t.gltf', 't2.json'], io)).toBe(0);
    expect(JSON.parse(io.files.get('t2.json') as string).objects.map((o: { name: string }) => o.name)).toContain('Catmull-Rom');
  });

  it('xml: OBJ paths resolve against the folder that holds data/', async () => {
    const xml = '<scene><mesh><name>M</name><data><file>data/meshes/m.obj</file></data></mesh><object><name>O</name><data><mesh>M</mesh></data></object></scene>';
    const io = memory({ 'proj/data/scenes/s.xml': xml, 'proj/data/meshes/m.obj': 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' });
    expect(await main(['proj/data/scenes/s.xml', 's.json'], io)).toBe(0);
    expect(io.err).toBe('');
    expect(JSON.parse(io.files.get('s.json') as string).meshes[0].name).toBe('M');
  });

  it('invalid input: exit 2 with FILE: path: problem lines, nothing written', async () => {
    const io = memory({ 'bad.glb': 'hello world!' });
    expect(await main(['bad.glb', 'x.json'], io)).toBe(2);
    expect(io.err).toBe('bad.glb: (root): not a GLB file: it starts with "hell", expected "glTF"\n');
    expect(io.files.has('x.json')).toBe(false);
  });

  it('an unreadable input or output: exit 1', async () => {
    const io = memory({});
    expect(await main(['missing.glb', 'x.json'], io)).toBe(1);
    expect(io.err).toBe('convert: cannot read missing.glb: no such file or directory\n');
    const io2 = memory({ 'turn.json': turn });
    io2.writeFile = () => { throw Object.assign(new Error('x'), { code: 'EACCES' }); };
    expect(await main(['turn.json', 'x.glb'], io2)).toBe(1);
    expect(io2.err).toBe('convert: cannot write x.glb: permission denied\n');
  });

  it('usage errors: exit 2', async () => {
    const io = memory({});
    expect(await main(['a.json'], io)).toBe(2);
    expect(io.err.split('\n')[0]).toBe('convert: expected IN and OUT, got 1 file name(s)');
    expect(await main(['a.json', 'b.xml'], memory({}))).toBe(2);
    expect(await main(['a.json', 'b.glb', '--fps', 'zero'], memory({}))).toBe(2);
  });
});
