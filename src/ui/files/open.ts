// Opening and saving scene files for the studio: a chosen or dropped file, a
// URL (`?scene=`, the examples menu), text from the autosave; and the
// canonical download. Every load is validated in full before it touches the
// session. Two paths, one result: loadText parses on the main thread, at once
// (small scenes, the legacy autosave); file open, drop and URL loads go
// through loadTextAsync, which sends texts over WORKER_TEXT_CHARS to the
// parse worker (parser.ts) so a big scene does not freeze the page.
// Invariants: a failed load reports `FILE: path: problem` lines (the same on
// both paths) and leaves the current session exactly as it was; when loads
// overlap, only the latest one started installs (an older one finishing
// later is dropped); the saved text is canonical and cached until the scene
// changes, so saving twice gives identical bytes for free.
// Cost: O(file size) per load (on the worker above the threshold, where the
// text is decoded too); O(scene size) for the first save after a change.
import { formatErrors, parseScene, type Scene, type SceneError } from '../../scene';
import type { InstallOptions, SessionStore } from '../session/store';
import { sceneFileName } from '../widgets/format';
import { downloadText } from './files';
import { type FetchFailure, baseName, download, loadFailure } from './loader';
import type { ParseOutcome } from './parser';

/** Texts longer than this (in UTF-16 units, about 1 MB) are parsed on the worker by loadTextAsync. */
export const WORKER_TEXT_CHARS = 1 << 20;

/** Where the file code reports. */
export interface FileMessages {
  /** Shows error lines (role=alert). */
  error(lines: string | readonly string[]): void;
  /** Shows a transient confirmation. */
  status(message: string, ms?: number): void;
}

/** A URL being loaded (SceneFiles.prepareUrl): a failure, or its body and, for a big one, its parse under way. */
export type PreparedUrl = FetchFailure | { ok: true; blob: Promise<Blob>; parsed: Promise<ParseOutcome> | null };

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

  /**
   * Starts loading a URL without installing anything: `fetched` is its
   * download already under way (the start scene's, begun before the studio
   * was built), else a new one. A big body (or one of unknown size) starts
   * parsing on the worker at once, as it arrives; a small one waits for
   * loadUrl, to be read as a whole like a file.
   */
  async prepareUrl(url: string, fetched?: ReturnType<typeof download>): Promise<PreparedUrl> {
    const r = await (fetched ?? download(url));
    if (!r.ok) return r;
    if (r.stream && !(r.size <= this.workerChars)) {
      const stream = r.stream;
      const parsed = import('./parser').then((p) => p.parseSceneStream(stream, r.blob, baseName(url)));
      parsed.catch(() => {}); // reported by loadUrl
      return { ok: true, blob: r.blob, parsed };
    }
    void r.stream?.cancel().catch(() => {});
    return { ok: true, blob: r.blob, parsed: null };
  }

  /** Fetches (or takes a prepareUrl's `prepared`) and installs a scene URL; returns the error lines, or null on success. */
  async loadUrl(url: string, prepared?: Promise<PreparedUrl>): Promise<string[] | null> {
    const p = await (prepared ?? this.prepareUrl(url));
    if (!p.ok) return [p.message];
    const generation = p.parsed ? ++this.generation : 0;
    let r: ParseOutcome | Blob;
    try {
      r = await (p.parsed ?? p.blob);
    } catch (err) {
      return [loadFailure(url, err).message]; // the download failed
    }
    if (r instanceof Blob) return this.loadTextAsync(r, url);
    if (generation !== this.generation) return null;
    return this.finish(r, r.ok ? r.base : '', url, {});
  }

  /** Validates and installs scene text on the main thread, at once; returns the error lines, or null on success. */
  loadText(text: string, source: string, options: InstallOptions = {}): string[] | null {
    const name = baseName(source);
    ++this.generation;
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

  private finish(r: { ok: true; scene: Scene } | { ok: false; errors: SceneError[] }, text: string | Blob, source: string, options: InstallOptions): string[] | null {
    if (!r.ok) return formatErrors(baseName(source), r.errors);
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
