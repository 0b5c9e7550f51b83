// public/scene.schema.json (JSON Schema 2020-12) and the validator agree:
// both accept every example and random valid scenes; both reject every bad
// file whose problem is structural; the schema accepts exactly the bad files
// whose problems are beyond it (listed in docs/scene-format.md); and on
// random damage (to a version 1 and a version 2 file) the validator is never
// more lenient than the schema.
import { describe, expect, it } from 'vitest';
import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import fc from 'fast-check';
import Ajv2020 from 'ajv/dist/2020';
import { parseScene } from '../../src/scene';
import { F, cases, textOf } from './badfiles';
import { base } from './fixtures';

const root = join(import.meta.dirname, '../..');
const schema = JSON.parse(readFileSync(join(root, 'public/scene.schema.json'), 'utf8'));
const ajv = new Ajv2020({ allErrors: true, strict: true });
const validate = ajv.compile(schema);
const schemaAccepts = (text: string) => validate(JSON.parse(text)) === true;

describe('scene schema', () => {
  it('is a valid 2020-12 schema', () => {
    expect(schema.$schema).toBe('https://json-schema.org/draft/2020-12/schema');
    expect(ajv.validateSchema(schema)).toBe(true);
  });

  const examples = readdirSync(join(root, 'public/scenes')).filter((f) => f.endsWith('.json') && f !== 'index.json');
  it('finds the examples', () => expect(examples.length).toBeGreaterThanOrEqual(6));
  for (const file of examples) {
    it(`accepts ${file}, as the validator does`, () => {
      const text = readFileSync(join(root, 'public/scenes', file), 'utf8');
      expect(parseScene(text, file).ok).toBe(true);
      expect(validate(JSON.parse(text)), JSON.stringify(validate.errors)).toBe(true);
    });
  }

  it('accepts the minimal and the full test scene', () => {
    expect(schemaAccepts(JSON.stringify(base()))).toBe(true);
    expect(schemaAccepts('{"format": "inbetween-scene", "version": 1, "objects": []}')).toBe(true);
  });

  it('accepts a version 2 file using every timing field, as the validator does', () => {
    const text = JSON.stringify(timed());
    expect(parseScene(text, F).ok).toBe(true);
    expect(validate(JSON.parse(text)), JSON.stringify(validate.errors)).toBe(true);
    for (const ease of ['linear', 'hold', 'ease', 'ease-in', 'ease-out', 'ease-in-out', [0, -1, 1, 2], [1, 2, 0, -1]]) {
      const d = timed();
      d.objects[0].keyframes[1].ease = ease;
      expect([parseScene(JSON.stringify(d), F).ok, schemaAccepts(JSON.stringify(d))]).toEqual([true, true]);
    }
  });

  for (const c of cases.filter((x) => x.kind !== 'json')) {
    const verdict = c.kind === 'schema' ? 'rejects' : 'accepts (beyond a schema)';
    it(`${verdict}: ${c.name}`, () => {
      const text = textOf(c);
      expect(parseScene(text, F).ok).toBe(false);
      expect(schemaAccepts(text)).toBe(c.kind !== 'schema');
    });
  }

  for (const [label, make] of [['version 1', base], ['version 2', timed]] as const) {
    it(`on random damage to a ${label} file, whatever the schema rejects the validator rejects too`, () => {
      const doc = JSON.stringify(make());
      const leaf = fc.oneof(fc.constant(null), fc.boolean(), fc.integer({ min: -3, max: 200 }), fc.double({ noNaN: true, noDefaultInfinity: true }),
        fc.constantFrom('', 'Cube', 'Root', 'step', 'sphere', 'inbetween-scene', 'once', 'hold', 'ease-in', 'bounce'),
        fc.array(fc.double({ min: -1, max: 2, noNaN: true }), { maxLength: 17 }), fc.array(fc.integer({ min: -5, max: 60 }), { maxLength: 3 }));
      fc.assert(fc.property(fc.nat(), leaf, fc.boolean(), (at, value, remove) => {
        const d = JSON.parse(doc);
        const slots: [Record<string, unknown> | unknown[], string | number][] = [];
        const walk = (v: unknown) => {
          if (Array.isArray(v)) v.forEach((x, i) => { slots.push([v, i]); walk(x); });
          else if (v && typeof v === 'object') for (const [k, x] of Object.entries(v)) { slots.push([v as Record<string, unknown>, k]); walk(x); }
        };
        walk(d);
        const [holder, key] = slots[at % slots.length];
        if (remove && !Array.isArray(holder)) delete holder[key as string];
        else (holder as Record<string | number, unknown>)[key] = value;
        const text = JSON.stringify(d);
        if (!schemaAccepts(text)) expect(parseScene(text, F).ok).toBe(false);
      }), { numRuns: 2000 });
    });
  }
});

/** The base scene as version 2 with every timing field. */
function timed() {
  const d = base();
  d.version = 2;
  Object.assign(d.timeline, { loop: 'ping-pong', speed: -1.5, playRange: [6, 30] });
  d.objects[0].keyframes[0].ease = [0.3, -0.4, 0.6, 1.5];
  d.objects[0].keyframes[1].ease = 'ease-in-out';
  return d;
}
