// A small deterministic generator (mulberry32) for the digest fixtures
// (digest.ts, eased-digest.ts): the same seed gives the same numbers on
// every machine. No side effects on import.

/** Numbers in [0, 1) from `seed`, the same sequence every time. */
export function random(seed: number): () => number {
  let a = seed;
  return () => {
    a = (a + 0x6d2b79f5) | 0;
    let t = Math.imul(a ^ (a >>> 15), 1 | a);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
