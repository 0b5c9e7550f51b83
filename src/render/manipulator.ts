// Manipulator drawing: translate arrows (shaft + cone), rotate rings (tori) and
// scale handles (shaft + box) along the three basis axes, plus a hub, at a
// constant size on screen. The layout constants and hit testing live in
// manipulate.ts (pure) so what is drawn is exactly what is hit.
// Invariants: handle i runs along basis column i; parts are built along +Y in
// a handle frame whose columns are (b[i+2], b[i], b[i+1]) (a cyclic permutation,
// so a right-handed basis stays right-handed). Drawn after everything else with
// the depth buffer cleared, in the shader's flat "handle" mode.
// Cost: at most 7 instances and 5 draw calls per pane; no allocation.
import type { Manipulator, Mat4Like } from './frame';
import type { MeshCatalog, MeshData } from './mesh';
import { cone, cube, cylinder, sphere, torus } from './primitives';
import { HANDLE, manipulatorScale } from './manipulate';
import type { Instanceable, InstanceBatch } from './instances';

/** The meshes the handles are built from, keyed by the names the parts use. */
export function handleMeshes(): Map<string, MeshData> {
  return new Map<string, MeshData>([
    ['shaft', cylinder(12)],
    ['cone', cone(24)],
    ['box', cube()],
    ['ring', torus(HANDLE.ringRadius, HANDLE.ringTube, 96, 8)],
    ['hub', sphere(16, 8)],
  ]);
}

/** Axis colours X, Y, Z and the hovered highlight. */
export const AXIS_COLORS = [
  new Float32Array([0.93, 0.27, 0.3]),
  new Float32Array([0.45, 0.85, 0.25]),
  new Float32Array([0.28, 0.52, 0.98]),
] as const;
const HOVER = new Float32Array([1, 0.86, 0.2]);
const HUB = new Float32Array([0.92, 0.92, 0.92]);

interface Part extends Instanceable {
  world: Float64Array;
  color: Float32Array;
}

const part = (mesh: string): Part => ({ mesh, world: new Float64Array(16), color: HUB, shininess: 1 });
const arrowParts: Part[] = [part('shaft'), part('shaft'), part('shaft'), part('cone'), part('cone'), part('cone'), part('hub')];
const scaleParts: Part[] = [part('shaft'), part('shaft'), part('shaft'), part('box'), part('box'), part('box'), part('hub')];
const ringParts: Part[] = [part('ring'), part('ring'), part('ring'), part('hub')];

/**
 * Writes a part's world matrix: the handle frame of axis `i` (basis columns
 * scaled by the world handle length `s`, origin `o`) times T(0, y, 0)·S(sx, sy, sz).
 */
function place(out: Float64Array, o: ArrayLike<number>, b: ArrayLike<number>, i: number, s: number, y: number, sx: number, sy: number, sz: number): void {
  for (let c = 0; c < 3; c++) {
    const col = c === 0 ? (i + 2) % 3 : c === 1 ? i : (i + 1) % 3;
    const k = s * (c === 0 ? sx : c === 1 ? sy : sz);
    out[4 * c] = b[3 * col] * k;
    out[4 * c + 1] = b[3 * col + 1] * k;
    out[4 * c + 2] = b[3 * col + 2] * k;
    out[4 * c + 3] = 0;
  }
  for (let r = 0; r < 3; r++) out[12 + r] = o[r] + s * y * b[3 * i + r];
  out[15] = 1;
}

/** The hub: a small sphere at the origin (its radius, in handle lengths). */
function placeHub(p: Part, o: ArrayLike<number>, b: ArrayLike<number>, s: number, radius: number): void {
  place(p.world, o, b, 1, s, 0, 2 * radius, 2 * radius, 2 * radius);
  p.color = HUB;
}

/**
 * Fills the part list for a manipulator whose handles are `s` world units long
 * and returns it (module-level storage, reused every call).
 */
export function manipulatorParts(m: Manipulator, s: number): readonly Instanceable[] {
  const o = m.origin, b = m.basis;
  if (m.kind === 'rotate') {
    for (let i = 0; i < 3; i++) {
      place(ringParts[i].world, o, b, i, s, 0, 1, 1, 1);
      ringParts[i].color = m.hovered === i ? HOVER : AXIS_COLORS[i];
    }
    placeHub(ringParts[3], o, b, s, 0.035);
    return ringParts;
  }
  const parts = m.kind === 'translate' ? arrowParts : scaleParts;
  const tipStart = m.kind === 'translate' ? HANDLE.coneStart : HANDLE.boxStart;
  const shaft = 2 * HANDLE.shaftRadius;
  const tip = m.kind === 'translate' ? 2 * HANDLE.coneRadius : 1 - HANDLE.boxStart;
  for (let i = 0; i < 3; i++) {
    const color = m.hovered === i ? HOVER : AXIS_COLORS[i];
    place(parts[i].world, o, b, i, s, (HANDLE.shaftStart + tipStart) / 2, shaft, tipStart - HANDLE.shaftStart, shaft);
    place(parts[3 + i].world, o, b, i, s, (tipStart + 1) / 2, tip, 1 - tipStart, tip);
    parts[i].color = parts[3 + i].color = color;
  }
  placeHub(parts[6], o, b, s, 0.05);
  return parts;
}

/** Packs a pane's manipulator into `batch` against the catalog of handleMeshes(). Returns the instance count. */
export function packManipulator(
  batch: InstanceBatch, m: Manipulator, view: Mat4Like, proj: Mat4Like, paneHeight: number, catalog: MeshCatalog,
): number {
  const s = manipulatorScale(m.origin, view, proj, paneHeight, m.size);
  if (!(s > 0) || !Number.isFinite(s)) return 0;
  return batch.pack(manipulatorParts(m, s), catalog, null);
}

/** warmManipulator's stand-in: a manipulator 5 units in front of an identity view, seen by a 60-degree-ish projection. */
const WARM_ORIGIN = [0, 0, -5];
const WARM_BASIS = [1, 0, 0, 0, 1, 0, 0, 0, 1];
const WARM_VIEW = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
const WARM_PROJ = [1, 0, 0, 0, 0, 1.7, 0, 0, 0, 0, -1, -1, 0, 0, -0.2, 0];

/**
 * Packs a stand-in manipulator of every kind into `batch` (then empties it),
 * so the packing code has run before the first selection shows a real one.
 */
export function warmManipulator(batch: InstanceBatch, catalog: MeshCatalog): void {
  for (const kind of ['translate', 'rotate', 'scale'] as const) {
    for (let r = 0; r < 4; r++) packManipulator(batch, { kind, origin: WARM_ORIGIN, basis: WARM_BASIS, size: 100, hovered: r - 1 }, WARM_VIEW, WARM_PROJ, 600, catalog);
  }
  batch.count = batch.groupCount = 0;
}

