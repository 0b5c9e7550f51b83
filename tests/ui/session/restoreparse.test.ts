import { describe, expect, it } from 'vitest';
import { parseScene } from '../../../src/scene';
import type { AutosaveMeta } from '../../../src/ui/session/autosave';
import { PARSER_BASE_CHARS, restoreStored, type BaseParser } from '../../../src/ui/session/restore';

const T = (x: number) => [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, 0, 0, 1];
const TEXT = JSON.stringify({
  format: 'inbetween-scene', version: 1, name: 'Saved',
  timeline: { fps: 24, start: 0, end: 20, interpolation: 'polar-slerp' },
  objects: [{ name: 'A', parent: null, mesh: 'Cube', matrix: T(0), keyframes: [{ frame: 0, matrix: T(0) }, { frame: 10, matrix: T(10) }] }],
});
const META: AutosaveMeta = { session: 'tab-1', format: 'inbetween-autosave', version: 1, revision: 3, savedAt: 1000, name: 'Saved', source: 'saved.json' };

/** A parser that records what it was given and parses like the worker would (parseScene, after reading a Blob). */
function spyParser() {
  const calls: { text: string | Blob; name: string }[] = [];
  const parse: BaseParser = async (text, name) => {
    calls.push({ text, name });
    return parseScene(typeof text === 'string' ? text : await text.text(), name);
  };
  return { calls, parse };
}

function records(base: string | Blob) {
  return new Map<string, unknown>([['meta', META], ['base', base], ['state', { frame: 7, selection: 'A', poses: [], done: [], undone: [] }]]);
}

describe('restoreStored with a BaseParser', () => {
  it('hands a base over the threshold to the parser, as the stored Blob, and lays the records over its scene', async () => {
    const { calls, parse } = spyParser();
    const blob = new Blob([TEXT]);
    const r = await restoreStored(records(blob), parse, TEXT.length - 1);
    expect(calls).toHaveLength(1);
    expect(calls[0].text).toBe(blob);
    expect(calls[0].name).toBe('saved.json');
    if (!r.ok) throw new Error(r.message);
    expect(r.session.scene.objects.map((o) => o.name)).toEqual(['A']);
    expect(r.session.frame).toBe(7);
    expect(r.session.selection).toBe('A');
  });

  it('hands a big string base to the parser too', async () => {
    const { calls, parse } = spyParser();
    const r = await restoreStored(records(TEXT), parse, 10);
    expect(calls.map((c) => c.text)).toEqual([TEXT]);
    expect(r.ok).toBe(true);
  });

  it('parses a base at or under the threshold here, without the parser', async () => {
    const { calls, parse } = spyParser();
    expect(TEXT.length).toBeLessThan(PARSER_BASE_CHARS);
    const r = await restoreStored(records(new Blob([TEXT])), parse);
    expect(calls).toHaveLength(0);
    if (!r.ok) throw new Error(r.message);
    expect(r.session.scene.objects[0].timeline.keys().map((k) => k.frame)).toEqual([0, 10]);
    const exact = await restoreStored(records(TEXT), parse, TEXT.length);
    expect(calls).toHaveLength(0);
    expect(exact.ok).toBe(true);
  });

  it('reports the parser errors as the synchronous path does', async () => {
    const { parse } = spyParser();
    const bad = TEXT.replace('"polar-slerp"', '"wobbly"');
    const viaParser = await restoreStored(records(bad), parse, 10);
    const here = await restoreStored(records(bad));
    expect(viaParser.ok).toBe(false);
    expect(viaParser).toEqual(here);
    if (!viaParser.ok) expect(viaParser.message).toMatch(/^autosave: /);
  });

  it('lays a damaged object record over a parsed big base as a failure naming it', async () => {
    const { parse } = spyParser();
    const recs = records(TEXT);
    recs.set('object/0', { frames: new Float64Array([0]), matrices: new Float64Array(3), interpolation: null });
    const r = await restoreStored(recs, parse, 10);
    expect(r).toEqual({ ok: false, message: expect.stringContaining('the autosave record "object/0" is damaged') });
  });
});
