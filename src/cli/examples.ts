// Writes the example scenes (src/cli/scenes) to public/scenes/ in canonical
// form, plus the menu index public/scenes/index.json. Run after editing an
// example:  npx tsx src/cli/examples.ts
// Invariants: every file written loads with parseScene; writing twice gives
// identical bytes (tests/cli/examples.test.ts checks the committed files).
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { formatErrors, parseScene, serializeScene } from '../scene';
import { EXAMPLES } from './scenes';

/** The files to write: name -> text. Throws if an example does not validate. */
export function exampleFiles(): Map<string, string> {
  const files = new Map<string, string>();
  for (const example of EXAMPLES) {
    const text = serializeScene(example.build());
    const check = parseScene(text, example.file);
    if (!check.ok) throw new Error(formatErrors(example.file, check.errors).join('\n'));
    files.set(example.file, text);
  }
  const index = { scenes: EXAMPLES.map(({ file, name, description }) => ({ file, name, description })) };
  files.set('index.json', JSON.stringify(index, null, 2) + '\n');
  return files;
}

if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  const dir = join(import.meta.dirname, '../../public/scenes');
  mkdirSync(dir, { recursive: true });
  for (const [name, text] of exampleFiles()) writeFileSync(join(dir, name), text);
  console.log(`wrote ${EXAMPLES.length} scenes and index.json to public/scenes/`);
}
