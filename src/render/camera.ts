// Cameras: projection from a scene camera, and the two interactive controllers
// of the original framework — orbit (mouse drag orbits, wheel zooms, pan) and
// fly (w a s d move, Shift / Space down / up, q / e roll, arrows turn). Pure
// double-precision math; no DOM (the UI feeds key codes and pointer deltas).
// Invariants: camera matrices are camera-to-world, column-major, the camera
// looks down its -Z with +Y up; view = inverse(camera). Controllers keep their
// pose orthonormal. Motion is per second of frame time (dt), clamped to 0.1 s
// so a stalled tab does not teleport. Cost: O(1) per call, no allocation.
import { mat4 } from 'gl-matrix';

/** A scene camera as the scene file stores it. */
export interface SceneCamera {
  /** Camera-to-world matrix, column-major. */
  matrix: ArrayLike<number>;
  /** Vertical field of view in degrees. */
  fovY: number;
  near: number;
  far: number;
}

/** Perspective projection (OpenGL clip space) from a vertical field of view in degrees. */
export function perspective(out: Float64Array, fovYDeg: number, aspect: number, near: number, far: number): Float64Array {
  mat4.perspective(out, (fovYDeg * Math.PI) / 180, aspect, near, far);
  return out;
}

/** World-to-camera matrix of a camera-to-world matrix; identity if it is singular. */
export function viewFromCamera(out: Float64Array, cameraToWorld: ArrayLike<number>): Float64Array {
  for (let i = 0; i < 16; i++) out[i] = cameraToWorld[i];
  if (!mat4.invert(out, out)) mat4.identity(out);
  return out;
}

/** View and projection of a scene camera for a viewport of the given aspect (width / height). */
export function sceneCameraMatrices(outView: Float64Array, outProj: Float64Array, camera: SceneCamera, aspect: number): void {
  viewFromCamera(outView, camera.matrix);
  perspective(outProj, camera.fovY, aspect, camera.near, camera.far);
}

/** Which movement keys are held. The UI sets these from key events with `setKey`. */
export interface KeyState {
  forward: boolean;
  back: boolean;
  left: boolean;
  right: boolean;
  down: boolean;
  up: boolean;
  rollLeft: boolean;
  rollRight: boolean;
  turnLeft: boolean;
  turnRight: boolean;
  turnUp: boolean;
  turnDown: boolean;
}

/** A key state with nothing held. */
export function createKeyState(): KeyState {
  return {
    forward: false, back: false, left: false, right: false, down: false, up: false,
    rollLeft: false, rollRight: false, turnLeft: false, turnRight: false, turnUp: false, turnDown: false,
  };
}

const KEY_FIELDS: Record<string, keyof KeyState> = {
  KeyW: 'forward', KeyS: 'back', KeyA: 'left', KeyD: 'right',
  ShiftLeft: 'down', ShiftRight: 'down', Space: 'up',
  KeyQ: 'rollLeft', KeyE: 'rollRight',
  ArrowLeft: 'turnLeft', ArrowRight: 'turnRight', ArrowUp: 'turnUp', ArrowDown: 'turnDown',
};

/**
 * Records a key (a KeyboardEvent.code such as 'KeyW', 'ShiftLeft', 'ArrowUp') going
 * down or up. Returns true when the code is a camera key.
 */
export function setKey(state: KeyState, code: string, down: boolean): boolean {
  const field = Object.prototype.hasOwnProperty.call(KEY_FIELDS, code) ? KEY_FIELDS[code] : undefined;
  if (field === undefined) return false;
  state[field] = down;
  return true;
}

/** Clears every key (call on window blur so no key sticks). */
export function clearKeys(state: KeyState): void {
  for (const field of Object.values(KEY_FIELDS)) state[field] = false;
}

/** Whether any camera key is held (the app keeps drawing frames while true). */
export function anyKey(state: KeyState): boolean {
  for (const field of Object.values(KEY_FIELDS)) if (state[field]) return true;
  return false;
}

const axis = (state: KeyState, plus: keyof KeyState, minus: keyof KeyState) => (state[plus] ? 1 : 0) - (state[minus] ? 1 : 0);
const clampDt = (dt: number) => Math.min(Math.max(dt, 0), 0.1);

/**
 * Turntable camera around a target: yaw about world +Y, pitch (elevation,
 * clamped to ±89°), distance. At yaw = pitch = 0 it sits on +Z of the target looking -Z.
 */
export class OrbitController {
  readonly target = new Float64Array(3);
  yaw = 0;
  pitch = 0;
  distance = 10;
  /** Radians per pixel of drag. */
  orbitRate = 0.005;
  /** Radians per second for arrow keys and a / d. */
  turnRate = 1.5;

