// The studio's key bindings (design.md 3.4) as one table, and the pure matcher
// that turns a keyboard event into an action. The table also feeds the help
// overlay, so the bindings and their documentation cannot drift apart.
// Invariants: a binding with `ctrl` fires only with Ctrl (or Cmd) held and one
// without never does, so Ctrl+S saves and never flies; AltGr (Ctrl+Alt) counts
// as no Ctrl, so layouts that type `[` with AltGr still step frames. Fly keys
// are matched by `event.code` (physical position, so WASD works on AZERTY),
// the other keys by `event.key` (the character, whatever the layout); the fly
// keys themselves live in fly.ts.
// Cost: a linear scan of ~30 entries per key event.

/** Everything a key or a toolbar button can ask the studio to do. */
export type Action =
  | 'prev-frame' | 'next-frame' | 'prev-key' | 'next-key' | 'first-frame' | 'last-frame'
  | 'key' | 'unkey' | 'play' | 'pin-timeline' | 'grid'
  | 'translate' | 'rotate' | 'scale' | 'parent-space'
  | 'next-camera' | 'prev-camera' | 'orbit' | 'fly' | 'frame-selected' | 'frame-all'
  | 'open' | 'save' | 'undo' | 'redo' | 'help'
  | 'ghosts' | 'motion-path' | 'compare' | 'speed' | 'graph'
  | 'dopesheet' | 'select-all-keys' | 'clear-keys' | 'delete-keys';

/** Where a binding acts: everywhere (no `when`) or only while that panel is open. */
export type BindingContext = 'dopesheet';

/** One row of the table: the keys (event.key values) that trigger an action. */
export interface Binding {
  readonly action: Action;
  readonly keys: readonly string[];
  /** Ctrl/Cmd must be held (true) or must not be (false/undefined). */
  readonly ctrl?: boolean;
  /** For Ctrl bindings: Shift must be held (true) or not (false). Others ignore Shift. */
  readonly shift?: boolean;
  /** Whether auto-repeat (a held key) fires again. */
  readonly repeat?: boolean;
  /** Acts only while this context is active (the dope sheet is open). */
  readonly when?: BindingContext;
  /** What the help overlay shows as the key and the description. */
  readonly label: string;
  readonly help: string;
}

