// Seeing interpolation in the studio (issue 5): the view toggles (ghosts,
// motion path, compare view, speed plot) in the toolbar's view slot and the
// compare layout (one pane per mode, same camera, same frame). The ghosts,
// the path and the speed plot live in vizviews.ts, loaded the first time a
// view is turned on, so the first load of the page stays small.
// Invariants: a toggle's aria-pressed mirrors its state at once; the views
// follow as soon as they are loaded (the studio redraws then).
// Cost: O(1) per toggle; drawing is vizviews.ts's.
import type { Mode } from '../../anim';
import type { OverlayContext, OverlayProvider, StudioPane } from '../viewport/drawlist';
import { button, setPressed } from '../widgets/dom';
import { COMPARE_MODES, type VizFeature } from './features';
import type { VizViews } from './vizviews';
import './viz.css';

export { COMPARE_MODES, type VizFeature } from './features';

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
  private readonly buttons = new Map<VizFeature, HTMLButtonElement>();
  private readonly state: Record<VizFeature, boolean> = { 'ghosts': false, 'motion-path': false, 'compare': false, 'speed': false };
  private views: VizViews | null = null;
  private loading: Promise<void> | null = null;

  constructor(private readonly host: VizHost) {
    for (const f of Object.keys(LABELS) as VizFeature[]) {
      const [label, title] = LABELS[f];
      const b = button(label, `${title} (${VIZ_KEYS[f]})`, () => this.toggle(f), { testid: f === 'speed' ? 'speed-toggle' : f });
      setPressed(b, false);
      this.buttons.set(f, b);
      host.toolbar.viewSlot.append(b);
    }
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
    if (feature === 'compare') this.host.setPaneModes(on ? COMPARE_MODES : [null]);
    if (this.views) this.views.apply(this.state);
    else if (on) this.load();
    this.host.requestDraw();
  }

  /** Draws ghosts and paths into each pane and refreshes the speed plot, once the views are loaded. */
  contribute(pane: StudioPane, ctx: OverlayContext): void {
    this.views?.contribute(pane, ctx);
  }

  private load(): void {
    this.loading ??= import('./vizviews').then(({ VizViews }) => {
      this.views = new VizViews(this.host.layout.stage);
      this.views.apply(this.state);
      this.host.requestDraw();
    });
  }
}
