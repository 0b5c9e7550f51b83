// glTF mesh primitives -> Wavefront OBJ text for the scene file (positions,
// normals, triangles; the scene model stores meshes as OBJ). Triangle strips
// and fans become triangle lists; a primitive without normals gets flat
// face normals, as the glTF specification asks of viewers. Points and lines
// have no place in the scene model and are left out (noted by the caller).
// Invariants: every written index is in range (accessors were checked when
// the file was read); numbers are written with the fewest digits (at most 9)
// that read back as the same float32. Cost: O(vertices + triangles), one string join.
import type { Primitive } from '@gltf-transform/core';

/** glTF primitive modes that hold triangles. */
const TRIANGLES = 4;
const STRIP = 5;
const FAN = 6;

/** Whether a primitive's mode holds triangles. */
export function isTriangles(p: Primitive): boolean {
  const mode = p.getMode();
  return mode === TRIANGLES || mode === STRIP || mode === FAN;
}

/** The shortest decimal (6 to 9 significant digits) that reads back as the same float32 `x`. */
function num(x: number): string {
  if (Number.isInteger(x)) return String(x);
  const a = Math.abs(x);
  if (a >= 1e-5 && a < 1e7) {
    const e = Math.floor(Math.log10(a));
    for (let d = 6; d <= 9; d++) {
      const p = 10 ** (d - 1 - e);
      const r = Math.round(x * p) / p;
      if (Math.fround(r) === x) return String(r);
    }
  }
  return String(x);
}

/** Triangle corner indices of a triangle-mode primitive. */
function triangleIndices(p: Primitive, vertexCount: number): ArrayLike<number> {
  const raw = p.getIndices()?.getArray() ?? Uint32Array.from({ length: vertexCount }, (_, i) => i);
  const mode = p.getMode();
  if (mode === TRIANGLES) return raw;
  const out: number[] = [];
  for (let i = 2; i < raw.length; i++) {
    if (mode === FAN) out.push(raw[0], raw[i - 1], raw[i]);
    else if (i % 2 === 0) out.push(raw[i - 2], raw[i - 1], raw[i]);
    else out.push(raw[i - 1], raw[i - 2], raw[i]);
  }
  return out;
}

/** OBJ text of the triangle primitives, merged (each keeps its own vertices). */
export function primitivesToObj(primitives: readonly Primitive[]): string {
  const lines: string[] = [];
  let vBase = 1;
  let nBase = 1;
  for (const p of primitives) {
    const pos = p.getAttribute('POSITION');
    if (!pos) continue;
    const count = pos.getCount();
    const el = [0, 0, 0];
    const positions = new Float64Array(count * 3);
    for (let i = 0; i < count; i++) {
      pos.getElement(i, el);
      positions.set(el, i * 3);
      lines.push(`v ${num(el[0])} ${num(el[1])} ${num(el[2])}`);
    }
    const idx = triangleIndices(p, count);
    const normal = p.getAttribute('NORMAL');
    if (normal) {
      for (let i = 0; i < count; i++) {
        normal.getElement(i, el);
        lines.push(`vn ${num(el[0])} ${num(el[1])} ${num(el[2])}`);
      }
      for (let i = 0; i + 2 < idx.length; i += 3) {
        const a = idx[i] + vBase, b = idx[i + 1] + vBase, c = idx[i + 2] + vBase;
        lines.push(`f ${a}//${a - vBase + nBase} ${b}//${b - vBase + nBase} ${c}//${c - vBase + nBase}`);
      }
      nBase += count;
    } else {
      for (let i = 0; i + 2 < idx.length; i += 3) {
        const n = faceNormal(positions, idx[i], idx[i + 1], idx[i + 2]);
        lines.push(`vn ${num(n[0])} ${num(n[1])} ${num(n[2])}`);
        lines.push(`f ${idx[i] + vBase}//${nBase} ${idx[i + 1] + vBase}//${nBase} ${idx[i + 2] + vBase}//${nBase}`);
        nBase++;
      }
    }
    vBase += count;
  }
  return lines.join('\n') + '\n';
}

function faceNormal(p: Float64Array, a: number, b: number, c: number): number[] {
  const ux = p[b * 3] - p[a * 3], uy = p[b * 3 + 1] - p[a * 3 + 1], uz = p[b * 3 + 2] - p[a * 3 + 2];
  const vx = p[c * 3] - p[a * 3], vy = p[c * 3 + 1] - p[a * 3 + 1], vz = p[c * 3 + 2] - p[a * 3 + 2];
  const n = [uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx];
  const len = Math.hypot(n[0], n[1], n[2]);
  return len > 0 ? n.map((x) => x / len) : [0, 1, 0];
}
