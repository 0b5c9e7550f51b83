// The all-linear default is bit-identical to the code before per-key easing:
// every example scene and 40 random timelines, in every mode, hash to the
// digests recorded from that code (tests/anim/digest.ts explains the file).
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { MODES } from '../../src/anim';
import { SNAPSHOT, digest, exampleFiles, randomDigest } from './digest';

const snapshot = JSON.parse(readFileSync(SNAPSHOT, 'utf8')) as Record<string, Record<string, string>>;

describe('linear default, bit for bit', () => {
  it('the snapshot covers every example scene', () => {
    expect(Object.keys(snapshot).sort()).toEqual(['(random)', ...exampleFiles()].sort());
  });
  for (const file of exampleFiles()) {
    for (const mode of MODES) {
      it(`${file} in ${mode}`, () => expect(digest(file, mode)).toBe(snapshot[file][mode]));
    }
  }
  for (const mode of MODES) {
    it(`random timelines in ${mode}`, () => expect(randomDigest(mode)).toBe(snapshot['(random)'][mode]));
  }
});
