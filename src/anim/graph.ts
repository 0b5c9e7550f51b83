// Scene-graph helpers: a parents-first processing order found without
// recursion (so a 5,000-deep chain is fine), children lists, and the affine
// matrix product on flat Float64Array buffers addressed by offset.
// Invariants: every parent index is -1 or a valid node; no cycles (checked).
// Cost: order O(n) once per graph; multiplyAffine 36 multiplies, no allocation.

/** Parents-first order of the nodes and their children, for a parent array (-1 = root). */
export interface GraphOrder {
  /** Node indices such that each node comes after its parent. */
  order: Int32Array;
  /** Children of each node, in index order. */
  children: number[][];
}

/** Builds the processing order; throws RangeError on a bad parent index or a cycle. */
export function graphOrder(parents: ArrayLike<number>): GraphOrder {
  const n = parents.length;
  const children: number[][] = Array.from({ length: n }, () => []);
  const order = new Int32Array(n);
  let tail = 0;
  for (let i = 0; i < n; i++) {
    const p = parents[i];
    if (p === -1) order[tail++] = i;
    else if (Number.isInteger(p) && p >= 0 && p < n && p !== i) children[p].push(i);
    else throw new RangeError(`node ${i} has an invalid parent ${p}`);
  }
  for (let head = 0; head < tail; head++) {
    for (const c of children[order[head]]) order[tail++] = c;
  }
  if (tail < n) throw new RangeError('the parent links contain a cycle');
  return { order, children };
}

/**
 * out[o..o+16) = a[ao..ao+16) · b[bo..bo+16) for affine column-major matrices
 * (last row 0 0 0 1). Reads everything before writing, so out may alias a or b.
 */
export function multiplyAffine(
  out: Float64Array, o: number, a: Float64Array, ao: number, b: Float64Array, bo: number,
): void {
  const a0 = a[ao], a1 = a[ao + 1], a2 = a[ao + 2];
  const a4 = a[ao + 4], a5 = a[ao + 5], a6 = a[ao + 6];
  const a8 = a[ao + 8], a9 = a[ao + 9], a10 = a[ao + 10];
  const a12 = a[ao + 12], a13 = a[ao + 13], a14 = a[ao + 14];
  const b0 = b[bo], b1 = b[bo + 1], b2 = b[bo + 2];
  const b4 = b[bo + 4], b5 = b[bo + 5], b6 = b[bo + 6];
  const b8 = b[bo + 8], b9 = b[bo + 9], b10 = b[bo + 10];
  const b12 = b[bo + 12], b13 = b[bo + 13], b14 = b[bo + 14];
  out[o] = a0 * b0 + a4 * b1 + a8 * b2;
  out[o + 1] = a1 * b0 + a5 * b1 + a9 * b2;
  out[o + 2] = a2 * b0 + a6 * b1 + a10 * b2;
  out[o + 3] = 0;
  out[o + 4] = a0 * b4 + a4 * b5 + a8 * b6;
  out[o + 5] = a1 * b4 + a5 * b5 + a9 * b6;
  out[o + 6] = a2 * b4 + a6 * b5 + a10 * b6;
  out[o + 7] = 0;
  out[o + 8] = a0 * b8 + a4 * b9 + a8 * b10;
  out[o + 9] = a1 * b8 + a5 * b9 + a9 * b10;
  out[o + 10] = a2 * b8 + a6 * b9 + a10 * b10;
  out[o + 11] = 0;
  out[o + 12] = a0 * b12 + a4 * b13 + a8 * b14 + a12;
  out[o + 13] = a1 * b12 + a5 * b13 + a9 * b14 + a13;
  out[o + 14] = a2 * b12 + a6 * b13 + a10 * b14 + a14;
  out[o + 15] = 1;
}

/** Copies 16 numbers from a[ao..] to out[o..]. */
export function copyMatrix(out: Float64Array, o: number, a: Float64Array, ao: number): void {
  // Unrolled: V8 runs the 16-step loop at about twice the cost (a per-frame path: holds, roots).
  out[o] = a[ao]; out[o + 1] = a[ao + 1]; out[o + 2] = a[ao + 2]; out[o + 3] = a[ao + 3];
  out[o + 4] = a[ao + 4]; out[o + 5] = a[ao + 5]; out[o + 6] = a[ao + 6]; out[o + 7] = a[ao + 7];
  out[o + 8] = a[ao + 8]; out[o + 9] = a[ao + 9]; out[o + 10] = a[ao + 10]; out[o + 11] = a[ao + 11];
  out[o + 12] = a[ao + 12]; out[o + 13] = a[ao + 13]; out[o + 14] = a[ao + 14]; out[o + 15] = a[ao + 15];
}

/** Whether 16 numbers at out[o..] equal a[ao..] exactly. */
export function sameMatrix(out: Float64Array, o: number, a: Float64Array, ao: number): boolean {
  for (let i = 0; i < 16; i++) if (out[o + i] !== a[ao + i]) return false;
  return true;
}
