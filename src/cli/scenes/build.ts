// Helpers for writing the example scenes in code: transforms from
// translation / axis-angle / scale, a camera-to-world look-at, 4x4 products,
// and a compact way to declare objects and their keys.
// Invariants: matrices are column-major, affine, rounded to 6 decimals (so
// the files stay readable; -0 becomes 0). Cost: trivial, build time only.
import { composeTransform } from '../../math';
import type { Mode } from '../../anim/mode';
import { Timeline } from '../../anim/timeline';
import type { Camera, Light, Material, MeshDecl, Scene, SceneTimeline } from '../../scene';

/** A 3-vector. */
export type V3 = [number, number, number];
/** A column-major 4x4 matrix as 16 numbers. */
export type M4 = number[];

/** Rounds to 6 decimals; -0 becomes 0. */
export function round(m: ArrayLike<number>): M4 {
  return Array.from(m, (x) => Math.round(x * 1e6) / 1e6 + 0);
}

/** Unit quaternion of a turn of `deg` degrees about `axis`. */
export function axisAngle(axis: V3, deg: number): Float64Array {
  const len = Math.hypot(...axis);
  const h = (deg * Math.PI) / 360;
  const s = Math.sin(h) / len;
  return Float64Array.from([axis[0] * s, axis[1] * s, axis[2] * s, Math.cos(h)]);
}

/** T·R·S: translate `t`, rotate by quaternion `q`, scale by `s` (diagonal) or a 3x3 stretch. */
export function trs(t: V3, q: Float64Array = axisAngle([0, 1, 0], 0), s: V3 | number[] = [1, 1, 1]): M4 {
  const stretch = s.length === 9 ? Float64Array.from(s) : Float64Array.from([s[0], 0, 0, 0, s[1], 0, 0, 0, s[2]]);
  return round(composeTransform(new Float64Array(16), Float64Array.from(t), q, stretch));
}

/** The product a·b of affine matrices. */
export function mul(a: M4, b: M4): M4 {
  const out = new Array<number>(16).fill(0);
  for (let c = 0; c < 4; c++) {
    for (let r = 0; r < 4; r++) {
      let sum = 0;
      for (let k = 0; k < 4; k++) sum += a[k * 4 + r] * b[c * 4 + k];
      out[c * 4 + r] = sum;
    }
  }
  return round(out);
}

/** Camera-to-world matrix of a camera at `eye` looking at `target` (down its -z). */
export function lookAt(eye: V3, target: V3, up: V3 = [0, 1, 0]): M4 {
  const z = normalize(sub(eye, target));
  const x = normalize(cross(up, z));
  const y = cross(z, x);
  return round([...x, 0, ...y, 0, ...z, 0, ...eye, 1]);
}

/** Frame basis (x, y, z columns) whose +z points along `forward`, +y as close to `up` as possible. */
export function facing(forward: V3, up: V3 = [0, 1, 0]): number[] {
  const z = normalize(forward);
  const x = normalize(cross(up, z));
  const y = cross(z, x);
  return [...x, ...y, ...z];
}

/** A rotation basis (from facing) plus translation as an affine matrix. */
export function frameAt(basis: number[], t: V3): M4 {
  return round([basis[0], basis[1], basis[2], 0, basis[3], basis[4], basis[5], 0, basis[6], basis[7], basis[8], 0, ...t, 1]);
}

export function sub(a: V3, b: V3): V3 {
  return [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
}

export function cross(a: V3, b: V3): V3 {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

export function normalize(a: V3): V3 {
  const len = Math.hypot(...a);
  return [a[0] / len, a[1] / len, a[2] / len];
}

/** An object as the example builders declare it: a fixed matrix or keys. */
export interface ObjectSpec {
  name: string;
  parent?: string | null;
  mesh?: string | null;
  material?: string | null;
  /** Rest matrix; defaults to the first key's. */
  matrix?: M4;
  keys?: [number, M4][];
  interpolation?: Mode | null;
}

/** Everything an example scene holds, with objects as ObjectSpecs. */
export interface SceneSpec {
  name: string;
  timeline: SceneTimeline;
  background: V3;
  meshes?: MeshDecl[];
  materials: Material[];
  objects: ObjectSpec[];
  cameras: Camera[];
  lights: Light[];
}

/** Builds the runtime scene (validated again when the examples are written). */
export function makeScene(spec: SceneSpec): Scene {
  return {
    ...spec,
    meshes: spec.meshes ?? [],
    objects: spec.objects.map((o) => {
      const keys = o.keys ?? [[spec.timeline.start, o.matrix as M4]];
      return {
        name: o.name,
        parent: o.parent ?? null,
        mesh: o.mesh === undefined ? null : o.mesh,
        material: o.material ?? null,
        matrix: Float64Array.from(o.matrix ?? keys[0][1]),
        timeline: new Timeline(keys.map(([frame, matrix]) => ({ frame, matrix }))),
        interpolation: o.interpolation ?? null,
      };
    }),
  };
}

/** A camera from a look-at. */
export function camera(name: string, eye: V3, target: V3, fovY = 45, up: V3 = [0, 1, 0]): Camera {
  return { name, matrix: Float64Array.from(lookAt(eye, target, up)), fovY, near: 0.1, far: 500 };
}

/** Frames 0, step, 2·step, ... up to end. */
export function every(step: number, end: number, start = 0): number[] {
  const out: number[] = [];
  for (let f = start; f <= end; f += step) out.push(f);
  return out;
}
