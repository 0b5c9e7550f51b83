// The animation layer's public surface: modes, timelines, the engine and
// scene-graph helpers. Pure TypeScript over src/math (no DOM, no Node).
export { type Mode, MODES, DEFAULT_MODE, isMode } from './mode';
export { Timeline, type KeyInput, type FrameRef } from './timeline';
export { Engine, type EngineNode, type EngineOptions, type ChangeListener } from './engine';
export { graphOrder, multiplyAffine, type GraphOrder } from './graph';
