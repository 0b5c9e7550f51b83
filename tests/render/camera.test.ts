import { describe, expect, it } from 'vitest';
import { mat4 } from 'gl-matrix';
import {
  anyKey, clearKeys, createKeyState, FlyController, OrbitController, perspective, sceneCameraMatrices, setKey, viewFromCamera,
} from '../../src/render/camera';

const f64 = (n: number) => new Float64Array(n);
const near = (a: ArrayLike<number>, b: ArrayLike<number>, digits = 9) => Array.from(b).forEach((v, i) => expect(a[i]).toBeCloseTo(v, digits));

describe('projection and view', () => {
  it('perspective takes degrees', () => {
    const p = perspective(f64(16), 90, 2, 1, 3);
    expect(p[5]).toBeCloseTo(1, 12);
    expect(p[0]).toBeCloseTo(0.5, 12);
    expect(p[10]).toBeCloseTo(-2, 12); // (far + near) / (near - far)
    expect(p[14]).toBeCloseTo(-3, 12); // 2 far near / (near - far)
    expect(p[11]).toBe(-1);
  });

  it('view is the inverse camera matrix; singular gives identity', () => {
    const cam = mat4.fromTranslation(f64(16), [0, 0, 10]);
    near(viewFromCamera(f64(16), cam), mat4.fromTranslation(f64(16), [0, 0, -10]));
    near(viewFromCamera(f64(16), f64(16)), mat4.identity(f64(16)));
  });

  it('sceneCameraMatrices uses the camera pose, fovY, near and far', () => {
    const view = f64(16), proj = f64(16);
    sceneCameraMatrices(view, proj, { matrix: mat4.fromTranslation(f64(16), [1, 2, 3]), fovY: 90, near: 0.5, far: 50 }, 1);
    expect(Array.from(view.subarray(12, 15))).toEqual([-1, -2, -3]);
    expect(proj[5]).toBeCloseTo(1, 12);
    expect(proj[14]).toBeCloseTo((2 * 50 * 0.5) / (0.5 - 50), 12);
  });
});

describe('keys', () => {
  it('maps the original bindings by KeyboardEvent.code', () => {
    const k = createKeyState();
    expect(setKey(k, 'KeyW', true)).toBe(true);
    expect(setKey(k, 'ShiftRight', true)).toBe(true);
    expect(setKey(k, 'KeyQ', true)).toBe(true);
    expect(setKey(k, 'ArrowLeft', true)).toBe(true);
    expect([k.forward, k.down, k.rollLeft, k.turnLeft, k.back]).toEqual([true, true, true, true, false]);
    expect(setKey(k, 'KeyZ', true)).toBe(false);
    expect(setKey(k, '__proto__', true)).toBe(false);
    expect(setKey(k, 'toString', true)).toBe(false);
    expect(anyKey(k)).toBe(true);
    clearKeys(k);
    expect(anyKey(k)).toBe(false);
  });
});

