// GLSL ES 3.00 sources for every program the renderer links.
// Invariants: mesh shaders read the fixed attribute locations of geometry.ts
// (position 0, normal 1, instance world 2-5, normal matrix 6-8, rgba 9,
// material 10, id 11). Lighting is Blinn-Phong in world space with a hemisphere
// ambient; colours are used as given (no gamma step), so a pixel read back is
// predictable. Cost: strings only.

const MESH_ATTRIBUTES = `
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in mat4 iWorld;
layout(location = 6) in mat3 iNormal;
layout(location = 9) in vec4 iColor;
layout(location = 10) in vec2 iMaterial;
layout(location = 11) in uint iId;
uniform mat4 uViewProj;
`;

/** Lit (and ghost, and handle) mesh vertex shader. */
export const MESH_VS = `#version 300 es
${MESH_ATTRIBUTES}
out vec3 vPosition;
out vec3 vNormal;
flat out vec4 vColor;
flat out vec2 vMaterial;
void main() {
  vec4 world = iWorld * vec4(aPosition, 1.0);
  vPosition = world.xyz;
  vNormal = iNormal * aNormal;
  vColor = iColor;
  vMaterial = iMaterial;
  gl_Position = uViewProj * world;
}
`;

/** Blinn-Phong fragment shader. uMode: 0 opaque, 1 ghost (alpha from the instance), 2 handle (flat, view-facing shade). */
export const MESH_FS = `#version 300 es
precision highp float;
in vec3 vPosition;
in vec3 vNormal;
flat in vec4 vColor;
flat in vec2 vMaterial;
uniform vec3 uEye;
uniform int uLightCount;
uniform vec4 uLightPosition[8];
uniform vec3 uLightColor[8];
uniform vec3 uSky;
uniform vec3 uGround;
uniform vec3 uSelectColor;
uniform int uMode;
out vec4 outColor;
void main() {
  vec3 n = normalize(vNormal);
  if (!gl_FrontFacing) n = -n;
  vec3 v = normalize(uEye - vPosition);
  vec3 base = vColor.rgb;
  if (uMode == 2) {
    outColor = vec4(base * (0.6 + 0.4 * abs(dot(n, v))), 1.0);
    return;
  }
  vec3 color = base * mix(uGround, uSky, 0.5 + 0.5 * n.y);
  for (int i = 0; i < 8; i++) {
    if (i >= uLightCount) break;
    vec4 p = uLightPosition[i];
    vec3 l = normalize(p.xyz - vPosition * p.w);
    float diffuse = max(dot(n, l), 0.0);
    float specular = diffuse > 0.0 ? pow(max(dot(n, normalize(l + v)), 0.0), vMaterial.x) : 0.0;
    color += uLightColor[i] * (base * diffuse + vec3(0.35) * specular);
  }
  if (vMaterial.y > 0.5) {
    float rim = pow(1.0 - max(dot(n, v), 0.0), 2.0);
    color = mix(color, uSelectColor, 0.12 + 0.55 * rim);
  }
  outColor = vec4(color, uMode == 1 ? vColor.a : 1.0);
}
`;

/** Id vertex shader: pick ids and the selection mask. */
export const ID_VS = `#version 300 es
${MESH_ATTRIBUTES}
uniform mat4 uPick;
flat out uint vId;
void main() {
  vId = iId;
  gl_Position = uPick * (uViewProj * (iWorld * vec4(aPosition, 1.0)));
}
`;

/** Writes id + 1 as 24-bit RGB (0 = nothing), alpha 1. */
export const ID_FS = `#version 300 es
precision highp float;
flat in uint vId;
out vec4 outColor;
void main() {
  uint id = vId + 1u;
  outColor = vec4(float(id & 255u), float((id >> 8) & 255u), float((id >> 16) & 255u), 255.0) / 255.0;
}
`;

/** Lines and points: position, rgba, point size (CSS px) per vertex. */
export const LINE_VS = `#version 300 es
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec4 aColor;
layout(location = 2) in float aSize;
uniform mat4 uViewProj;
uniform float uPixelRatio;
uniform vec3 uEye;
uniform vec2 uFade;
out vec4 vColor;
void main() {
  float d = distance(aPosition, uEye);
  vColor = vec4(aColor.rgb, aColor.a * (1.0 - smoothstep(uFade.x, uFade.y, d)));
  gl_PointSize = aSize * uPixelRatio;
  gl_Position = uViewProj * vec4(aPosition, 1.0);
}
`;

/** Flat line colour. */
export const LINE_FS = `#version 300 es
precision highp float;
in vec4 vColor;
out vec4 outColor;
void main() {
  outColor = vColor;
}
`;

/** Round dots with a darker rim. */
export const POINT_FS = `#version 300 es
precision highp float;
in vec4 vColor;
out vec4 outColor;
void main() {
  vec2 c = gl_PointCoord * 2.0 - 1.0;
  float r = dot(c, c);
  if (r > 1.0) discard;
  outColor = vec4(vColor.rgb * (r > 0.55 ? 0.45 : 1.0), vColor.a);
}
`;

/** Full-screen triangle from gl_VertexID (no attributes). */
export const FULLSCREEN_VS = `#version 300 es
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
`;

/** Selection outline: paints pixels outside the mask within uRadius device pixels of it. */
export const OUTLINE_FS = `#version 300 es
precision highp float;
uniform sampler2D uMask;
uniform vec4 uColor;
uniform int uRadius;
out vec4 outColor;
float maskAt(ivec2 p, ivec2 size) {
  return texelFetch(uMask, clamp(p, ivec2(0), size - 1), 0).a;
}
void main() {
  ivec2 size = textureSize(uMask, 0);
  ivec2 p = ivec2(gl_FragCoord.xy);
  if (maskAt(p, size) > 0.0) discard;
  float m = 0.0;
  for (int r = 1; r <= 3; r++) {
    if (r > uRadius) break;
    m = max(m, maskAt(p + ivec2(r, 0), size));
    m = max(m, maskAt(p + ivec2(-r, 0), size));
    m = max(m, maskAt(p + ivec2(0, r), size));
    m = max(m, maskAt(p + ivec2(0, -r), size));
    m = max(m, maskAt(p + ivec2(r, r) * 7 / 10, size));
    m = max(m, maskAt(p + ivec2(-r, r) * 7 / 10, size));
    m = max(m, maskAt(p + ivec2(r, -r) * 7 / 10, size));
    m = max(m, maskAt(p + ivec2(-r, -r) * 7 / 10, size));
  }
  if (m == 0.0) discard;
  outColor = uColor;
}
`;
