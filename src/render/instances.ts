// Instance packing: turns draw items (or ghosts) into one interleaved
// Float32Array of per-instance attributes, grouped by mesh and by handedness so
// each group is one instanced draw call with one front-face winding. Pure CPU;
// the GL side (attribute pointers, upload) lives in geometry.ts and shading.ts.
// Invariants: per instance, INSTANCE_FLOATS 32-bit slots: world matrix (16),
// normal matrix (9, the inverse transpose of the world 3x3, computed in double
// precision as the cofactor matrix times sign(det) and scaled to a max element
// of 1, so it is defined even for singular matrices), rgba (4), shininess (1),
// selected flag (1), pick id (1, uint32 = index into the source list). Groups
// are ordered by uploaded mesh (level of detail included), then right-handed
// before mirrored (det < 0). With a view, off-screen items are culled.
// Cost: O(n) per pack (a counting sort); arrays grow geometrically and are
// reused, so steady-state packing allocates nothing. packItems keeps the last
// pack when nothing but the selection flags changed (same items, catalog,
// version and view): an O(n) scan of the flags, rewriting only the changed
// slots, which it lists (`dirty`) so the upload can send just those. Given
// the items that moved since the last pack's version (Pane.movedItems), it
// rewrites just their slots (`rewritten`) as long as each stays in its draw
// group (mesh level and handedness) and in or out of view as it was;
// otherwise it packs anew. Either way the data is what a fresh pack gives.
import type { Mat4Like, MovedItems, Rgb } from './frame';
import type { MeshCatalog } from './mesh';
import { growScreenBounds, lodLevel, projectedRadius, sphereVisible, stretchBounds, type ViewCull } from './culling';

/** 32-bit slots per instance. */
export const INSTANCE_FLOATS = 32;
/** Bytes per instance. */
export const INSTANCE_BYTES = INSTANCE_FLOATS * 4;
/** Slot offsets inside one instance. */
export const SLOT = { world: 0, normal: 16, color: 25, shininess: 29, selected: 30, id: 31 } as const;

/** What the packer reads from a draw item or a ghost. */
export interface Instanceable {
  mesh: string;
  world: Mat4Like;
  offset?: number;
  color: Rgb;
  shininess?: number;
  selected?: boolean;
}

/** Which instances of a pack to take. */
export type PackFilter = 'all' | 'selected';

/** A reusable packed list of instances with its draw groups. */
export class InstanceBatch {
  data = new Float32Array(0);
  ids = new Uint32Array(0);
  /** Instances packed. */
  count = 0;
  /** Items skipped because their mesh is unknown. */
  skipped = 0;
  /** Items left out because they are outside the view. */
  culled = 0;
  /** NDC rectangle [minX, minY, maxX, maxY] covering the packed items (with a view; empty otherwise). */
  readonly screen = new Float64Array(4);
  groupCount = 0;
  groupMesh = new Int32Array(0);
  groupMirrored = new Uint8Array(0);
  groupStart = new Int32Array(0);
  groupLength = new Int32Array(0);
  /** Slots whose selection flag packItems rewrote since the last upload (shading.ts uploadBatch sends them). */
  readonly dirty: number[] = [];
  /** Slots packItems rewrote whole (a moved item) since the last upload (shading.ts uploadBatch sends them). */
  readonly rewritten: number[] = [];
  /** The stream that holds this pack as it is (but for `dirty`); null after a full pack until it is uploaded. */
  sent: object | null = null;
  private keys = new Int32Array(0);
  private order = new Int32Array(0);
  /** Item index -> its slot in the last pack (-1: left out), for the items of the last pack. */
  private slotOf = new Int32Array(0);
  private buckets = new Int32Array(0);
  /** What the last packItems packed: items, catalog, version, view (viewProj, projX, projY, height). */
  private lastItems: unknown = null;
  private lastCatalog: unknown = null;
  private lastVersion = NaN;
  private readonly lastView = new Float64Array(19);

  /** Makes room for n instances and k group keys, growing geometrically. */
  reserve(n: number, keys: number): void {
    if (this.keys.length < n) {
      const cap = Math.max(n, this.keys.length * 2, 16);
      this.data = new Float32Array(cap * INSTANCE_FLOATS);
      this.ids = new Uint32Array(this.data.buffer);
      this.keys = new Int32Array(cap);
      this.order = new Int32Array(cap);
      this.slotOf = new Int32Array(cap);
    }
    if (this.buckets.length < keys + 1) {
      const cap = Math.max(keys + 1, this.buckets.length * 2);
      this.buckets = new Int32Array(cap);
      this.groupMesh = new Int32Array(cap);
      this.groupMirrored = new Uint8Array(cap);
      this.groupStart = new Int32Array(cap);
      this.groupLength = new Int32Array(cap);
    }
  }