describe('OrbitController', () => {
  it('starts from a scene camera looking at the origin', () => {
    const cam = mat4.invert(f64(16), mat4.lookAt(f64(16), [0, 5, 10], [0, 0, 0], [0, 1, 0]))!;
    const o = new OrbitController();
    o.setFromCameraMatrix(cam);
    near(o.target, [0, 0, 0]);
    expect(o.distance).toBeCloseTo(Math.sqrt(125), 9);
    expect(o.pitch).toBeCloseTo(Math.atan2(5, 10), 12);
    expect(o.yaw).toBeCloseTo(0, 12);
    near(o.cameraMatrix(f64(16)), cam);
    near(o.view(f64(16)), mat4.lookAt(f64(16), [0, 5, 10], [0, 0, 0], [0, 1, 0]));
  });

  it('uses the given focus distance, and a fallback when the camera looks away from the origin', () => {
    const o = new OrbitController();
    o.setFromCameraMatrix(mat4.fromTranslation(f64(16), [0, 0, 10]), 4);
    near(o.target, [0, 0, 6]);
    o.setFromCameraMatrix(mat4.fromTranslation(f64(16), [0, 0, -3]));
    expect(o.distance).toBe(10);
    near(o.target, [0, 0, -13]);
  });

  it('drag orbits, wheel zooms, pitch is clamped to 89°', () => {
    const o = new OrbitController();
    o.orbit(100, 0);
    expect(o.yaw).toBeCloseTo(-0.5, 12);
    o.orbit(0, 1e6);
    expect(o.pitch).toBeCloseTo((89 * Math.PI) / 180, 12);
    o.zoom(1000);
    expect(o.distance).toBeCloseTo(10 * Math.E, 9);
  });

  it('pan moves the target so the scene follows the pointer', () => {
    const o = new OrbitController();
    o.pan(10, 0, 200, 90); // 0.1 world units per pixel at distance 10, fov 90°
    near(o.target, [-1, 0, 0]);
    o.pan(0, 10, 200, 90);
    near(o.target, [-1, 1, 0]);
    o.yaw = Math.PI / 2; // camera on +X looking -X: right is -Z
    o.pan(10, 0, 200, 90);
    near(o.target, [-1, 1, 1]);
  });

  it('keys orbit, dolly and lift per second, with dt clamped to 0.1 s', () => {
    const o = new OrbitController();
    const k = createKeyState();
    expect(o.update(k, 0.5)).toBe(false);
    k.turnRight = true;
    expect(o.update(k, 0.05)).toBe(true);
    expect(o.yaw).toBeCloseTo(0.075, 12);
    o.update(k, 5);
    expect(o.yaw).toBeCloseTo(0.225, 12);
    k.turnRight = false;
    k.back = true;
    o.update(k, 0.1);
    expect(o.distance).toBeCloseTo(10 * Math.pow(2, 0.1), 12);
    k.back = false;
    k.up = true;
    o.update(k, 0.1);
    expect(o.target[1]).toBeCloseTo(10 * Math.pow(2, 0.1) * 0.1, 12);
  });
});

describe('FlyController', () => {
  it('starts from a scene camera, removing scale', () => {
    const f = new FlyController();
    const m = mat4.fromTranslation(f64(16), [1, 2, 3]);
    mat4.scale(m, m, [2, 3, 4]);
    f.setFromCameraMatrix(m);
    near(f.cameraMatrix(f64(16)), mat4.fromTranslation(f64(16), [1, 2, 3]));
  });

  it('w a s d Shift Space move along the camera axes at speed per second', () => {
    const f = new FlyController();
    const k = createKeyState();
    k.forward = true;
    f.update(k, 0.1);
    near(f.position, [0, 0, -0.5]);
    k.forward = false;
    k.right = true;
    k.down = true;
    f.update(k, 0.1);
    near(f.position, [0.5, -0.5, -0.5]);
  });

  it('arrows yaw and pitch, q / e roll, about the camera axes', () => {
    const f = new FlyController();
    f.turn(Math.PI / 2, 0, 0); // yaw left: forward (-Z) becomes -X
    near(f.rotation.subarray(6, 9), [1, 0, 0]);
    const g = new FlyController();
    g.turn(0, Math.PI / 2, 0); // pitch up: forward becomes +Y, so back is -Y
    near(g.rotation.subarray(6, 9), [0, -1, 0]);
    const h = new FlyController();
    const k = createKeyState();
    k.rollLeft = true;
    h.turnRate = Math.PI / 2 / 0.1;
    h.update(k, 0.1); // roll left 90°: the camera's right points up
    near(h.rotation.subarray(0, 3), [0, 1, 0]);
  });

  it('stays orthonormal after many turns, and view inverts the camera matrix', () => {
    const f = new FlyController();
    for (let i = 0; i < 1000; i++) f.turn(0.01, 0.013, 0.007);
    const r = f.rotation;
    const m = f.cameraMatrix(f64(16));
    const rtr = mat4.multiply(f64(16), mat4.transpose(f64(16), m), m);
    for (let c = 0; c < 3; c++) for (let k = 0; k < 3; k++) expect(rtr[4 * c + k]).toBeCloseTo(c === k ? 1 : 0, 12);
    expect(r[0] * (r[4] * r[8] - r[5] * r[7]) - r[3] * (r[1] * r[8] - r[2] * r[7]) + r[6] * (r[1] * r[5] - r[2] * r[4])).toBeCloseTo(1, 12);
    near(mat4.multiply(f64(16), f.view(f64(16)), f.cameraMatrix(f64(16))), mat4.identity(f64(16)));
  });

  it('mouse look: dragging right turns right', () => {
    const f = new FlyController();
    f.look(100, 0);
    expect(f.rotation[6]).toBeLessThan(0); // back axis swings to -X, so forward looks toward +X
  });
});
