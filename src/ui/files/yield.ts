// Yielding to the page between export frames: a task posted through a
// MessageChannel, so input, rendering and the Cancel button run in between.
// Invariants: it never waits on a timer or requestAnimationFrame, so it
// works the same under Playwright's fake clock (page.clock) and in
// background tabs (where timers are throttled to once a second); waiters
// resume in the order they yielded.
// Cost: one message per call.

let channel: MessageChannel | null = null;
const waiting: (() => void)[] = [];

/** Resolves in a new task (after pending input and rendering had their turn). */
export function nextTask(): Promise<void> {
  if (!channel) {
    channel = new MessageChannel();
    channel.port1.onmessage = () => waiting.shift()?.();
  }
  const port = channel.port2;
  return new Promise((resume) => {
    waiting.push(resume);
    port.postMessage(0);
  });
}
