// The animation layer's public surface: modes, timelines, the engine and
// scene-graph helpers. Pure TypeScript over src/math (no DOM, no Node).
export { type Mode, MODES, DEFAULT_MODE, isMode } from './mode';
export { Timeline, type KeyInput, type Key, type FrameRef } from './timeline';
export {
  type Ease, type EasePreset, type EaseCurve, EASE_PRESETS, DEFAULT_EASE, CSS_EASES, EASE_X_RANGE, EASE_Y_RANGE, EASE_WHAT, CURVE_WHAT,
  isEase, isEasePreset, easeProblem, curveRangeProblem, toEase, easeCurve,
} from './ease';
export { sameEase, applyEase } from './easeshape';
export {
  type LoopMode, type PlaySpec, type Playhead, type TimingFields, LOOP_MODES, DEFAULT_LOOP, DEFAULT_SPEED, isLoopMode,
  playBounds, playSpec, homeFrame, endFrame, stepFrame, playStart, playhead, PlaySequencer,
} from './clock';
export { Engine, type EngineNode, type EngineOptions, type ChangeListener } from './engine';
export { graphOrder, multiplyAffine, type GraphOrder } from './graph';
