// A pure Wavefront OBJ reader for the meshes a scene file embeds: `v`, `vn`
// and `f` statements (faces as v, v/vt, v//vn or v/vt/vn, negative indices
// counting back from the latest vertex), polygons triangulated as fans.
// Texture coordinates are read past; other statements (o, g, s, usemtl,
// mtllib, l, p, ...) are ignored. Smooth, area-weighted normals are computed
// for corners that name none.
// Invariants: output arrays are flat (3 floats per vertex, 3 indices per
// triangle); every index is in range; normals are unit length.
// Cost: O(text length); one Map entry per distinct (position, normal) pair.

/** A triangle mesh ready for upload. */
export interface MeshData {
  positions: Float32Array;
  normals: Float32Array;
  indices: Uint32Array;
}

/** Result of {@link parseObj}: the mesh, or the problems, each naming its line. */
export type ObjResult = { ok: true; mesh: MeshData } | { ok: false; errors: string[] };

interface Corner {
  v: number;
  n: number;
}

class ObjReader {
  readonly positions: number[] = [];
  readonly normals: number[] = [];
  readonly corners: Corner[] = [];
  readonly errors: string[] = [];
  line = 0;

  statement(words: string[]): void {
    const kind = words[0];
    if (kind === 'v') this.vector(words, this.positions, 'v', 3, 3, 7);
    else if (kind === 'vn') this.vector(words, this.normals, 'vn', 3, 3, 3);
    else if (kind === 'f') this.face(words);
  }

  error(message: string): void {
    if (this.errors.length < 20) this.errors.push(`line ${this.line}: ${message}`);
  }

  vector(words: string[], out: number[], kind: string, keep: number, min: number, max: number): void {
    const values = words.slice(1).map(Number);
    const count = values.length;
    if (count < min || count > max) {
      this.error(`"${kind}" needs ${min === max ? min : `${min} to ${max}`} numbers, got ${count}`);
      return;
    }
    if (values.some((x) => !Number.isFinite(x))) {
      this.error(`"${kind}" has a value that is not a number: ${words.slice(1).join(' ')}`);
      return;
    }
    for (let i = 0; i < keep; i++) out.push(values[i]);
  }

  face(words: string[]): void {
    if (words.length < 4) {
      this.error(`a face needs at least 3 corners, got ${words.length - 1}`);
      return;
    }
    const corners: Corner[] = [];
    for (const word of words.slice(1)) {
      const corner = this.corner(word);
      if (!corner) return;
      corners.push(corner);
    }
    for (let i = 1; i + 1 < corners.length; i++) this.corners.push(corners[0], corners[i], corners[i + 1]);
  }

  corner(word: string): Corner | null {
    const parts = word.split('/');
    if (parts.length > 3 || parts[0] === '') {
      this.error(`cannot read the face corner "${word}" (expected v, v/vt, v//vn or v/vt/vn)`);
      return null;
    }
    const v = this.index(parts[0], this.positions.length / 3, 'vertex');
    const n = parts.length === 3 && parts[2] !== '' ? this.index(parts[2], this.normals.length / 3, 'normal') : -1;
    return v === null || n === null ? null : { v, n };
  }

  index(text: string, count: number, what: string): number | null {
    if (!/^-?\d+$/.test(text)) {
      this.error(`"${text}" is not a ${what} index`);
      return null;
    }
    const i = Number(text);
    const resolved = i < 0 ? count + i : i - 1;
    if (i === 0 || resolved < 0 || resolved >= count) {
      const noun = what === 'vertex' ? (count === 1 ? 'vertex' : 'vertices') : count === 1 ? 'normal' : 'normals';
      this.error(`${what} index ${i} is out of range (${count} ${noun} so far)`);
      return null;
    }
    return resolved;
  }
}

/** Parses OBJ text into a triangle mesh, or reports what is wrong (at most 20 lines). */
export function parseObj(text: string): ObjResult {
  const reader = new ObjReader();
  const lines = text.split(/\r?\n/);
  for (let i = 0; i < lines.length; i++) {
    reader.line = i + 1;
    const hash = lines[i].indexOf('#');
    const words = (hash >= 0 ? lines[i].slice(0, hash) : lines[i]).trim().split(/\s+/);
    if (words[0] !== '') reader.statement(words);
  }
  if (reader.errors.length > 0) return { ok: false, errors: reader.errors };
  if (reader.corners.length === 0) return { ok: false, errors: ['no faces ("f" lines)'] };
  return { ok: true, mesh: build(reader) };
}

function build(reader: ObjReader): MeshData {
  const smooth = smoothNormals(reader.positions, reader.corners);
  const ids = new Map<number, number>();
  const positions: number[] = [];
  const normals: number[] = [];
  const indices = new Uint32Array(reader.corners.length);
  const normalCount = reader.normals.length / 3;
  reader.corners.forEach((c, k) => {
    const key = c.v * (normalCount + 1) + c.n + 1;
    let id = ids.get(key);
    if (id === undefined) {
      id = ids.size;
      ids.set(key, id);
      for (let j = 0; j < 3; j++) positions.push(reader.positions[3 * c.v + j]);
      const src = c.n >= 0 ? reader.normals : smooth;
      pushUnit(normals, src, 3 * (c.n >= 0 ? c.n : c.v));
    }
    indices[k] = id;
  });
  return { positions: Float32Array.from(positions), normals: Float32Array.from(normals), indices };
}

/** Per-position sums of the (area-weighted) normals of the triangles using it. */
function smoothNormals(p: number[], corners: Corner[]): number[] {
  const out = new Array<number>(p.length).fill(0);
  for (let k = 0; k < corners.length; k += 3) {
    const a = 3 * corners[k].v, b = 3 * corners[k + 1].v, c = 3 * corners[k + 2].v;
    const ux = p[b] - p[a], uy = p[b + 1] - p[a + 1], uz = p[b + 2] - p[a + 2];
    const vx = p[c] - p[a], vy = p[c + 1] - p[a + 1], vz = p[c + 2] - p[a + 2];
    const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    for (const i of [a, b, c]) {
      out[i] += nx;
      out[i + 1] += ny;
      out[i + 2] += nz;
    }
  }
  return out;
}

function pushUnit(out: number[], src: number[], i: number): void {
  const x = src[i], y = src[i + 1], z = src[i + 2];
  const len = Math.hypot(x, y, z);
  if (len > 0 && Number.isFinite(len)) out.push(x / len, y / len, z / len);
  else out.push(0, 1, 0);
}
