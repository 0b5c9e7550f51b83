// What each Action (a key of design.md 3.4 or the button that mirrors it)
// does, as one handler table: TypeScript fails the build when an Action has
// no handler, so a key and its button cannot disagree.
// Invariants: actions that need a selection say so in the status line rather
// than doing nothing silently; while the help overlay is open only `?` acts
// (Escape closes it); keying reads the engine after an update, so an unkeyed
// manipulator pose made this frame is what gets keyed.
// Cost: O(1) per action, except key edits (O(keys of one timeline)).
import { keyPose, removeKey } from '../session/edits';
import type { Action } from '../input/keys';
import type { ActionHost } from './host';

type Handler = (h: ActionHost) => void;

const frameActions = {
  'prev-frame': (h) => h.step(-1),
  'next-frame': (h) => h.step(1),
  'prev-key': (h) => jumpKey(h, -1),
  'next-key': (h) => jumpKey(h, 1),
  'first-frame': (h) => h.goTo(h.playBounds()[0]),
  'last-frame': (h) => h.goTo(h.playBounds()[1]),
  'play': (h) => h.togglePlay(),
} satisfies Partial<Record<Action, Handler>>;

const keyActions = {
  'key': key,
  'unkey': unkey,
  'undo': (h) => replay(h, h.store.undo(), 'Undid', 'Nothing to undo'),
  'redo': (h) => replay(h, h.store.redo(), 'Redid', 'Nothing to redo'),
} satisfies Partial<Record<Action, Handler>>;

const toolActions = {
  'translate': (h) => setTool(h, 'translate'),
  'rotate': (h) => setTool(h, 'rotate'),
  'scale': (h) => setTool(h, 'scale'),
  'parent-space': (h) => {
    h.tool.space = h.tool.space === 'world' ? 'parent' : 'world';
    h.status.show(h.tool.space === 'parent' ? 'Manipulating in parent space' : 'Manipulating in world space');
    h.syncTools();
  },
} satisfies Partial<Record<Action, Handler>>;

const viewActions = {
  'pin-timeline': (h) => {
    h.timeline.setPinned(!h.timeline.pinned);
    h.status.show(h.timeline.pinned ? 'Timeline always shown' : 'Timeline shown when the pointer nears the bottom edge');
  },
  'grid': (h) => {
    h.view.grid = !h.view.grid;
    h.syncTools();
  },
  'next-camera': (h) => camera(h, 1),
  'prev-camera': (h) => camera(h, -1),
  'orbit': (h) => setNav(h, 'orbit'),
  'fly': (h) => setNav(h, 'fly'),
  'frame-selected': frameSelected,
  'frame-all': (h) => {
    if (h.view.frame('all')) h.status.show('Framed the whole scene');
  },
  'help': (h) => h.help.toggle(),
  'ghosts': (h) => h.viz.toggle('ghosts'),
  'motion-path': (h) => h.viz.toggle('motion-path'),
  'compare': (h) => h.viz.toggle('compare'),
  'speed': (h) => h.viz.toggle('speed'),
  'graph': (h) => h.graph.toggle(),
} satisfies Partial<Record<Action, Handler>>;

const fileActions = {
  'open': (h) => h.chooseFile(),
  'save': (h) => h.save(),
} satisfies Partial<Record<Action, Handler>>;

const dopesheetActions = {
  'dopesheet': (h) => h.dopesheet.toggle(),
  'select-all-keys': (h) => h.dopesheet.selectAll(),
  'clear-keys': (h) => h.dopesheet.escape(),
  'delete-keys': (h) => h.dopesheet.deleteSelected(),
} satisfies Partial<Record<Action, Handler>>;

/** Every action's handler. */
export const HANDLERS: Readonly<Record<Action, Handler>> = {
  ...frameActions, ...keyActions, ...toolActions, ...viewActions, ...fileActions, ...dopesheetActions,
};

/** Performs `action` on `host`. */
export function runAction(host: ActionHost, action: Action): void {
  if (host.help.open && action !== 'help') return;
  HANDLERS[action](host);
}

function selection(h: ActionHost): number {
  const i = h.store.selected;
  if (i < 0) h.status.show('Select an object first (outliner, right-click or Ctrl+click).');
  return i;
}

function key(h: ActionHost): void {
  const s = h.store.session;
  const i = selection(h);
  if (!s || i < 0) return;
  s.engine.update();
  h.store.commit(keyPose(s, i));
  h.status.show(`Keyed ${s.engine.nameOf(i)} at frame ${Math.round(s.engine.frame)}`);
}

function unkey(h: ActionHost): void {
  const s = h.store.session;
  const i = selection(h);
  if (!s || i < 0) return;
  const frame = Math.round(s.engine.frame);
  const edit = removeKey(s, i);
  if (edit) {
    h.store.commit(edit);
    h.status.show(`Removed the key of ${s.engine.nameOf(i)} at frame ${frame}`);
  } else if (s.engine.timelineOf(i).has(frame)) {
    h.status.show('That is the only key: the last key stays.');
  } else h.status.show(`No key at frame ${frame}`);
}

function jumpKey(h: ActionHost, direction: 1 | -1): void {
  const s = h.store.session;
  const i = selection(h);
  if (!s || i < 0) return;
  const t = s.engine.timelineOf(i);
  const f = Math.round(s.engine.frame);
  h.goTo(direction > 0 ? t.nextKey(f) ?? t.firstFrame : t.prevKey(f) ?? t.lastFrame);
}

function setTool(h: ActionHost, kind: 'translate' | 'rotate' | 'scale'): void {
  h.tool.kind = kind;
  h.syncTools();
}

function setNav(h: ActionHost, mode: 'orbit' | 'fly'): void {
  h.rig.setNavMode(mode);
  h.syncTools();
}

function frameSelected(h: ActionHost): void {
  const s = h.store.session;
  const i = selection(h);
  if (s && i >= 0 && h.view.frame('selected')) h.status.show(`Framed ${s.engine.nameOf(i)}`);
}

function camera(h: ActionHost, step: number): void {
  h.rig.cycle(step);
  h.syncTools();
  h.status.show(`Camera ${h.rig.cameraIndex + 1} of ${h.rig.cameraCount}: ${h.rig.cameraName}`);
}

function replay(h: ActionHost, edit: { label: string } | null, verb: string, none: string): void {
  h.status.show(edit ? `${verb} ${edit.label}` : none);
}
