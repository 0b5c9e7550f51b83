// The bake command (design.md 3.3, docs/bake.md): evaluates a scene headlessly
// and writes every object's matrices per frame as JSON.
//   npm run --silent bake -- SCENE.json [--mode M] [--frames A:B] [--step S] [--world] [--out FILE]
// Invariants: exit 0 on success; exit 2 for a usage error, an unreadable
// file or an invalid scene, with nothing on stdout and one line per problem on
// stderr (`FILE: json.path: message`), never a stack trace.
// Cost: one parse, then O(frames × objects × depth-free evaluation).
import { readFileSync, writeFileSync } from 'node:fs';
import { pathToFileURL } from 'node:url';
import { formatErrors, parseScene } from '../scene';
import { USAGE, parseArgs } from './args';
import { bakeScene } from './output';

/** Where the command reads and writes; injectable for tests. */
export interface BakeIO {
  stdout(text: string): void;
  stderr(text: string): void;
  readFile(path: string): string;
  writeFile(path: string, text: string): void;
}

/** The process's streams and the file system. */
export const nodeIO: BakeIO = {
  stdout: (text) => void process.stdout.write(text),
  stderr: (text) => void process.stderr.write(text),
  readFile: (path) => readFileSync(path, 'utf8'),
  writeFile: (path, text) => writeFileSync(path, text),
};

/** Runs the command on `argv` (the arguments after the script) and returns the exit code. */
export function main(argv: readonly string[], io: BakeIO = nodeIO): number {
  const args = parseArgs(argv);
  if (!args.ok) {
    io.stderr(`bake: ${args.message}\n${USAGE}\n`);
    return 2;
  }
  const o = args.options;
  if (o.help) {
    io.stdout(`${USAGE}\n`);
    return 0;
  }
  let text: string;
  try {
    text = io.readFile(o.scene);
  } catch (e) {
    io.stderr(`bake: cannot read ${o.scene}: ${describe(e)}\n`);
    return 2;
  }
  const parsed = parseScene(text, o.scene);
  if (!parsed.ok) {
    io.stderr(formatErrors(o.scene, parsed.errors).map((line) => `${line}\n`).join(''));
    return 2;
  }
  const t = parsed.scene.timeline;
  const json = bakeScene(parsed.scene, { frames: o.frames ?? [t.start, t.end], step: o.step, mode: o.mode, world: o.world });
  if (o.out === null) {
    io.stdout(json);
    return 0;
  }
  try {
    io.writeFile(o.out, json);
  } catch (e) {
    io.stderr(`bake: cannot write ${o.out}: ${describe(e)}\n`);
    return 2;
  }
  return 0;
}

/** A file-system error in words (no stack). */
function describe(e: unknown): string {
  const code = (e as { code?: string }).code;
  if (code === 'ENOENT') return 'no such file or directory';
  if (code === 'EISDIR') return 'it is a directory';
  if (code === 'EACCES' || code === 'EPERM') return 'permission denied';
  return e instanceof Error ? e.message : String(e);
}

if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  process.exitCode = main(process.argv.slice(2));
}
