// The viewport's floating tool bar: manipulator kind (translate / rotate /
// scale), world or parent space, the grid, and the camera (previous / next
// scene camera, its name, orbit or fly navigation). Every control reports the
// Action its key triggers and shows its state with aria-pressed.
// Invariants: exactly one manipulator button and one navigation button is
// pressed; camera names are text only.
// Cost: setters touch only the affected buttons.
import { button, el, setPressed } from '../widgets/dom';
import type { Action } from '../input/keys';

/** The manipulator kinds, as the toolbar and the renderer name them. */
export type ManipulatorChoice = 'translate' | 'rotate' | 'scale';
/** Camera navigation modes. */
export type NavMode = 'orbit' | 'fly';

/** The viewport tool bar widget. */
export class ViewBar {
  readonly element: HTMLElement;
  private readonly kinds: Record<ManipulatorChoice, HTMLButtonElement>;
  private readonly navs: Record<NavMode, HTMLButtonElement>;
  private readonly space: HTMLButtonElement;
  private readonly grid: HTMLButtonElement;
  private readonly camera: HTMLElement;

  constructor(onAction: (a: Action) => void) {
    const act = (a: Action) => () => onAction(a);
    this.kinds = {
      translate: button('Move', 'Translate manipulator (t)', act('translate'), { testid: 'tool-translate' }),
      rotate: button('Rotate', 'Rotate manipulator (r)', act('rotate'), { testid: 'tool-rotate' }),
      scale: button('Scale', 'Scale manipulator (y)', act('scale'), { testid: 'tool-scale' }),
    };
    this.space = button('World', 'Manipulate in world / parent space (p)', act('parent-space'), { testid: 'parent-space' });
    this.grid = button('Grid', 'Show the grid (g)', act('grid'), { testid: 'grid' });
    this.camera = el('span', { class: 'camera-name', testid: 'camera-name' });
    this.navs = {
      orbit: button('Orbit', 'Orbit navigation (o)', act('orbit'), { testid: 'nav-orbit' }),
      fly: button('Fly', 'Fly navigation (f): w a s d, Space / Shift, q / e, arrows', act('fly'), { testid: 'nav-fly' }),
    };
    this.element = el('div', { class: 'viewbar', attrs: { role: 'toolbar', 'aria-label': 'Viewport tools' } }, [
      el('div', { class: 'group', attrs: { role: 'group', 'aria-label': 'Manipulator' } }, Object.values(this.kinds)),
      el('div', { class: 'group' }, [this.space, this.grid]),
      el('div', { class: 'group', attrs: { role: 'group', 'aria-label': 'Camera' } }, [
        button('‹', 'Previous scene camera (-)', act('prev-camera'), { attrs: { 'aria-label': 'Previous camera' } }),
        this.camera,
        button('›', 'Next scene camera (=)', act('next-camera'), { attrs: { 'aria-label': 'Next camera' } }),
        ...Object.values(this.navs),
      ]),
    ]);
  }

  setManipulator(kind: ManipulatorChoice): void {
    for (const [k, b] of Object.entries(this.kinds)) setPressed(b, k === kind);
  }

  setParentSpace(parent: boolean): void {
    setPressed(this.space, parent);
    this.space.textContent = parent ? 'Parent' : 'World';
  }

  setGrid(on: boolean): void {
    setPressed(this.grid, on);
  }

  setNav(mode: NavMode): void {
    for (const [k, b] of Object.entries(this.navs)) setPressed(b, k === mode);
  }

  setCamera(name: string): void {
    this.camera.textContent = name;
  }
}
