// Finds the system Chromium for the browser tests and the page benchmarks:
// CHROMIUM_PATH when set, else the first of chromium, chromium-browser,
// google-chrome on PATH (test tools cannot download a browser here).
// Invariants: no side effects beyond one `command -v` per name tried.
import { execSync } from 'node:child_process';

/** The Chromium executable to launch, or undefined to let Playwright choose. */
export function chromiumPath(): string | undefined {
  if (process.env.CHROMIUM_PATH) return process.env.CHROMIUM_PATH;
  for (const name of ['chromium', 'chromium-browser', 'google-chrome']) {
    try {
      return execSync(`command -v ${name}`, { encoding: 'utf8' }).trim();
    } catch {
      /* try the next name */
    }
  }
  return undefined;
}
