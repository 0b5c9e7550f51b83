// Opening and saving scene files for the studio: a chosen or dropped file, a
// URL (`?scene=`, the examples menu), text from the autosave; and the
// canonical download. Every load is validated in full before it touches the
// session. Two paths, one result: loadText parses on the main thread
// (small scenes, the legacy autosave); file open, drop and URL loads go
// through loadTextAsync, which sends texts over WORKER_TEXT_CHARS to the
// parse worker (parser.ts) so a big scene does not freeze the page; the
// `?scene=` start scene is fetched and parsed by the worker itself from the
// page's first moment (early.ts; prepareEarly, loadEarly). The validator
// (scene/load.ts and its readers) is a chunk of its own, fetched with the
// first scene the page reads or reports on itself, not with the studio: the
// worker has its own copy, and a big scene never needs the page's.
// Invariants: a failed load reports `FILE: path: problem` lines (the same on
// both paths) and leaves the current session exactly as it was; when loads
// overlap, only the latest one started installs (an older one finishing
// later is dropped); the saved text is canonical and cached until the scene
// changes, so saving twice gives identical bytes for free.
// Cost: O(file size) per load (on the worker above the threshold, where the
// text is decoded too); O(scene size) for the first save after a change.
import type { Scene, SceneError } from '../../scene';
import type { InstallOptions, SessionStore } from '../session/store';
import { sceneFileName } from '../widgets/format';
import { downloadText } from './files';
import { type FetchFailure, baseName, fetchBlob } from './loader';
import type { EarlyReply, ParseOutcome } from './parser';

/** What the worker's own load of the start scene gives (parser.ts parseEarly). */
type EarlyOutcome = ParseOutcome | FetchFailure | null;

/** The validator's chunk (parseScene, formatErrors); the import is cached, so calling it early only starts the fetch. */
const validator = () => import('../../scene/load');

/** Texts longer than this (in UTF-16 units, about 1 MB) are parsed on the worker by loadTextAsync. */
export const WORKER_TEXT_CHARS = 1 << 20;

/** Where the file code reports. */
export interface FileMessages {
  /** Shows error lines (role=alert). */
  error(lines: string | readonly string[]): void;
  /** Shows a transient confirmation. */
  status(message: string, ms?: number): void;
}

/** Loads into and saves out of a session store. */
export class SceneFiles {
  private text: string | null = null;
  private generation = 0;

  /** `workerChars`: texts longer than this go to the worker in loadTextAsync (tests lower it). */
  constructor(private readonly store: SessionStore, private readonly messages: FileMessages, private readonly workerChars = WORKER_TEXT_CHARS) {
    store.changed.subscribe(() => {
      this.text = null;
    });
  }

  /** Reads and opens a file the user chose or dropped. */
  async openFile(file: File): Promise<void> {
    void validator().catch(() => {}); // fetched while the file is read (a failure shows where it is awaited)
    let errors: string[] | null;
    try {
      errors = await this.loadTextAsync(file, file.name);
    } catch (err) {
      errors = [`${file.name}: could not read the file (${err instanceof Error ? err.message : String(err)})`];
    }
    this.report(errors, file.name);
  }

  /** Fetches and opens a scene URL. */
  async openUrl(url: string): Promise<void> {
    this.report(await this.loadUrl(url), url);
  }

  /** The start scene's parse as the worker fetched it (early.ts), begun now; see loadEarly. */
  prepareEarly(early: EarlyReply): Promise<EarlyOutcome> {
    const parsed = import('./parser').then((p) => p.parseEarly(early));
    parsed.catch(() => {}); // reported by loadEarly
    return parsed;
  }

  /**
   * Installs the start scene from prepareEarly's `prepared`; returns the
   * error lines (the download's failure, or the file's problems), or null on
   * success. When no worker answered, loads the URL as loadUrl does.
   */
  async loadEarly(url: string, prepared: Promise<EarlyOutcome>): Promise<string[] | null> {
    const generation = ++this.generation;
    let r: EarlyOutcome;
    try {
      r = await prepared;
    } catch {
      r = null; // the parser's chunk did not load
    }
    if (r === null) return this.loadUrl(url);
    if (generation !== this.generation) return null;
    if ('message' in r) return [r.message];
    return this.finish(r, r.ok ? r.base : '', url, {});
  }

  /** Fetches and installs a scene URL (its body read by loadTextAsync: a big one on the worker); returns the error lines, or null on success. */
  async loadUrl(url: string): Promise<string[] | null> {
    void validator().catch(() => {}); // fetched beside the scene
    const r = await fetchBlob(url);
    return r.ok ? this.loadTextAsync(r.blob, url) : [r.message];
  }

  /**
   * Validates and installs scene text on the main thread (once the
   * validator's chunk is in); resolves to the error lines, or null on
   * success. It counts as the latest load from the call on: an earlier
   * load finishing later installs nothing, and so does this one when a
   * later load starts before the chunk arrives (resolving to null).
   */
  async loadText(text: string, source: string, options: InstallOptions = {}): Promise<string[] | null> {
    const name = baseName(source);
    const generation = ++this.generation;
    const { parseScene } = await validator();
    if (generation !== this.generation) return null;
    return this.finish(parseScene(text, name), text, source, options);
  }

  /**
   * loadText for texts (or Blobs: a File, a fetched body) of any size:
   * above the threshold the worker reads and parses it, the page stays
   * responsive and never holds the text (the autosave gets a Blob); the
   * result and the messages are loadText's. A load overtaken by a later one
   * installs nothing and resolves to null. Rejects when a Blob cannot be read.
   */
  async loadTextAsync(text: string | Blob, source: string, options: InstallOptions = {}): Promise<string[] | null> {
    const size = typeof text === 'string' ? text.length : text.size;
    if (size <= this.workerChars) return this.loadText(typeof text === 'string' ? text : await text.text(), source, options);
    const generation = ++this.generation;
    const { parseSceneText } = await import('./parser'); // only big texts need the worker's client
    const r = await parseSceneText(text, baseName(source));
    if (generation !== this.generation) return null;
    return this.finish(r, r.ok ? r.base : text, source, options);
  }

  /**
   * Parses scene text (or a Blob of it) on the parse worker, installing
   * nothing: the restore's parser for a big autosave base (keeper.ts), so a
   * reload parses as an open does.
   */
  async parseOffPage(text: string | Blob, name: string): Promise<ParseOutcome> {
    const { parseSceneText } = await import('./parser');
    return parseSceneText(text, name);
  }

  private async finish(r: { ok: true; scene: Scene } | { ok: false; errors: SceneError[] }, text: string | Blob, source: string, options: InstallOptions): Promise<string[] | null> {
    if (!r.ok) return (await validator()).formatErrors(baseName(source), r.errors);
    this.store.install(r.scene, source, { ...options, text });
    return null;
  }

  /** The canonical text of the current scene ('' before the first load); the saver loads on first use. */
  async sceneText(): Promise<string> {
    const s = this.store.session;
    if (this.text === null && s) {
      const { serializeScene } = await import('../../scene/serialize');
      this.text = serializeScene(s.scene);
    }
    return this.text ?? '';
  }

  /** Downloads the scene as `<name>.json`; false when there is no scene. */
  async save(): Promise<boolean> {
    const s = this.store.session;
    if (!s) return false;
    const name = sceneFileName(s.scene.name);
    downloadText(name, await this.sceneText());
    this.messages.status(`Saved ${name}`);
    return true;
  }

  private report(errors: string[] | null, source: string): void {
    if (errors) this.messages.error(errors);
    else this.messages.status(`Opened ${baseName(source)}`);
  }
}
