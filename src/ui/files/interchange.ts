// glTF and course framework XML in the studio (design.md 3.7): Open and drop
// take `.gltf` (with its `.bin` and images), `.glb` and `.xml` (with its OBJ
// files); `[data-testid=export-gltf]` downloads `<scene name>.glb`. The io
// layer (glTF-Transform) is loaded on demand with a dynamic import(), so the
// studio's first load stays small; the XML is read by the page's DOMParser.
// Invariants: a failed import shows `FILE: path: problem` lines and leaves
// the session untouched; a success installs the scene with its canonical
// text (so the autosave has a base) and lists its notes.
// Cost: the first use fetches the io chunk; then one import or export.
import type { SessionStore } from '../session/store';
import { sceneFileName } from '../widgets/format';
import { downloadBytes } from './files';
import type { FileMessages } from './open';
import type { NotesView } from './notes';

/** Whether the file is one the interchange importer reads (rather than a scene .json). */
export function isInterchangeFile(name: string): boolean {
  return /\.(gltf|glb|xml)$/i.test(name);
}

/** Imports and exports through src/io. */
export class Interchange {
  constructor(private readonly store: SessionStore, private readonly messages: FileMessages, private readonly notes: NotesView) {}

  /** Imports the scene among `files` (the others are its resources). */
  async openFiles(files: readonly File[]): Promise<void> {
    let inputs: { name: string; bytes: Uint8Array }[];
    try {
      inputs = await Promise.all(files.map(async (f) => ({ name: f.name, bytes: new Uint8Array(await f.arrayBuffer()) })));
    } catch (err) {
      this.messages.error(`${files[0]?.name ?? 'file'}: could not read the file (${err instanceof Error ? err.message : String(err)})`);
      return;
    }
    const io = await import('../../io');
    const parseXml = (text: string) => new DOMParser().parseFromString(text, 'application/xml');
    const r = await io.importFiles(inputs, { parseXml });
    if (!r.ok) {
      this.messages.error(r.errors);
      return;
    }
    const { serializeScene } = await import('../../scene/serialize');
    this.store.install(r.scene, r.source, { text: serializeScene(r.scene) });
    this.notes.show(`Imported ${r.source}`, r.notes.map((n) => ({ kind: n.kind, text: io.formatNote(n) })));
    this.messages.status(`Opened ${r.source}`);
  }

  /** Exports the current scene as `<scene name>.glb` and lists what glTF could not carry exactly. */
  async exportGlb(): Promise<void> {
    const s = this.store.session;
    if (!s) return;
    const io = await import('../../io');
    const out = await io.exportGlb(s.scene);
    const name = `${sceneFileName(s.scene.name).replace(/\.json$/, '')}.glb`;
    downloadBytes(name, out.bytes, 'model/gltf-binary');
    this.notes.show(`Exported ${name}`, out.notes.map((n) => ({ kind: n.kind, text: io.formatNote(n) })));
    this.messages.status(`Exported ${name}`);
  }
}
