// The math core's public surface (design.md 3.1, docs/architecture.md): pure
// double-precision kernels that run in Node and the browser alike. Every
// function takes `out` first, returns it, and allows `out` to alias an input;
// only the storage helpers allocate.
export { mat3f, mat4f, quatf, vec3f } from './storage';
export type {
  mat3, mat4, quat, vec3, ReadonlyMat3, ReadonlyMat4, ReadonlyQuat, ReadonlyVec3,
} from './storage';
export {
  polarDecompose, polarDecomposeUnscaled, POLAR_TOLERANCE, POLAR_NEWTON_MAX_CONDITION, POLAR_RESIDUAL_TOLERANCE,
} from './polar';
export { symmetricEigen3 } from './eigen';
export {
  quatFromMat3, mat3FromQuat, quatMultiply, quatInvert, quatLog, quatExp, quatAlign, slerp, slerpDirect, sinc,
} from './quat';
export { decomposeTransform, composeTransform } from './transform';
export { squadControlPoints, squad, SQUAD_MAX_CONTROL_LOG } from './squad';
export { catmullRomUniform, catmullRomTangent, hermite, lerpArray, CATMULL_ROM_BASIS } from './spline';
export { polarDecompose2, polarInterpolate2, mat2FromRows, rotation2 } from './polar2';
export {
  bezierCoefficients, bezierX, bezierY, bezierSolve, bezierEase, cubicBezier, bezierPrepare, bezierEasePrepared, bezierEaseAt,
  BEZIER_COEFFICIENTS, BEZIER_PREPARED, BEZIER_TABLE_INTERVALS, BEZIER_S_TOLERANCE, BEZIER_MAX_ITERATIONS,
} from './bezier';
