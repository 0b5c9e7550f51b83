// OBJ text for the example meshes that the built-ins cannot show: a letter F
// (chiral, so a mirror image is visibly different) and a paper dart (shows
// which way it faces). Flat normals are written per face (v//vn).
// Invariants: faces are counter-clockwise seen from outside. Cost: build time.

type V3 = [number, number, number];

const AXES: { n: V3; u: V3; v: V3 }[] = [
  { n: [1, 0, 0], u: [0, 0, -1], v: [0, 1, 0] },
  { n: [-1, 0, 0], u: [0, 0, 1], v: [0, 1, 0] },
  { n: [0, 1, 0], u: [1, 0, 0], v: [0, 0, -1] },
  { n: [0, -1, 0], u: [1, 0, 0], v: [0, 0, 1] },
  { n: [0, 0, 1], u: [1, 0, 0], v: [0, 1, 0] },
  { n: [0, 0, -1], u: [-1, 0, 0], v: [0, 1, 0] },
];

/** OBJ text of boxes given as [min, max] corners, with one normal per face direction. */
function boxes(list: [V3, V3][], title: string): string {
  const lines = [`# ${title}`, ...AXES.map((a) => `vn ${a.n.join(' ')}`)];
  let count = 0;
  for (const [lo, hi] of list) {
    const c = lo.map((x, i) => (x + hi[i]) / 2);
    const h = lo.map((x, i) => (hi[i] - x) / 2);
    AXES.forEach((a, k) => {
      const corner = (su: number, sv: number) => [0, 1, 2].map((i) => c[i] + h[i] * (a.n[i] + su * a.u[i] + sv * a.v[i]));
      for (const [su, sv] of [[-1, -1], [1, -1], [1, 1], [-1, 1]]) lines.push(`v ${corner(su, sv).map(fmt).join(' ')}`);
      lines.push(`f ${[1, 2, 3, 4].map((j) => `${count + j}//${k + 1}`).join(' ')}`);
      count += 4;
    });
  }
  return lines.join('\n') + '\n';
}

function fmt(x: number): string {
  return String(Math.round(x * 1e4) / 1e4 + 0);
}

/** A letter F about 1 wide and 1.5 tall, 0.3 deep, centred at the origin. */
export const LETTER_F = boxes([
  [[-0.5, -0.75, -0.15], [-0.2, 0.75, 0.15]],
  [[-0.2, 0.45, -0.15], [0.5, 0.75, 0.15]],
  [[-0.2, -0.1, -0.15], [0.3, 0.2, 0.15]],
], 'letter F: stem, top bar, middle bar');

/** A paper dart pointing along +z, wings in the xz plane, a fin on top; two-sided. */
export const DART = [
  '# paper dart, nose at +z',
  'v 0 0 1',
  'v -0.6 0 -0.5',
  'v 0 0 -0.3',
  'v 0.6 0 -0.5',
  'v 0 0.32 -0.5',
  'vn 0 1 0',
  'vn 0 -1 0',
  'vn 1 0 0',
  'vn -1 0 0',
  'f 1//1 3//1 2//1',
  'f 1//1 4//1 3//1',
  'f 1//2 2//2 3//2',
  'f 1//2 3//2 4//2',
  'f 1//3 3//3 5//3',
  'f 1//4 5//4 3//4',
  '',
].join('\n');
