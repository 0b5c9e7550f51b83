// Tick spacing for the timeline strip: how many frames apart minor ticks and
// numbered ticks are, so that neither crowds at any width or frame range.
// Invariants: steps come from the 1-2-5 series; minor step divides the label
// step; ticks never come closer than minPx pixels.
// Cost: O(log range).

/** Frames between minor ticks and between numbered ticks. */
export interface TickSteps {
  readonly minor: number;
  readonly label: number;
}

/** The smallest 1-2-5 step whose spacing on screen is at least minPx. */
export function niceStep(frames: number, widthPx: number, minPx: number): number {
  const pxPerFrame = widthPx / Math.max(1, frames);
  for (let magnitude = 1; ; magnitude *= 10) {
    for (const m of [1, 2, 5]) {
      const step = m * magnitude;
      if (step * pxPerFrame >= minPx || step >= frames) return step;
    }
  }
}

/** Steps for a strip `widthPx` wide showing `frames` frames. */
export function tickSteps(frames: number, widthPx: number): TickSteps {
  const label = niceStep(frames, widthPx, 44);
  let minor = niceStep(frames, widthPx, 7);
  while (label % minor !== 0) minor = niceStep(frames, widthPx, minor * (widthPx / Math.max(1, frames)) + 1);
  return { minor, label };
}

/** The tick frames from start to end (inclusive) that are multiples of step. */
export function tickFrames(start: number, end: number, step: number): number[] {
  const out: number[] = [];
  for (let f = Math.ceil(start / step) * step; f <= end; f += step) out.push(f);
  return out;
}