  /**
   * Packs `items` (all, or only the selected ones) against the uploaded meshes'
   * catalog. With a `view`, items outside its frustum are left out (`culled`)
   * and each item takes the level of detail its on-screen size calls for.
   * `alpha` < 0 takes opacity from each item's fourth colour component (ghosts);
   * otherwise every instance gets `alpha`. Returns the number of instances packed.
   */
  pack(items: readonly Instanceable[], catalog: MeshCatalog, view: ViewCull | null, filter: PackFilter = 'all', alpha = 1): number {
    const keyCount = 2 * catalog.meshCount;
    this.reserve(items.length, keyCount);
    const buckets = this.buckets;
    buckets.fill(0, 0, keyCount + 1);
    this.skipped = 0;
    this.culled = 0;
    this.screen[0] = this.screen[1] = Infinity;
    this.screen[2] = this.screen[3] = -Infinity;
    for (let i = 0; i < items.length; i++) {
      const key = this.keyOf(items[i], catalog, view, filter);
      this.keys[i] = key;
      if (key >= 0) buckets[key + 1]++;
    }
    for (let k = 0; k < keyCount; k++) buckets[k + 1] += buckets[k];
    this.groupCount = 0;
    for (let k = 0; k < keyCount; k++) {
      const length = buckets[k + 1] - buckets[k];
      if (length === 0) continue;
      const g = this.groupCount++;
      this.groupMesh[g] = k >> 1;
      this.groupMirrored[g] = k & 1;
      this.groupStart[g] = buckets[k];
      this.groupLength[g] = length;
    }
    for (let i = 0; i < items.length; i++) {
      const key = this.keys[i];
      if (key >= 0) {
        this.slotOf[i] = buckets[key];
        this.order[buckets[key]++] = i;
      } else this.slotOf[i] = -1;
    }
    this.count = buckets[keyCount];
    this.sent = this.lastItems = null;
    this.dirty.length = this.rewritten.length = 0;
    for (let slot = 0; slot < this.count; slot++) {
      const index = this.order[slot];
      writeInstance(this.data, this.ids, slot, items[index], index, alpha);
    }
    return this.count;
  }

  /**
   * Packs `items` (all, opaque) as pack() does, unless `version` (a number the
   * caller changes whenever an item's world, mesh or colour may have changed)
   * and the items, catalog and view are those of the last pack: then only the
   * selection flags that differ are rewritten and listed in `dirty`. With
   * `moved` (the items that moved since version moved.since) and a last pack
   * at that version, only the moved items are rewritten (listed in
   * `rewritten`) when none changes its group or visibility.
   */
  packItems(items: readonly Instanceable[], catalog: MeshCatalog, view: ViewCull, version = NaN, moved: MovedItems | null = null): number {
    const v = this.lastView, m = view.viewProj;
    let same = items === this.lastItems && catalog === this.lastCatalog;
    for (let i = 0; i < 19; i++) {
      const x = i < 16 ? m[i] : i < 17 ? view.projX : i < 18 ? view.projY : view.height;
      if (v[i] !== x) same = false;
      v[i] = x;
    }
    if (same && version !== this.lastVersion) {
      same = moved !== null && moved.since === this.lastVersion && this.repackMoved(items, catalog, view, moved);
      if (same) this.lastVersion = version;
    }
    if (!same) {
      this.pack(items, catalog, view);
      this.lastItems = items;
      this.lastCatalog = catalog;
      this.lastVersion = version;
      return this.count;
    }
    for (let slot = 0; slot < this.count; slot++) {
      const at = slot * INSTANCE_FLOATS + SLOT.selected, flag = items[this.order[slot]].selected ? 1 : 0;
      if (this.data[at] !== flag) {
        this.data[at] = flag;
        this.dirty.push(slot);
      }
    }
    return this.count;
  }

  /**
   * Rewrites the slots of the moved items in place, when each keeps the group
   * key (hence slot) it had; false, having written nothing, when one does not.
   */
  private repackMoved(items: readonly Instanceable[], catalog: MeshCatalog, view: ViewCull, moved: MovedItems): boolean {
    const skipped = this.skipped, culled = this.culled;
    let kept = true;
    for (let k = 0; k < moved.count && kept; k++) {
      const i = moved.items[k];
      kept = i >= 0 && i < items.length && this.keyOf(items[i], catalog, view, 'all') === this.keys[i];
    }
    this.skipped = skipped; // an item that stays out stays counted once
    this.culled = culled;
    if (!kept) return false;
    for (let k = 0; k < moved.count; k++) {
      const i = moved.items[k], slot = this.slotOf[i];
      if (slot < 0) continue;
      writeInstance(this.data, this.ids, slot, items[i], i, 1);
      this.rewritten.push(slot);
    }
    return true;
  }

