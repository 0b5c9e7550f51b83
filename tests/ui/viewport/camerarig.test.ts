import { describe, expect, it } from 'vitest';
import { createKeyState } from '../../../src/render/camera';
import { CameraRig, DEFAULT_CAMERA, type NamedCamera } from '../../../src/ui/viewport/camerarig';

const cam = (name: string, x: number): NamedCamera => ({
  name, fovY: 50, near: 0.1, far: 100,
  // rolled 90 degrees about z, at (x, 0, 10)
  matrix: Float64Array.from([0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, x, 0, 10, 1]),
});

describe('CameraRig', () => {
  it('views a scene camera exactly until the user moves', () => {
    const rig = new CameraRig();
    rig.setCameras([cam('A', 0), cam('B', 5)]);
    const m = new Float64Array(16);
    expect(Array.from(rig.cameraMatrix(m))).toEqual(Array.from(cam("A", 0).matrix));
    rig.cycle(1);
    expect(rig.cameraName).toBe('B');
    rig.cycle(1);
    expect(rig.cameraName).toBe('A');
    rig.cycle(-1);
    expect(rig.cameraName).toBe('B');
    const v = rig.version;
    rig.drag(10, 0);
    expect(rig.version).toBeGreaterThan(v);
    expect(rig.cameraMatrix(m)[12]).not.toBe(5);
  });

  it('falls back to the default camera and keeps the pose across orbit / fly', () => {
    const rig = new CameraRig();
    rig.setCameras([]);
    expect(rig.cameraName).toBe(DEFAULT_CAMERA.name);
    rig.zoom(1);
    const before = Array.from(rig.cameraMatrix(new Float64Array(16)));
    rig.setNavMode('fly');
    const after = Array.from(rig.cameraMatrix(new Float64Array(16)));
    after.forEach((x, i) => expect(x).toBeCloseTo(before[i], 9));
  });

  it('flies with held keys', () => {
    const rig = new CameraRig();
    rig.setCameras([]);
    rig.setNavMode('fly');
    const keys = createKeyState();
    keys.forward = true;
    const z0 = rig.cameraMatrix(new Float64Array(16))[14];
    expect(rig.keys(keys, 0.05)).toBe(true);
    expect(rig.cameraMatrix(new Float64Array(16))[14]).toBeLessThan(z0);
  });
});
