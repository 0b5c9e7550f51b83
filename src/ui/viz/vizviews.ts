// The heavy half of the viz views, loaded on demand the first time a view is
// turned on (viz.ts keeps the toggles): the ghosts-and-path overlay and the
// speed plot of the selected object.
// Invariants: the speed plot's series are recomputed only when the motion
// (MotionSource.version), the modes shown or the frame range changed, and
// redrawn when the studio redraws a frame; in compare view the plot has one
// line per pane mode, otherwise one for the selection's mode.
// Cost: per redrawn frame, the plot's draw (O(modes × frames)) plus the
// overlay's; a recompute is O(modes × frames × (depth + a polar decomposition)).
import type { Engine, Mode } from '../../anim';
import { sampleSpeeds, speedCount } from '../../anim/motion';
import type { OverlayContext, StudioPane } from '../viewport/drawlist';
import { SpeedPlot, type SpeedSeries } from './speedplot';
import { COMPARE_MODES, type VizFeature } from './features';
import { MotionOverlay } from './vizoverlay';

/** Ghosts, motion path and speed plot. */
export class VizViews {
  readonly overlay = new MotionOverlay();
  readonly plot = new SpeedPlot();
  private state: Readonly<Record<VizFeature, boolean>> = { 'ghosts': false, 'motion-path': false, 'compare': false, 'speed': false };
  private readonly series: SpeedSeries[] = [];
  private readonly pool = new Map<Mode, SpeedSeries>();
  /** What the plotted series were computed for (NaN: recompute). */
  private plotVersion = NaN;
  private plotNode = -1;
  private plotStart = 0;
  private plotEnd = 0;
  private plotMode: Mode | 'compare' | null = null;

  /** @param stage where the speed plot goes */
  constructor(stage: HTMLElement) {
    this.plot.element.hidden = true;
    stage.append(this.plot.element);
  }

  /** Follows the toggles' state. */
  apply(state: Readonly<Record<VizFeature, boolean>>): void {
    this.state = state;
    this.overlay.ghosts = state.ghosts;
    this.overlay.path = state['motion-path'];
    this.plot.element.hidden = !state.speed;
    this.plotVersion = NaN;
  }

  /** Draws ghosts and paths into each pane; on the first pane also refreshes the speed plot. */
  contribute(pane: StudioPane, ctx: OverlayContext): void {
    if (ctx.paneIndex === 0 && this.state.speed) this.refreshPlot(ctx);
    this.overlay.contribute(pane, ctx);
  }

  private refreshPlot(ctx: OverlayContext): void {
    const { engine, selected } = ctx;
    const version = this.overlay.source.check(engine, selected);
    const single = selected >= 0 ? engine.modeOf(selected) : null;
    const mode = this.state.compare ? 'compare' : single;
    if (version !== this.plotVersion || selected !== this.plotNode || engine.start !== this.plotStart
      || engine.end !== this.plotEnd || mode !== this.plotMode) {
      this.plotVersion = version;
      this.plotNode = selected;
      this.plotStart = engine.start;
      this.plotEnd = engine.end;
      this.plotMode = mode;
      this.fillSeries(engine, selected, this.state.compare ? COMPARE_MODES : single ? [single] : []);
      const name = selected >= 0 ? ctx.scene.objects[selected].name : '';
      this.plot.setData(this.series, selected >= 0 ? this.overlay.source.keys() : [], engine.start, engine.end, name);
    }
    this.plot.setFrame(engine.frame);
    this.plot.draw();
  }

  private fillSeries(engine: Engine, node: number, modes: readonly Mode[]): void {
    this.series.length = 0;
    if (node < 0) return;
    const n = speedCount(engine.start, engine.end);
    for (const mode of modes) {
      let s = this.pool.get(mode);
      if (!s || s.angular.length < n) {
        s = { mode, angular: new Float64Array(n), linear: new Float64Array(n), count: 0 };
        this.pool.set(mode, s);
      }
      s.count = sampleSpeeds(s.angular, s.linear, this.overlay.source, node, engine.start, engine.end, mode);
      this.series.push(s);
    }
  }
}
