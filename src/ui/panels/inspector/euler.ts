// Rotation matrix <-> Euler angles in degrees for the inspector, XYZ order as
// Blender uses it: R = Rz(z) * Ry(y) * Rx(x) (rotate about X first).
// Matrices are 3x3, column-major (element row r, column c at [c * 3 + r]).
// Invariants: eulerFromMat3 returns y in [-90, 90] and x, z in (-180, 180];
// at gimbal lock (|y| = 90) it sets z = 0 and puts the whole twist in x.
// mat3FromEuler(eulerFromMat3(R)) reproduces R for any rotation R.
// Cost: a handful of trig calls, no allocation.

const DEG = Math.PI / 180;

/** Writes the XYZ Euler angles (degrees) of rotation `r` into `out` and returns it. */
export function eulerFromMat3(out: Float64Array | number[], r: ArrayLike<number>): Float64Array | number[] {
  const r00 = r[0], r10 = r[1], r20 = r[2];
  const r11 = r[4], r21 = r[5];
  const r12 = r[7], r22 = r[8];
  const sy = Math.max(-1, Math.min(1, -r20));
  const y = Math.asin(sy);
  let x: number, z: number;
  if (Math.abs(sy) < 0.9999999) {
    x = Math.atan2(r21, r22);
    z = Math.atan2(r10, r00);
  } else {
    x = Math.atan2(-r12, r11);
    z = 0;
  }
  out[0] = clean(x / DEG);
  out[1] = clean(y / DEG);
  out[2] = clean(z / DEG);
  return out;
}

/** Writes the rotation matrix of XYZ Euler angles `e` (degrees) into `out` and returns it. */
export function mat3FromEuler(out: Float64Array | number[], e: ArrayLike<number>): Float64Array | number[] {
  const ca = Math.cos(e[0] * DEG), sa = Math.sin(e[0] * DEG);
  const cb = Math.cos(e[1] * DEG), sb = Math.sin(e[1] * DEG);
  const cg = Math.cos(e[2] * DEG), sg = Math.sin(e[2] * DEG);
  out[0] = cg * cb;
  out[1] = sg * cb;
  out[2] = -sb;
  out[3] = cg * sb * sa - sg * ca;
  out[4] = sg * sb * sa + cg * ca;
  out[5] = cb * sa;
  out[6] = cg * sb * ca + sg * sa;
  out[7] = sg * sb * ca - cg * sa;
  out[8] = cb * ca;
  return out;
}

/** Rounds float noise (1e-13) to zero and -180 to 180 so the fields read cleanly. */
function clean(deg: number): number {
  const v = Math.abs(deg) < 1e-9 ? 0 : deg;
  return v <= -180 + 1e-9 ? 180 : v;
}
