// fillTangentsAtIdle: every timeline filled, in idle slices that keep to
// their deadline; a newer call ends the older one.
import { describe, expect, it } from 'vitest';
import type { Timeline } from '../../../src/anim';
import { fillTangentsAtIdle } from '../../../src/ui/session/tangentfill';

/** Stand-ins counting ensureTangents calls. */
function timelines(n: number): { list: Timeline[]; filled: number[] } {
  const filled = new Array<number>(n).fill(0);
  const list = filled.map((_, i) => ({ ensureTangents: () => void filled[i]++ }) as unknown as Timeline);
  return { list, filled };
}

/** An idle queue run by hand; each slice's deadline allows `per` objects. */
function idleQueue(per: number) {
  const queue: ((d: { timeRemaining(): number }) => void)[] = [];
  const idle = (work: (d: { timeRemaining(): number }) => void) => void queue.push(work);
  const run = () => {
    const work = queue.shift();
    let left = per;
    work?.({ timeRemaining: () => (left-- > 0 ? 10 : 0) });
  };
  return { idle, run, queue };
}

describe('fillTangentsAtIdle', () => {
  it('fills every timeline once, a deadline\'s worth per slice', () => {
    const { list, filled } = timelines(7);
    const q = idleQueue(3);
    fillTangentsAtIdle(list, q.idle);
    q.run();
    expect(filled).toEqual([1, 1, 1, 0, 0, 0, 0]);
    q.run();
    q.run();
    expect(filled).toEqual([1, 1, 1, 1, 1, 1, 1]);
    expect(q.queue).toHaveLength(0);
  });

  it('stops the older fill when called again', () => {
    const a = timelines(5), b = timelines(2);
    const q = idleQueue(2);
    fillTangentsAtIdle(a.list, q.idle);
    q.run();
    fillTangentsAtIdle(b.list, q.idle);
    while (q.queue.length > 0) q.run();
    expect(a.filled).toEqual([1, 1, 0, 0, 0]);
    expect(b.filled).toEqual([1, 1]);
  });
});