  /**
   * Starts from a camera pose. The target is the point straight ahead nearest the
   * world origin, or `focus` units ahead when given (and always at least 0.1 ahead).
   */
  setFromCameraMatrix(m: ArrayLike<number>, focus?: number): void {
    const len = Math.hypot(m[8], m[9], m[10]) || 1;
    const bx = m[8] / len, by = m[9] / len, bz = m[10] / len;
    let d = focus ?? m[12] * bx + m[13] * by + m[14] * bz;
    if (!(d > 0.1)) d = focus === undefined ? Math.max(Math.hypot(m[12], m[13], m[14]), 10) : 0.1;
    this.distance = d;
    this.pitch = Math.asin(Math.max(-1, Math.min(1, by)));
    this.yaw = Math.atan2(bx, bz);
    this.clampPitch();
    this.target[0] = m[12] - d * bx;
    this.target[1] = m[13] - d * by;
    this.target[2] = m[14] - d * bz;
  }

  /** Drag by (dx, dy) pixels: right turns the scene right, down raises the camera. */
  orbit(dx: number, dy: number): void {
    this.yaw -= dx * this.orbitRate;
    this.pitch += dy * this.orbitRate;
    this.clampPitch();
  }

  /** Wheel: positive deltaY (scrolling down) moves away; 100 units of delta scale distance by e^0.1. */
  zoom(deltaY: number): void {
    this.distance = Math.max(1e-3, this.distance * Math.exp(deltaY * 0.001));
  }

  /** Moves the target so the point under the pointer follows a drag of (dx, dy) pixels in a pane `height` pixels tall. */
  pan(dx: number, dy: number, height: number, fovYDeg: number): void {
    const perPixel = (2 * this.distance * Math.tan((fovYDeg * Math.PI) / 360)) / height;
    const cy = Math.cos(this.yaw), sy = Math.sin(this.yaw);
    const cp = Math.cos(this.pitch), sp = Math.sin(this.pitch);
    // Camera right = (cos yaw, 0, -sin yaw); camera up = (-sin pitch sin yaw, cos pitch, -sin pitch cos yaw).
    this.target[0] += perPixel * (-dx * cy - dy * sp * sy);
    this.target[1] += perPixel * (dy * cp);
    this.target[2] += perPixel * (dx * sy - dy * sp * cy);
  }

  /**
   * Keys for dt seconds: left / right arrows and a / d orbit around the target,
   * up / down arrows raise / lower the camera, w / s dolly in / out (halving /
   * doubling the distance per second), Shift / Space lower / raise the target by
   * the distance per second. Returns true if the pose changed.
   */
  update(keys: KeyState, dt: number): boolean {
    const t = clampDt(dt);
    const yaw = axis(keys, 'turnRight', 'turnLeft') + axis(keys, 'right', 'left');
    const pitch = axis(keys, 'turnUp', 'turnDown');
    const dolly = axis(keys, 'back', 'forward');
    const lift = axis(keys, 'up', 'down');
    if (!(yaw || pitch || dolly || lift) || t === 0) return false;
    this.yaw += yaw * this.turnRate * t;
    this.pitch += pitch * this.turnRate * t;
    this.clampPitch();
    this.distance = Math.max(1e-3, this.distance * Math.pow(2, dolly * t));
    this.target[1] += lift * this.distance * t;
    return true;
  }

  /** Camera-to-world matrix of the current pose. */
  cameraMatrix(out: Float64Array): Float64Array {
    const cy = Math.cos(this.yaw), sy = Math.sin(this.yaw);
    const cp = Math.cos(this.pitch), sp = Math.sin(this.pitch);
    const bx = cp * sy, by = sp, bz = cp * cy;
    out[0] = cy; out[1] = 0; out[2] = -sy; out[3] = 0;
    out[4] = -sp * sy; out[5] = cp; out[6] = -sp * cy; out[7] = 0;
    out[8] = bx; out[9] = by; out[10] = bz; out[11] = 0;
    out[12] = this.target[0] + this.distance * bx;
    out[13] = this.target[1] + this.distance * by;
    out[14] = this.target[2] + this.distance * bz;
    out[15] = 1;
    return out;
  }

  /** World-to-camera matrix of the current pose. */
  view(out: Float64Array): Float64Array {
    return viewFromCamera(out, this.cameraMatrix(out));
  }

  private clampPitch(): void {
    const limit = (89 * Math.PI) / 180;
    this.pitch = Math.max(-limit, Math.min(limit, this.pitch));
  }
}

/** Rotates columns i and j of a column-major 3x3 by angle a (a local-axis rotation R · Rk(a)). */
function rotatePair(r: Float64Array, i: number, j: number, a: number): void {
  const c = Math.cos(a), s = Math.sin(a);
  for (let k = 0; k < 3; k++) {
    const u = r[3 * i + k], v = r[3 * j + k];
    r[3 * i + k] = c * u + s * v;
    r[3 * j + k] = c * v - s * u;
  }
}

