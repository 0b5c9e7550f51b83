// The play range's band and handles on the timeline strip (design.md 3.6,
// 3.9): dragging one end commits the range as one undoable 'playback' edit,
// the edit the range-start / range-end fields and the dope sheet's ruler make
// (session/playrange.ts holds the range rules they share). Loaded once the
// strip exists (the strip is first-load code). On the strip the band follows the pointer, the
// release records the edit, Escape or pointercancel puts the band back.
// Invariants: a dragged range is whole frames clamped to the scene's
// start..end with from < to; a range equal to start..end is stored as no
// play range; a press that does not move an end, or a commit that changes
// nothing, records nothing; a pointer released before this module arrived
// was a click (no drag).
// Cost: O(1) per pointer move.
import { readPlayback, type PlaybackFields } from '../../session/playfields';
import { commitPlayRange, dragRangeEnd, type RangeEnd, storedRange } from '../../session/playrange';
import type { SessionStore } from '../../session/store';
import { el } from '../../widgets/dom';

/** What the band needs of the timeline strip (timeline.ts). */
export interface RangeStrip {
  /** Where the band goes. */
  readonly track: HTMLElement;
  readonly callbacks: { readonly store: SessionStore };
  /** The frame under a client x. */
  frameAtX(clientX: number): number;
  /** Shows the stored play range in the strip's label (null: none). */
  showPlayRange(range: readonly [number, number] | null): void;
}

/** Puts the play range's band and handles on the strip's track and keeps them in step with the store. */
export function attachRange(strip: RangeStrip): void {
  const store = strip.callbacks.store;
  const handles = (['from', 'to'] as const).map((end) => el('div', { class: 'tl-handle', testid: 'range-handle', attrs: { 'data-end': end, title: `Drag: play range ${end === 'from' ? 'start' : 'end'}` } }));
  const band = el('div', { class: 'tl-band' }, handles);
  strip.track.prepend(band);
  const place = (f: PlaybackFields, range: readonly [number, number]) => {
    const span = Math.max(1, f.end - f.start);
    band.style.left = `${((range[0] - f.start) / span) * 100}%`;
    band.style.width = `${((range[1] - range[0]) / span) * 100}%`;
  };
  const show = () => {
    const s = store.session;
    if (!s) return;
    const f = readPlayback(s.scene);
    band.classList.toggle('set', f.playRange !== null);
    place(f, f.playRange ?? [f.start, f.end]);
    strip.showPlayRange(f.playRange);
  };
  store.changed.subscribe(show);
  show();
  for (const h of handles) {
    h.addEventListener('pointerdown', (e) => {
      const s = store.session;
      if (e.button !== 0 || !s) return;
      e.stopPropagation(); // the track would scrub
      e.preventDefault();
      (document.activeElement as HTMLElement | null)?.blur?.();
      h.setPointerCapture(e.pointerId);
      dragEnd(h, e, readPlayback(s.scene), (f) => strip.frameAtX(f), place, (range) => (range === undefined ? show() : commitPlayRange(store, range)));
    });
  }
}

/**
 * One drag of handle h from the press: the band follows (place); the
 * release hands `done` the range to store when an end moved (null: the
 * whole timeline), else undefined, as do Escape and pointercancel.
 */
function dragEnd(h: HTMLElement, press: PointerEvent, fields: PlaybackFields, frameAt: (clientX: number) => number,
  place: (f: PlaybackFields, range: readonly [number, number]) => void, done: (range: readonly [number, number] | null | undefined) => void): void {
  const at = fields.playRange ?? [fields.start, fields.end];
  const end: RangeEnd = h.dataset.end === 'from' ? 'from' : 'to';
  let range: readonly [number, number] = at;
  const move = (e: PointerEvent) => {
    range = dragRangeEnd(fields, at, end, frameAt(e.clientX));
    place(fields, range);
  };
  const key = (e: KeyboardEvent) => {
    if (e.key !== 'Escape') return;
    e.preventDefault();
    e.stopImmediatePropagation();
    finish(false);
  };
  const finish = (commit: boolean) => {
    h.removeEventListener('pointermove', move);
    h.removeEventListener('pointerup', up);
    h.removeEventListener('pointercancel', cancel);
    window.removeEventListener('keydown', key, true);
    h.classList.remove('dragging');
    if (h.hasPointerCapture(press.pointerId)) h.releasePointerCapture(press.pointerId);
    const moved = commit && (range[0] !== at[0] || range[1] !== at[1]);
    done(moved ? storedRange(fields, range) : undefined);
  };
  const up = () => finish(true);
  const cancel = () => finish(false);
  h.addEventListener('pointermove', move);
  h.addEventListener('pointerup', up);
  h.addEventListener('pointercancel', cancel);
  window.addEventListener('keydown', key, true);
  h.classList.add('dragging');
}
