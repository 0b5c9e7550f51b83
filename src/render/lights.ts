// Lights: packs a pane's scene lights, or the default three-light rig, into the
// uniform arrays the shading program reads. Pure CPU.
// Invariants: at most MAX_LIGHTS lights (extra scene lights are ignored);
// position.w = 1 for a point light (xyz in world space), 0 for a directional
// light (xyz = unit direction toward the light, world space); colour already
// multiplied by intensity. The default rig is defined in camera space (key from
// upper right, fill from the left, rim from behind) and turned into world space
// with the view's rotation, so it lights whatever the camera looks at.
// Cost: O(lights) per pane, no allocation.
import type { Light } from './frame';

/** Most lights the shader takes. */
export const MAX_LIGHTS = 8;

/** The packed light uniforms. */
export interface LightUniforms {
  /** vec4 per light. */
  position: Float32Array;
  /** vec3 per light (colour x intensity). */
  color: Float32Array;
  count: number;
}

/** Empty light uniforms. */
export function createLightUniforms(): LightUniforms {
  return { position: new Float32Array(4 * MAX_LIGHTS), color: new Float32Array(3 * MAX_LIGHTS), count: 0 };
}

/** The default rig: camera-space directions toward each light, and colour x intensity. */
export const DEFAULT_RIG = [
  { direction: [0.35, 0.6, 0.72], color: [0.82, 0.8, 0.76] },
  { direction: [-0.75, 0.2, 0.55], color: [0.34, 0.37, 0.42] },
  { direction: [0.05, 0.5, -0.86], color: [0.3, 0.3, 0.33] },
] as const;

/**
 * Fills `out` from the scene lights, or from the default rig when there are none.
 * `view` is the pane's world-to-camera matrix (its rotation turns the rig into world space).
 */
export function packLights(out: LightUniforms, lights: readonly Light[] | undefined, view: ArrayLike<number>): LightUniforms {
  if (lights && lights.length > 0) {
    out.count = Math.min(lights.length, MAX_LIGHTS);
    for (let i = 0; i < out.count; i++) {
      const l = lights[i];
      out.position[4 * i] = l.position[0];
      out.position[4 * i + 1] = l.position[1];
      out.position[4 * i + 2] = l.position[2];
      out.position[4 * i + 3] = 1;
      for (let k = 0; k < 3; k++) out.color[3 * i + k] = l.color[k] * l.intensity;
    }
    return out;
  }
  out.count = DEFAULT_RIG.length;
  for (let i = 0; i < DEFAULT_RIG.length; i++) {
    const { direction: d, color } = DEFAULT_RIG[i];
    // World direction = transpose(view rotation) · camera direction (rows of the view's 3x3).
    const x = view[0] * d[0] + view[1] * d[1] + view[2] * d[2];
    const y = view[4] * d[0] + view[5] * d[1] + view[6] * d[2];
    const z = view[8] * d[0] + view[9] * d[1] + view[10] * d[2];
    const len = Math.hypot(x, y, z) || 1;
    out.position[4 * i] = x / len;
    out.position[4 * i + 1] = y / len;
    out.position[4 * i + 2] = z / len;
    out.position[4 * i + 3] = 0;
    for (let k = 0; k < 3; k++) out.color[3 * i + k] = color[k];
  }
  return out;
}
