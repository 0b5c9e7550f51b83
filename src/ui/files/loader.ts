// Fetching scene text for the studio: `?scene=URL`, the example menu's list
// and its entries. URLs are resolved against the page, so the build works
// under any base path (the parse worker, which fetches `?scene=` itself,
// gets it resolved by the page and names it as given: fetchAs).
// Invariants: failures come back as a message (never thrown), naming the URL
// and the HTTP status, or saying that an HTML page came back (a static
// server's fallback for a missing file); the example list falls back to the known files when
// `scenes/index.json` is missing or malformed.
// Cost: one fetch per call.
/** An example scene the menu offers. */
export interface Example {
  readonly label: string;
  readonly url: string;
}

/** The scene opened when there is neither `?scene=` nor an autosave. */
export const DEFAULT_SCENE = 'scenes/robot.json';

/** Examples known to ship in public/scenes/, used when there is no index. */
export const KNOWN_EXAMPLES: readonly Example[] = [{ label: 'Robot', url: DEFAULT_SCENE }];

/** A failed fetch's message. */
export type FetchFailure = { ok: false; message: string };

/** The body at `url` as a Blob (never decoded here), or an error message. */
export async function fetchBlob(url: string): Promise<{ ok: true; blob: Blob } | FetchFailure> {
  const r = await fetchBody(url);
  if (!r.ok) return r;
  try {
    return { ok: true, blob: await r.response.blob() };
  } catch (err) {
    return loadFailure(url, err);
  }
}

/**
 * The response for `url` once its headers are in (the body still
 * downloading), or fetchBlob's error message for a failed request, an HTTP
 * error or an HTML page.
 */
export function fetchBody(url: string): Promise<{ ok: true; response: Response } | FetchFailure> {
  return fetchAs(url, url);
}

/** fetchBody for `url`, its messages naming `label` (the parse worker fetches an absolute URL for a page-relative one). */
export async function fetchAs(url: string, label: string): Promise<{ ok: true; response: Response } | FetchFailure> {
  try {
    const response = await fetch(url, { cache: 'no-cache' });
    if (!response.ok) return { ok: false, message: `${label}: could not load (HTTP ${response.status} ${response.statusText})` };
    if (/text\/html/i.test(response.headers.get('content-type') ?? '')) {
      return { ok: false, message: `${label}: could not load (the server sent an HTML page, not a scene file; is the address right?)` };
    }
    return { ok: true, response };
  } catch (err) {
    return loadFailure(label, err);
  }
}

/** The message for a fetch that failed (also while reading the body). */
export function loadFailure(url: string, err: unknown): FetchFailure {
  return { ok: false, message: `${url}: could not load (${err instanceof Error ? err.message : String(err)})` };
}

/**
 * The example scenes: `scenes/index.json` when present, an array of
 * `{ "file": "robot.json", "name": "Robot" }` (or of file names), else the known list.
 */
export async function listExamples(): Promise<readonly Example[]> {
  const r = await fetchBlob('scenes/index.json');
  if (!r.ok) return KNOWN_EXAMPLES;
  try {
    const list = parseIndex(JSON.parse(await r.blob.text()));
    return list.length > 0 ? list : KNOWN_EXAMPLES;
  } catch {
    return KNOWN_EXAMPLES;
  }
}

/** Reads an example index (exported for tests). */
export function parseIndex(value: unknown): Example[] {
  const entries = Array.isArray(value) ? value : isRecord(value) && Array.isArray(value.scenes) ? value.scenes : [];
  const out: Example[] = [];
  for (const e of entries) {
    const file = typeof e === 'string' ? e : isRecord(e) ? e.file ?? e.url ?? e.path : undefined;
    if (typeof file !== 'string' || !/^[\w.-]+\.json$/.test(file.replace(/^scenes\//, '')) || file.endsWith('index.json')) continue;
    const name = isRecord(e) && typeof e.name === 'string' ? e.name : titleOf(file);
    out.push({ label: name, url: file.startsWith('scenes/') ? file : `scenes/${file}` });
  }
  return out;
}

/** The last path segment of a URL or file name ("robot.json"), for messages. */
export function baseName(source: string): string {
  const clean = source.split(/[?#]/)[0];
  return clean.slice(clean.lastIndexOf('/') + 1) || source;
}

function titleOf(file: string): string {
  const stem = baseName(file).replace(/\.json$/, '').replace(/[-_]+/g, ' ');
  return stem.charAt(0).toUpperCase() + stem.slice(1);
}

function isRecord(v: unknown): v is Record<string, unknown> {
  return typeof v === 'object' && v !== null && !Array.isArray(v);
}