/** Re-orthonormalizes a column-major 3x3 (z first, then x, then y = z x x). Falls back to identity when degenerate. */
function orthonormalize(r: Float64Array): void {
  const zl = Math.hypot(r[6], r[7], r[8]);
  if (!(zl > 0)) { r.fill(0); r[0] = r[4] = r[8] = 1; return; }
  r[6] /= zl; r[7] /= zl; r[8] /= zl;
  const d = r[0] * r[6] + r[1] * r[7] + r[2] * r[8];
  r[0] -= d * r[6]; r[1] -= d * r[7]; r[2] -= d * r[8];
  let xl = Math.hypot(r[0], r[1], r[2]);
  if (!(xl > 1e-9)) {
    // x was parallel to z: pick any perpendicular.
    const a0 = Math.abs(r[6]) < 0.9 ? 1 : 0, a1 = 1 - a0;
    const dz = a0 * r[6] + a1 * r[7];
    r[0] = a0 - dz * r[6]; r[1] = a1 - dz * r[7]; r[2] = -dz * r[8];
    xl = Math.hypot(r[0], r[1], r[2]);
  }
  r[0] /= xl; r[1] /= xl; r[2] /= xl;
  r[3] = r[7] * r[2] - r[8] * r[1];
  r[4] = r[8] * r[0] - r[6] * r[2];
  r[5] = r[6] * r[1] - r[7] * r[0];
}

/**
 * Free-flying camera: w / s forward / back, a / d left / right, Shift / Space
 * down / up, q / e roll, arrows turn (yaw, pitch), all about and along the
 * camera's own axes; mouse drag looks around.
 */
export class FlyController {
  readonly position = new Float64Array(3);
  /** Camera axes in world space: column-major 3x3, columns x (right), y (up), z (back). */
  readonly rotation = new Float64Array([1, 0, 0, 0, 1, 0, 0, 0, 1]);
  /** World units per second. */
  speed = 5;
  /** Radians per second for arrows and q / e. */
  turnRate = 1.5;
  /** Radians per pixel of drag. */
  lookRate = 0.004;

  /** Starts from a camera pose (scale and shear are removed). */
  setFromCameraMatrix(m: ArrayLike<number>): void {
    for (let c = 0; c < 3; c++) for (let k = 0; k < 3; k++) this.rotation[3 * c + k] = m[4 * c + k];
    orthonormalize(this.rotation);
    this.position[0] = m[12];
    this.position[1] = m[13];
    this.position[2] = m[14];
  }

  /** Keys held for dt seconds. Returns true if the pose changed. */
  update(keys: KeyState, dt: number): boolean {
    const t = clampDt(dt);
    const mx = axis(keys, 'right', 'left'), my = axis(keys, 'up', 'down'), mz = axis(keys, 'back', 'forward');
    const yaw = axis(keys, 'turnLeft', 'turnRight'), pitch = axis(keys, 'turnUp', 'turnDown');
    const roll = axis(keys, 'rollLeft', 'rollRight');
    if (!(mx || my || mz || yaw || pitch || roll) || t === 0) return false;
    const r = this.rotation, step = this.speed * t;
    for (let k = 0; k < 3; k++) this.position[k] += step * (mx * r[k] + my * r[3 + k] + mz * r[6 + k]);
    this.turn(yaw * this.turnRate * t, pitch * this.turnRate * t, roll * this.turnRate * t);
    return true;
  }

  /** Drag by (dx, dy) pixels: right looks right, down looks down. */
  look(dx: number, dy: number): void {
    this.turn(-dx * this.lookRate, -dy * this.lookRate, 0);
  }

  /** Turns about the camera's own y (yaw, left positive), x (pitch, up positive) and z (roll, counter-clockwise positive). */
  turn(yaw: number, pitch: number, roll: number): void {
    if (yaw) rotatePair(this.rotation, 2, 0, yaw);
    if (pitch) rotatePair(this.rotation, 1, 2, pitch);
    if (roll) rotatePair(this.rotation, 0, 1, roll);
    orthonormalize(this.rotation);
  }

  /** Camera-to-world matrix of the current pose. */
  cameraMatrix(out: Float64Array): Float64Array {
    for (let c = 0; c < 3; c++) {
      for (let k = 0; k < 3; k++) out[4 * c + k] = this.rotation[3 * c + k];
      out[4 * c + 3] = 0;
      out[12 + c] = this.position[c];
    }
    out[15] = 1;
    return out;
  }

  /** World-to-camera matrix of the current pose. */
  view(out: Float64Array): Float64Array {
    return viewFromCamera(out, this.cameraMatrix(out));
  }
}
