// The studio's view camera: which scene camera it starts from (`=` / `-`),
// and the orbit (`o`) or fly (`f`) controller the user drives with the mouse
// and the fly keys. Until the user moves it, the view is exactly the scene
// camera (roll and all); the first move hands the pose to the controller.
// Invariants: switching between orbit and fly keeps the current pose;
// `version` grows whenever the view changes, so the frame loop redraws only
// then; a scene without cameras gets a default camera looking at the origin.
// Cost: O(1) per call, no allocation after construction.
import {
  FlyController, OrbitController, perspective, viewFromCamera, type KeyState, type SceneCamera,
} from '../../render/camera';

/** A scene camera with its display name. */
export interface NamedCamera extends SceneCamera {
  readonly name: string;
}

/** The camera used when a scene has none: 12 units out, looking down at the origin. */
export const DEFAULT_CAMERA: NamedCamera = {
  name: 'Default',
  matrix: lookAtOrigin(7, 6, 11),
  fovY: 45,
  near: 0.1,
  far: 1000,
};

/** The view camera. */
export class CameraRig {
  /** Grows on every change of the view. */
  version = 0;
  private cameras: readonly NamedCamera[] = [DEFAULT_CAMERA];
  private index = 0;
  private mode: 'orbit' | 'fly' = 'orbit';
  private moved = false;
  private readonly orbit = new OrbitController();
  private readonly flyer = new FlyController();
  private readonly pose = new Float64Array(16);
  /** `matrices` bound to this rig, for callers that take a function (no closure per frame). */
  readonly matricesFn = (view: Float64Array, proj: Float64Array, aspect: number): void => this.matrices(view, proj, aspect);

  /** Replaces the scene cameras (an empty list gets the default camera) and views the first. */
  setCameras(cameras: readonly NamedCamera[]): void {
    this.cameras = cameras.length > 0 ? cameras : [DEFAULT_CAMERA];
    this.select(0);
  }

  /** Views scene camera `index` (wrapping), dropping any navigation. */
  select(index: number): void {
    const n = this.cameras.length;
    this.index = ((index % n) + n) % n;
    this.moved = false;
    this.version++;
  }

  /** Steps to the next (+1) or previous (-1) scene camera. */
  cycle(step: number): void {
    this.select(this.index + step);
  }

  get cameraName(): string {
    return this.cameras[this.index].name;
  }

  get cameraIndex(): number {
    return this.index;
  }

  get cameraCount(): number {
    return this.cameras.length;
  }

  get navMode(): 'orbit' | 'fly' {
    return this.mode;
  }

  /** Switches navigation, keeping the current pose. */
  setNavMode(mode: 'orbit' | 'fly'): void {
    if (mode === this.mode) return;
    this.cameraMatrix(this.pose);
    this.mode = mode;
    if (this.moved) this.takeOver(this.pose);
    this.version++;
  }

  /** Mouse drag: orbit about the target, or look around when flying. */
  drag(dx: number, dy: number): void {
    this.begin();
    if (this.mode === 'orbit') this.orbit.orbit(dx, dy);
    else this.flyer.look(dx, dy);
    this.version++;
  }

  /** Middle drag: slide the view in its plane. */
  pan(dx: number, dy: number, heightPx: number): void {
    this.begin();
    if (this.mode === 'orbit') this.orbit.pan(dx, dy, heightPx, this.fovY);
    else this.slide(-dx * 0.01 * this.flyer.speed, dy * 0.01 * this.flyer.speed, 0);
    this.version++;
  }

  /** Wheel steps (positive: away). */
  zoom(steps: number): void {
    this.begin();
    if (this.mode === 'orbit') this.orbit.zoom(steps * 100);
    else this.slide(0, 0, steps * 0.5 * this.flyer.speed);
    this.version++;
  }

  /** Held fly keys for dt seconds; returns whether the view moved. */
  keys(state: KeyState, dt: number): boolean {
    this.begin();
    const changed = this.mode === 'orbit' ? this.orbit.update(state, dt) : this.flyer.update(state, dt);
    if (changed) this.version++;
    return changed;
  }

  get fovY(): number {
    return this.cameras[this.index].fovY;
  }

  /** The camera-to-world matrix of the view. */
  cameraMatrix(out: Float64Array): Float64Array {
    if (!this.moved) {
      const m = this.cameras[this.index].matrix;
      for (let i = 0; i < 16; i++) out[i] = m[i];
      return out;
    }
    return this.mode === 'orbit' ? this.orbit.cameraMatrix(out) : this.flyer.cameraMatrix(out);
  }

  /** View and projection matrices for a pane of the given aspect (width / height). */
  matrices(outView: Float64Array, outProj: Float64Array, aspect: number): void {
    viewFromCamera(outView, this.cameraMatrix(this.pose));
    const c = this.cameras[this.index];
    perspective(outProj, c.fovY, aspect, c.near, c.far);
  }

  private begin(): void {
    if (this.moved) return;
    this.takeOver(this.cameras[this.index].matrix);
    this.moved = true;
  }

  private takeOver(m: ArrayLike<number>): void {
    this.orbit.setFromCameraMatrix(m);
    this.flyer.setFromCameraMatrix(m);
  }

  private slide(right: number, up: number, back: number): void {
    const r = this.flyer.rotation, p = this.flyer.position;
    for (let k = 0; k < 3; k++) p[k] += right * r[k] + up * r[3 + k] + back * r[6 + k];
  }
}

/** Camera-to-world matrix of a camera at (x, y, z) looking at the origin with +Y up. */
function lookAtOrigin(x: number, y: number, z: number): Float64Array {
  const d = Math.hypot(x, y, z);
  const bz = [x / d, y / d, z / d];
  const rl = Math.hypot(bz[2], bz[0]);
  const bx = [bz[2] / rl, 0, -bz[0] / rl];
  const by = [bz[1] * bx[2] - bz[2] * bx[1], bz[2] * bx[0] - bz[0] * bx[2], bz[0] * bx[1] - bz[1] * bx[0]];
  return Float64Array.from([...bx, 0, ...by, 0, ...bz, 0, x, y, z, 1]);
}