  /** The group key of an item (2 x uploaded mesh index + mirrored), or -1 to leave it out. */
  private keyOf(item: Instanceable, catalog: MeshCatalog, view: ViewCull | null, filter: PackFilter): number {
    if (filter === 'selected' && !item.selected) return -1;
    const slot = catalog.index.get(item.mesh);
    if (slot === undefined) {
      this.skipped++;
      return -1;
    }
    const w = item.world, o = item.offset ?? 0;
    let level = 0;
    if (view) {
      const b = catalog.bounds, bx = b[4 * slot], by = b[4 * slot + 1], bz = b[4 * slot + 2], r = b[4 * slot + 3];
      const x = w[o] * bx + w[o + 4] * by + w[o + 8] * bz + w[o + 12];
      const y = w[o + 1] * bx + w[o + 5] * by + w[o + 9] * bz + w[o + 13];
      const z = w[o + 2] * bx + w[o + 6] * by + w[o + 10] * bz + w[o + 14];
      const stretch = stretchBounds(w, o);
      if (!sphereVisible(view, x, y, z, r * stretch.frobenius)) {
        this.culled++;
        return -1;
      }
      level = lodLevel(projectedRadius(view, x, y, z, r * stretch.column), catalog.levels[slot]);
      growScreenBounds(this.screen, view, x, y, z, r * stretch.frobenius);
    }
    return 2 * (catalog.first[slot] + level) + (determinant3(w, o) < 0 ? 1 : 0);
  }
}

/** Determinant of the upper-left 3x3 of the column-major 4x4 at `o`. */
export function determinant3(m: Mat4Like, o = 0): number {
  return (
    m[o] * (m[o + 5] * m[o + 10] - m[o + 6] * m[o + 9]) -
    m[o + 4] * (m[o + 1] * m[o + 10] - m[o + 2] * m[o + 9]) +
    m[o + 8] * (m[o + 1] * m[o + 6] - m[o + 2] * m[o + 5])
  );
}

const cof = new Float64Array(9);

/**
 * Normal matrix of the world 3x3 at `o` into `out` (column-major 3x3): the
 * inverse transpose up to a positive factor — cofactors times sign(det), scaled
 * so the largest element is 1. An all-zero cofactor matrix gives the identity.
 */
export function normalMatrix(out: Float64Array | Float32Array, m: Mat4Like, o = 0, outOffset = 0): void {
  const a0 = m[o], a1 = m[o + 1], a2 = m[o + 2];
  const b0 = m[o + 4], b1 = m[o + 5], b2 = m[o + 6];
  const c0 = m[o + 8], c1 = m[o + 9], c2 = m[o + 10];
  // Columns of the cofactor matrix: b x c, c x a, a x b.
  cof[0] = b1 * c2 - b2 * c1; cof[1] = b2 * c0 - b0 * c2; cof[2] = b0 * c1 - b1 * c0;
  cof[3] = c1 * a2 - c2 * a1; cof[4] = c2 * a0 - c0 * a2; cof[5] = c0 * a1 - c1 * a0;
  cof[6] = a1 * b2 - a2 * b1; cof[7] = a2 * b0 - a0 * b2; cof[8] = a0 * b1 - a1 * b0;
  const det = a0 * cof[0] + a1 * cof[1] + a2 * cof[2];
  let max = 0;
  for (let k = 0; k < 9; k++) max = Math.max(max, Math.abs(cof[k]));
  if (!(max > 0) || !Number.isFinite(max)) {
    for (let k = 0; k < 9; k++) out[outOffset + k] = k % 4 === 0 ? 1 : 0;
    return;
  }
  const scale = (det < 0 ? -1 : 1) / max;
  for (let k = 0; k < 9; k++) out[outOffset + k] = cof[k] * scale;
}

function writeInstance(data: Float32Array, ids: Uint32Array, slot: number, item: Instanceable, index: number, alpha: number): void {
  const base = slot * INSTANCE_FLOATS;
  const w = item.world, o = item.offset ?? 0;
  for (let k = 0; k < 16; k++) data[base + k] = w[o + k];
  normalMatrix(data, w, o, base + SLOT.normal);
  const c = item.color;
  data[base + SLOT.color] = c[0];
  data[base + SLOT.color + 1] = c[1];
  data[base + SLOT.color + 2] = c[2];
  data[base + SLOT.color + 3] = alpha < 0 ? (c.length > 3 ? c[3] : 1) : alpha;
  data[base + SLOT.shininess] = Math.max(1, item.shininess ?? 32);
  data[base + SLOT.selected] = item.selected ? 1 : 0;
  ids[base + SLOT.id] = index;
}
