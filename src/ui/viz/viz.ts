// Seeing interpolation in the studio (issue 5): the view toggles (ghosts,
// motion path, compare view, speed plot) in the toolbar's view slot, the
// ghosts-and-path overlay, the compare layout (one pane per mode, same camera,
// same frame) and the speed plot of the selected object.
// Invariants: a toggle's aria-pressed mirrors its state; the speed plot's
// series are recomputed only when the motion (MotionSource.version), the modes
// shown or the frame range changed, and redrawn when the studio redraws a
// frame (this is an overlay provider, so it runs exactly then); in compare view
// the plot has one line per pane mode, otherwise one for the selection's mode.
// Cost: per redrawn frame, the plot's draw (O(modes × frames)) plus the
// overlay's; a recompute is O(modes × frames × (depth + a polar decomposition)).
import type { Engine, Mode } from '../../anim';
import { sampleSpeeds, speedCount } from '../../anim/motion';
import type { OverlayContext, OverlayProvider, StudioPane } from '../viewport/drawlist';
import { button, setPressed } from '../widgets/dom';
import { SpeedPlot, type SpeedSeries } from './speedplot';
import { MotionOverlay } from './vizoverlay';
import './viz.css';

/** The modes the compare view shows, left to right. */
export const COMPARE_MODES: readonly Mode[] = ['linear-matrix', 'polar-slerp', 'catmull-rom'];

/** A view feature with a toggle button. */
export type VizFeature = 'ghosts' | 'motion-path' | 'compare' | 'speed';

/** The keys of the features (none is used by design.md 3.4). */
export const VIZ_KEYS: Readonly<Record<VizFeature, string>> = {
  'ghosts': 'h', 'motion-path': 'j', 'compare': 'c', 'speed': 'k',
};

const LABELS: Readonly<Record<VizFeature, readonly [string, string]>> = {
  'ghosts': ['Ghosts', 'Onion skin: translucent copies at the keys and around this frame'],
  'motion-path': ['Path', "Motion path of the selection's origin, with frame dots and key markers"],
  'compare': ['Compare', 'Side by side: linear-matrix, polar-slerp and catmull-rom'],
  'speed': ['Speed', "Plot of the selection's turning and moving speed per frame"],
};

/** What the controller needs from the studio (src/app.ts's Studio satisfies it). */
export interface VizHost {
  readonly toolbar: { readonly viewSlot: HTMLElement };
  readonly layout: { readonly stage: HTMLElement };
  readonly overlays: OverlayProvider[];
  requestDraw(): void;
  setPaneModes(modes: readonly (Mode | null)[]): void;
}

/** The issue-5 features of the studio, as one overlay provider. */
export class Viz implements OverlayProvider {
  readonly overlay = new MotionOverlay();
  readonly plot = new SpeedPlot();
  private readonly buttons = new Map<VizFeature, HTMLButtonElement>();
  private readonly state: Record<VizFeature, boolean> = { 'ghosts': false, 'motion-path': false, 'compare': false, 'speed': false };
  private readonly series: SpeedSeries[] = [];
  private readonly pool = new Map<Mode, SpeedSeries>();
  /** What the plotted series were computed for (NaN: recompute). */
  private plotVersion = NaN;
  private plotNode = -1;
  private plotStart = 0;
  private plotEnd = 0;
  private plotMode: Mode | 'compare' | null = null;

  constructor(private readonly host: VizHost) {
    for (const f of Object.keys(LABELS) as VizFeature[]) {
      const [label, title] = LABELS[f];
      const b = button(label, `${title} (${VIZ_KEYS[f]})`, () => this.toggle(f), { testid: f === 'speed' ? 'speed-toggle' : f });
      setPressed(b, false);
      this.buttons.set(f, b);
      host.toolbar.viewSlot.append(b);
    }
    this.plot.element.hidden = true;
    host.layout.stage.append(this.plot.element);
    host.overlays.push(this);
  }

  /** Whether a feature is on. */
  isOn(feature: VizFeature): boolean {
    return this.state[feature];
  }

  /** Flips a feature (a button or its key). */
  toggle(feature: VizFeature): void {
    this.set(feature, !this.state[feature]);
  }

  /** Turns a feature on or off. */
  set(feature: VizFeature, on: boolean): void {
    this.state[feature] = on;
    setPressed(this.buttons.get(feature)!, on);
    this.overlay.ghosts = this.state.ghosts;
    this.overlay.path = this.state['motion-path'];
    if (feature === 'compare') this.host.setPaneModes(on ? COMPARE_MODES : [null]);
    this.plot.element.hidden = !this.state.speed;
    this.plotVersion = NaN;
    this.host.requestDraw();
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
