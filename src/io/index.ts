// The interchange layer's public surface (design.md 3.7), for the convert
// command and the studio (which loads it on demand): import a set of files
// (one scene file plus the .bin, image and OBJ files it names) and export a
// scene as .glb. No DOM, no WebGL: the XML parser is passed in (the page's
// DOMParser, @xmldom/xmldom in Node).
// Invariants: never throws on bad input: a failure gives `FILE: path: problem`
// lines and no scene; a success gives a scene that satisfies model.ts.
// Cost: see gltf-import.ts, xml-import.ts, gltf-export.ts.
import { type Scene, formatErrors, parseScene } from '../scene';
import { writeGlb, writeGltf } from './gltf-export';
import { importGltf } from './gltf-import';
import type { InputFile } from './gltf-read';
import { InputError, type Note, NoteList } from './notes';
import { importXml } from './xml-import';
import type { XmlParse } from './xml-dom';

export type { InputFile } from './gltf-read';
export type { Note } from './notes';
export { formatNote } from './notes';
export type { XmlParse, XmlNode } from './xml-dom';

/** Options of an import. */
export interface ImportOptions {
  /** glTF only: the frame rate (otherwise chosen by the rule of design.md 3.7). */
  fps?: number;
  /** Needed for .xml: parses XML text into a DOM tree. */
  parseXml?: XmlParse;
}

/** What an import gives. */
export type ImportResult = { ok: true; scene: Scene; notes: Note[]; source: string } | { ok: false; errors: string[] };

/** The extensions a scene file may have, main file first. */
export const SCENE_EXTENSIONS = ['.json', '.gltf', '.glb', '.xml'] as const;

/** The file among `files` that holds the scene (the first .json, .gltf, .glb or .xml), or null. */
export function mainFile(files: readonly InputFile[]): InputFile | null {
  return files.find((f) => SCENE_EXTENSIONS.some((e) => f.name.toLowerCase().endsWith(e))) ?? null;
}

/** Imports the scene in `files`; the other files are its resources. */
export async function importFiles(files: readonly InputFile[], options: ImportOptions = {}): Promise<ImportResult> {
  const main = mainFile(files);
  if (!main) return { ok: false, errors: [`${files[0]?.name ?? '(no file)'}: (root): not a scene file (expected .json, .gltf, .glb or .xml)`] };
  const others = files.filter((f) => f !== main);
  const notes = new NoteList();
  const lower = main.name.toLowerCase();
  try {
    let scene: Scene;
    if (lower.endsWith('.json')) {
      const parsed = parseScene(new TextDecoder().decode(main.bytes), main.name);
      if (!parsed.ok) return { ok: false, errors: formatErrors(main.name, parsed.errors) };
      scene = parsed.scene;
    } else if (lower.endsWith('.xml')) {
      if (!options.parseXml) return { ok: false, errors: [`${main.name}: (root): no XML parser was given`] };
      scene = importXml(main, others, options.parseXml, notes);
    } else scene = await importGltf(main, others, { fps: options.fps }, notes);
    return { ok: true, scene, notes: notes.notes, source: main.name };
  } catch (e) {
    if (e instanceof InputError) return { ok: false, errors: [e.message] };
    return { ok: false, errors: [`${main.name}: (root): could not be read: ${e instanceof Error ? e.message : String(e)}`] };
  }
}

/** The scene as a .glb file and the notes on what glTF could not carry exactly. */
export async function exportGlb(scene: Scene): Promise<{ bytes: Uint8Array; notes: Note[] }> {
  const notes = new NoteList();
  const bytes = await writeGlb(scene, notes);
  return { bytes, notes: notes.notes };
}

/** The scene as .gltf JSON text with its .bin resource (`<basename>.bin`). */
export async function exportGltf(scene: Scene, basename: string): Promise<{ json: string; resources: Record<string, Uint8Array>; notes: Note[] }> {
  const notes = new NoteList();
  const out = await writeGltf(scene, basename, notes);
  return { ...out, notes: notes.notes };
}
