// What each Action (a key of design.md 3.4 or the button that mirrors it)
// does to the studio. One switch, so a key and its button cannot disagree.
// Invariants: actions that need a selection say so in the status line rather
// than doing nothing silently; while the help overlay is open only `?` acts
// (Escape closes it); keying reads the engine after an update, so an unkeyed
// manipulator pose made this frame is what gets keyed.
// Cost: O(1) per action, except key edits (O(keys of one timeline)).
import type { Studio } from '../app';
import { keyPose, removeKey } from './edits';
import type { Action } from './keys';

/** Runs actions against a studio. */
export class StudioActions {
  constructor(private readonly studio: Studio) {}

  /** Performs `action`. */
  run(action: Action): void {
    const st = this.studio;
    if (st.help.open && action !== 'help') return;
    switch (action) {
      case 'prev-frame': return st.step(-1);
      case 'next-frame': return st.step(1);
      case 'prev-key': return this.jumpKey(-1);
      case 'next-key': return this.jumpKey(1);
      case 'first-frame': return st.goTo(st.current?.engine.start ?? 0);
      case 'last-frame': return st.goTo(st.current?.engine.end ?? 0);
      case 'key': return this.key();
      case 'unkey': return this.unkey();
      case 'play': return st.togglePlay();
      case 'pin-timeline': return this.pin();
      case 'grid': return st.setGrid(!st.grid);
      case 'translate':
      case 'rotate':
      case 'scale':
        st.tool.kind = action;
        return st.syncTools();
      case 'parent-space':
        st.tool.space = st.tool.space === 'world' ? 'parent' : 'world';
        st.status.show(st.tool.space === 'parent' ? 'Manipulating in parent space' : 'Manipulating in world space');
        return st.syncTools();
      case 'next-camera': return this.camera(1);
      case 'prev-camera': return this.camera(-1);
      case 'orbit':
      case 'fly':
        st.rig.setNavMode(action);
        return st.syncTools();
      case 'open': return st.toolbar.chooseFile();
      case 'save': return st.save();
      case 'undo': return this.replay(st.history.undo(), 'Undid');
      case 'redo': return this.replay(st.history.redo(), 'Redid');
      case 'help': return st.help.toggle();
      case 'ghosts':
      case 'motion-path':
      case 'compare':
      case 'speed':
        return st.viz.toggle(action);
    }
  }

  private selection(): number {
    const i = this.studio.selected;
    if (i < 0) this.studio.status.show('Select an object first (outliner, right-click or Ctrl+click).');
    return i;
  }

  private key(): void {
    const s = this.studio.current;
    const i = this.selection();
    if (!s || i < 0) return;
    s.engine.update();
    this.studio.commit(keyPose(s, i));
    this.studio.status.show(`Keyed ${s.engine.nameOf(i)} at frame ${Math.round(s.engine.frame)}`);
  }

  private unkey(): void {
    const s = this.studio.current;
    const i = this.selection();
    if (!s || i < 0) return;
    const frame = Math.round(s.engine.frame);
    const edit = removeKey(s, i);
    if (edit) {
      this.studio.commit(edit);
      this.studio.status.show(`Removed the key of ${s.engine.nameOf(i)} at frame ${frame}`);
    } else if (s.engine.timelineOf(i).has(frame)) {
      this.studio.status.show('That is the only key: the last key stays.');
    } else this.studio.status.show(`No key at frame ${frame}`);
  }

  private jumpKey(direction: 1 | -1): void {
    const s = this.studio.current;
    const i = this.selection();
    if (!s || i < 0) return;
    const t = s.engine.timelineOf(i);
    const f = Math.round(s.engine.frame);
    const next = direction > 0 ? t.nextKey(f) ?? t.firstFrame : t.prevKey(f) ?? t.lastFrame;
    this.studio.goTo(next);
  }

  private pin(): void {
    const tl = this.studio.timeline;
    tl.setPinned(!tl.pinned);
    this.studio.status.show(tl.pinned ? 'Timeline always shown' : 'Timeline shown when the pointer nears the bottom edge');
  }

  private camera(step: number): void {
    const rig = this.studio.rig;
    rig.cycle(step);
    this.studio.syncTools();
    this.studio.status.show(`Camera ${rig.cameraIndex + 1} of ${rig.cameraCount}: ${rig.cameraName}`);
  }

  private replay(edit: { label: string } | null, verb: string): void {
    if (!edit) {
      this.studio.status.show(verb === 'Undid' ? 'Nothing to undo' : 'Nothing to redo');
      return;
    }
    this.studio.edited();
    this.studio.status.show(`${verb} ${edit.label}`);
  }
}
