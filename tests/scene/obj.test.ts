// The Wavefront OBJ reader: statement forms, fan triangulation, negative
// indices, computed smooth normals, and errors naming their line.
import { describe, expect, it } from 'vitest';
import { type MeshData, parseObj } from '../../src/scene';

function mesh(text: string): MeshData {
  const r = parseObj(text);
  if (!r.ok) throw new Error(r.errors.join('\n'));
  return r.mesh;
}

describe('parseObj', () => {
  it('reads a quad with v//vn corners and triangulates it as a fan', () => {
    const m = mesh('# quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1 4//1\n');
    expect(Array.from(m.positions)).toEqual([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0]);
    expect(Array.from(m.normals)).toEqual([0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1]);
    expect(Array.from(m.indices)).toEqual([0, 1, 2, 0, 2, 3]);
  });

  it('reads v/vt/vn and v/vt corners, negative indices, and ignores other statements', () => {
    const text = 'mtllib x.mtl\no thing\ng part\ns 1\nusemtl red\nv 0 0 0\nv 2 0 0\nv 0 2 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 2\nf -3/1/-1 -2/2/-1 -1/3/-1\nf 1/1 2/2 3/3\nl 1 2\n';
    const m = mesh(text);
    expect(m.indices.length).toBe(6);
    // First face has its normal (normalised), second shares positions but gets a computed normal.
    expect(Array.from(m.normals.slice(0, 3))).toEqual([0, 0, 1]);
    expect(m.positions.length / 3).toBe(6);
    expect(Array.from(m.normals.slice(9, 12))).toEqual([0, 0, 1]);
  });

  it('computes area-weighted smooth normals when none are given', () => {
    // Two faces of a unit cube corner sharing vertex 1: normals +z and +x average to (1,0,1)/sqrt2 there.
    const m = mesh('v 0 0 0\nv 1 0 0\nv 1 1 0\nv 1 0 -1\nf 1 2 3\nf 2 4 3\n');
    const n = Array.from(m.normals.slice(3, 6));
    expect(n[0]).toBeCloseTo(Math.SQRT1_2, 6);
    expect(n[1]).toBeCloseTo(0, 6);
    expect(n[2]).toBeCloseTo(Math.SQRT1_2, 6);
    expect(Array.from(m.normals.slice(0, 3))).toEqual([0, 0, 1]);
  });

  it('accepts CRLF line ends, comments, vertex colours and w', () => {
    const m = mesh('v 0 0 0 1\r\nv 1 0 0 0.5 0.5 0.5\r\nv 0 1 0 # top\r\nf 1 2 3\r\n');
    expect(Array.from(m.positions)).toEqual([0, 0, 0, 1, 0, 0, 0, 1, 0]);
  });

  it('reports every bad line with its number', () => {
    expect(parseObj('v 0 0\nv 1 0 x\nvn 1 0\nf 1 2\nf 1/2/3/4 1 1\nf a b c\nf 0 1 1\n')).toEqual({
      ok: false,
      errors: [
        'line 1: "v" needs 3 to 7 numbers, got 2',
        'line 2: "v" has a value that is not a number: 1 0 x',
        'line 3: "vn" needs 3 numbers, got 2',
        'line 4: a face needs at least 3 corners, got 2',
        'line 5: cannot read the face corner "1/2/3/4" (expected v, v/vt, v//vn or v/vt/vn)',
        'line 6: "a" is not a vertex index',
        'line 7: vertex index 0 is out of range (0 vertices so far)',
      ],
    });
    expect(parseObj('v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//2 2//1 3//1\n')).toEqual({
      ok: false, errors: ['line 5: normal index 2 is out of range (1 normal so far)'],
    });
  });

  it('needs at least one face', () => {
    expect(parseObj('v 0 0 0\n')).toEqual({ ok: false, errors: ['no faces ("f" lines)'] });
  });
});
