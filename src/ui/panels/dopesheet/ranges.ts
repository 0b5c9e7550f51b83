// The dope sheet's ruler: press and drag to scrub; drag either end of the
// play-range band to set the play range (one edit on release, the band
// follows live). A range dragged back to the whole timeline clears it.
// Invariants: frames are whole and clamped to start..end; the range keeps
// from < to; a press that does not move a handle records nothing.
// Cost: O(1) per event.
import type { PlaybackFields } from '../../session/playfields';
import { dragRangeEnd, storedRange } from '../../session/playrange';

/** What the ruler needs. */
export interface RangeDragHost {
  /** The (fractional) frame under a client x. */
  frameAt(clientX: number): number;
  fields(): PlaybackFields | null;
  scrub(frame: number): void;
  /** Places the band while a handle is dragged. */
  preview(from: number, to: number): void;
  /** The range at release (null: the whole timeline). */
  commit(range: readonly [number, number] | null): void;
}

/** Pointer handling of the ruler. */
export class RangeDrag {
  private drag: { end: 'from' | 'to'; fields: PlaybackFields; from: number; to: number } | null = null;
  private scrubbing = false;

  constructor(private readonly ruler: HTMLElement, private readonly host: RangeDragHost) {
    ruler.addEventListener('pointerdown', (e) => this.down(e));
    ruler.addEventListener('pointermove', (e) => this.move(e));
    ruler.addEventListener('pointerup', () => this.up());
    ruler.addEventListener('pointercancel', () => this.cancel());
  }

  private down(e: PointerEvent): void {
    const fields = this.host.fields();
    if (e.button !== 0 || !fields) return;
    e.preventDefault();
    this.ruler.setPointerCapture(e.pointerId);
    const handle = (e.target as HTMLElement).closest<HTMLElement>('.ds-range-handle');
    if (handle) {
      const [from, to] = fields.playRange ?? [fields.start, fields.end];
      this.drag = { end: handle.dataset.end === 'from' ? 'from' : 'to', fields, from, to };
      return;
    }
    this.scrubbing = true;
    this.scrubTo(e.clientX, fields);
  }

  private move(e: PointerEvent): void {
    const fields = this.host.fields();
    if (!fields) return;
    if (this.scrubbing) this.scrubTo(e.clientX, fields);
    const d = this.drag;
    if (!d) return;
    [d.from, d.to] = dragRangeEnd(fields, d.fields.playRange ?? [d.fields.start, d.fields.end], d.end, this.host.frameAt(e.clientX));
    this.host.preview(d.from, d.to);
  }

  private up(): void {
    this.scrubbing = false;
    const d = this.drag;
    this.drag = null;
    if (!d) return;
    this.host.commit(storedRange(d.fields, [d.from, d.to]));
  }

  private cancel(): void {
    this.scrubbing = false;
    this.drag = null;
  }

  private scrubTo(clientX: number, fields: PlaybackFields): void {
    this.host.scrub(Math.min(fields.end, Math.max(fields.start, Math.round(this.host.frameAt(clientX)))));
  }
}
