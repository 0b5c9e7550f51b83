// The studio's file features in one place: scene files (open, drop, save),
// glTF / XML import and .glb export (interchange.ts), the import-notes panel,
// pictures and video (export.ts) and the autosave indicator's place in the
// toolbar. The composition root builds this once and hands it the toolbar
// slots, the viewport stage and the export frame source.
// Invariants: opening another scene hides the notes; a file save clears the
// autosave warning; glTF / XML go through io (loaded on demand), everything
// else through the scene loader.
// Cost: nothing until used (the io, video and zip code load on demand); the
// export controls load right after start, outside the first load.
import type { SessionStore } from '../session/store';
import { button } from '../widgets/dom';
import type { ExportFrames } from './export';
import { Interchange, isInterchangeFile } from './interchange';
import { NotesView } from './notes';
import { type FileMessages, SceneFiles } from './open';

/** What the file features need from the studio. */
export interface FileFeaturesHost {
  readonly store: SessionStore;
  readonly messages: FileMessages;
  /** The toolbar's file group (autosave state, glTF button). */
  readonly fileSlot: HTMLElement;
  /** The toolbar's view group (the export group goes after it). */
  readonly viewSlot: HTMLElement;
  /** Over the viewport: the autosave warning, the notes, the export progress. */
  readonly stage: HTMLElement;
  /** Draws export frames off screen. */
  readonly frames: ExportFrames;
  /** The viewport's drawing-buffer size in device pixels. */
  viewportSize(): { width: number; height: number };
  /** The autosave indicator and warning (panels/autosave.ts). */
  readonly autosave: { readonly indicator: HTMLElement; readonly warning: HTMLElement; saved(): void; edited(): void };
}

/** Scene files, interchange, notes and export, wired into the page. */
export class FileFeatures {
  readonly files: SceneFiles;
  /** glTF / XML import and .glb export (src/io, loaded on demand). */
  readonly interchange: Interchange;
  private readonly notes = new NotesView();

  constructor(private readonly host: FileFeaturesHost) {
    const { store, messages } = host;
    this.files = new SceneFiles(store, messages);
    this.interchange = new Interchange(store, messages, this.notes);
    host.fileSlot.append(host.autosave.indicator);
    host.stage.append(host.autosave.warning, this.notes.element);
    host.fileSlot.append(button('glTF', 'Export the animation as glTF binary (.glb)', () => void this.interchange.exportGlb(), { testid: 'export-gltf', attrs: { 'aria-label': 'Export glTF' } }));
    store.changed.subscribe((c) => {
      if (c.kind === 'load') this.notes.hide();
      host.autosave.edited();
    });
    // The export controls (and their panel) are a module of their own, loaded at once but not
    // part of the first load: nothing can be exported before a scene is up anyway.
    import('./export').then(({ ExportController }) => {
      const exporter = new ExportController({
        store, frames: host.frames, viewportSize: () => host.viewportSize(),
        error: (l) => messages.error(l), status: (m) => messages.status(m, 6000),
      });
      host.viewSlot.after(exporter.panel.controls);
      host.stage.append(exporter.panel.progress);
    }).catch((e: unknown) => messages.error([`The export controls could not load: ${e instanceof Error ? e.message : String(e)}`]));
  }

  /** Opens chosen or dropped files: glTF / XML (with their resources) through io, else the first scene .json. */
  async openFiles(files: readonly File[]): Promise<void> {
    if (files.some((f) => isInterchangeFile(f.name))) await this.interchange.openFiles(files);
    else await this.files.openFile(files.find((f) => /\.json$/i.test(f.name)) ?? files[0]);
  }

  /** Downloads the scene file (and clears the autosave warning). */
  async save(): Promise<void> {
    if (await this.files.save()) this.host.autosave.saved();
  }
}