/** The bindings of design.md 3.4, in the order the help overlay lists them. */
export const BINDINGS: readonly Binding[] = [
  { action: 'prev-frame', keys: ['['], repeat: true, label: '[', help: 'previous frame (wraps)' },
  { action: 'next-frame', keys: [']'], repeat: true, label: ']', help: 'next frame (wraps)' },
  { action: 'prev-key', keys: ['{'], repeat: true, label: '{', help: "previous keyframe of the selected object" },
  { action: 'next-key', keys: ['}'], repeat: true, label: '}', help: "next keyframe of the selected object" },
  { action: 'first-frame', keys: ['Home'], label: 'Home', help: 'first frame' },
  { action: 'last-frame', keys: ['End'], label: 'End', help: 'last frame' },
  { action: 'key', keys: ['n'], label: 'n', help: 'key the current pose at this frame (replaces)' },
  { action: 'unkey', keys: ['m'], label: 'm', help: 'remove the key at this frame (the last key stays)' },
  { action: 'play', keys: ['\\'], label: '\\', help: 'play / pause' },
  { action: 'pin-timeline', keys: ["'"], label: "'", help: 'timeline: reveal on hover / always shown' },
  { action: 'grid', keys: ['g'], label: 'g', help: 'toggle the grid' },
  { action: 'translate', keys: ['t'], label: 't', help: 'manipulator: translate' },
  { action: 'rotate', keys: ['r'], label: 'r', help: 'manipulator: rotate' },
  { action: 'scale', keys: ['y'], label: 'y', help: 'manipulator: scale' },
  { action: 'parent-space', keys: ['p'], label: 'p', help: 'manipulate in parent space / world space' },
  { action: 'next-camera', keys: ['=', '+'], label: '=', help: 'next scene camera' },
  { action: 'prev-camera', keys: ['-', '_'], label: '-', help: 'previous scene camera' },
  { action: 'orbit', keys: ['o'], label: 'o', help: 'camera: orbit mode' },
  { action: 'fly', keys: ['f'], label: 'f', help: 'camera: fly mode' },
  { action: 'frame-selected', keys: ['.'], label: '.', help: 'frame the selection (over its whole animation)' },
  { action: 'frame-all', keys: [','], label: ',', help: 'frame the whole scene (over its whole animation)' },
  { action: 'open', keys: ['F3'], label: 'F3', help: 'open a scene file' },
  { action: 'open', keys: ['o'], ctrl: true, shift: false, label: 'Ctrl+O', help: 'open a scene file' },
  { action: 'save', keys: ['F4'], label: 'F4', help: 'save the scene file' },
  { action: 'save', keys: ['s'], ctrl: true, shift: false, label: 'Ctrl+S', help: 'save the scene file' },
  { action: 'undo', keys: ['z'], ctrl: true, shift: false, repeat: true, label: 'Ctrl+Z', help: 'undo' },
  { action: 'redo', keys: ['z'], ctrl: true, shift: true, repeat: true, label: 'Ctrl+Shift+Z', help: 'redo' },
  { action: 'redo', keys: ['y'], ctrl: true, shift: false, repeat: true, label: 'Ctrl+Y', help: 'redo' },
  { action: 'ghosts', keys: ['h'], label: 'h', help: 'ghosts (onion skin) of the selected object' },
  { action: 'motion-path', keys: ['j'], label: 'j', help: 'motion path of the selected object' },
  { action: 'compare', keys: ['c'], label: 'c', help: 'compare view: one pane per interpolation mode' },
  { action: 'speed', keys: ['k'], label: 'k', help: 'speed plot of the selected object' },
  { action: 'graph', keys: ['b'], label: 'b', help: 'graph editor: curves and eases' },
  { action: 'dopesheet', keys: ['u'], label: 'u', help: 'dope sheet: every key of every object' },
  { action: 'select-all-keys', keys: ['a'], ctrl: true, shift: false, when: 'dopesheet', label: 'Ctrl+A', help: 'dope sheet: select every key' },
  { action: 'clear-keys', keys: ['Escape'], when: 'dopesheet', label: 'Escape', help: 'dope sheet: cancel the drag, else clear the key selection' },
  { action: 'delete-keys', keys: ['Delete', 'Backspace'], when: 'dopesheet', label: 'Delete', help: 'dope sheet: delete the selected keys (each object keeps one)' },
  { action: 'help', keys: ['?'], label: '?', help: 'show / hide this help' },
];

const NO_CONTEXT: ReadonlySet<BindingContext> = new Set();

/** The parts of a KeyboardEvent the matcher reads (so it runs in Node tests). */
export interface KeyLike {
  readonly key: string;
  readonly code: string;
  readonly ctrlKey: boolean;
  readonly metaKey: boolean;
  readonly altKey: boolean;
  readonly shiftKey: boolean;
  readonly repeat: boolean;
}

/** Ctrl as the bindings mean it: Ctrl or Cmd, but not AltGr (reported as Ctrl+Alt). */
export function hasCtrl(e: KeyLike): boolean {
  return (e.ctrlKey && !e.altKey) || e.metaKey;
}

function sameKey(bindingKey: string, eventKey: string): boolean {
  if (bindingKey.length === 1) return bindingKey === eventKey.toLowerCase() || bindingKey === eventKey;
  return bindingKey === eventKey;
}

/** The binding an event triggers in the active contexts, or null. */
export function matchBinding(e: KeyLike, table: readonly Binding[] = BINDINGS, contexts: ReadonlySet<BindingContext> = NO_CONTEXT): Binding | null {
  const ctrl = hasCtrl(e);
  if (e.altKey && !e.ctrlKey) return null; // Alt+key belongs to the browser / OS
  for (const b of table) {
    if (b.when && !contexts.has(b.when)) continue;
    if (Boolean(b.ctrl) !== ctrl) continue;
    if (ctrl && Boolean(b.shift) !== e.shiftKey) continue;
    if (e.repeat && !b.repeat) continue;
    if (b.keys.some((k) => sameKey(k, e.key))) return b;
  }
  return null;
}

