// Which shown element each entry of a new sorted list can take over, so a
// list of elements keyed by sorted numbers (the timeline strip's key markers)
// follows a change by touching only what changed: an added key inserts one
// element, a removed key removes one, a key list of other frames rewrites the
// elements in place. Pure (no DOM), so it is tested in node.
// Invariants: an entry present in both lists keeps its element; the element
// indices taken are strictly increasing, so the kept elements stay in order
// and none has to move; an old element whose value is gone is reused in place
// by a new value at its position, else removed.
// Cost: O(old + next) time, one Map and one Set of the old and new values.

/**
 * For each entry of `next` (sorted, distinct), the index in `old` (sorted,
 * distinct) of the element it takes over, or -1 for a fresh element. Old
 * indices that no entry takes are the elements to remove.
 */
export function reuseSorted(old: readonly number[], next: readonly number[]): Int32Array {
  const out = new Int32Array(next.length).fill(-1);
  const at = new Map<number, number>();
  for (let k = 0; k < old.length; k++) at.set(old[k], k);
  const wanted = new Set(next);
  let i = 0; // the first old index not yet taken or passed
  for (let j = 0; j < next.length; j++) {
    const k = at.get(next[j]);
    if (k !== undefined) {
      out[j] = k; // its own element (the old ones between are gone)
      i = k + 1;
    } else if (i < old.length && !wanted.has(old[i])) out[j] = i++; // a gone value's element, rewritten in place
  }
  return out;
}
