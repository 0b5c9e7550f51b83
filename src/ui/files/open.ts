// Opening and saving scene files for the studio: a chosen or dropped file, a
// URL (`?scene=`, the examples menu), text from the autosave; and the
// canonical download. Every load is validated in full before it touches the
// session.
// Invariants: a failed load reports `FILE: path: problem` lines and leaves the
// current session exactly as it was; the saved text is canonical and cached
// until the scene changes, so saving twice gives identical bytes for free.
// Cost: O(file size) per load; O(scene size) for the first save after a change.
import { formatErrors, parseScene } from '../../scene';
import type { InstallOptions, SessionStore } from '../session/store';
import { sceneFileName } from '../widgets/format';
import { downloadText } from './files';
import { baseName, fetchText } from './loader';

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

  constructor(private readonly store: SessionStore, private readonly messages: FileMessages) {
    store.changed.subscribe(() => {
      this.text = null;
    });
  }

  /** Reads and opens a file the user chose or dropped. */
  async openFile(file: File): Promise<void> {
    let text: string;
    try {
      text = await file.text();
    } catch (err) {
      this.messages.error(`${file.name}: could not read the file (${err instanceof Error ? err.message : String(err)})`);
      return;
    }
    this.report(this.loadText(text, file.name), file.name);
  }

  /** Fetches and opens a scene URL. */
  async openUrl(url: string): Promise<void> {
    this.report(await this.loadUrl(url), url);
  }

  /** Fetches and installs a scene URL; returns the error lines, or null on success. */
  async loadUrl(url: string): Promise<string[] | null> {
    const r = await fetchText(url);
    return r.ok ? this.loadText(r.text, url) : [r.message];
  }

  /** Validates and installs scene text; returns the error lines, or null on success. */
  loadText(text: string, source: string, options: InstallOptions = {}): string[] | null {
    const name = baseName(source);
    const r = parseScene(text, name);
    if (!r.ok) return formatErrors(name, r.errors);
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
