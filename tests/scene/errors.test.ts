// Bad scene files, each with the exact `FILE: path: message` lines expected.
import { describe, expect, it } from 'vitest';
import { formatErrors, parseScene } from '../../src/scene';
import { base, tr } from './fixtures';
import { F, cases, textOf } from './badfiles';

describe('bad scene files', () => {
  it('has at least 30 cases', () => expect(cases.length).toBeGreaterThanOrEqual(30));
  it('the base file is valid', () => expect(parseScene(JSON.stringify(base()), F).ok).toBe(true));
  for (const c of cases) {
    it(c.name, () => {
      const result = parseScene(textOf(c), F);
      expect(result.ok).toBe(false);
      if (!result.ok) expect(formatErrors(F, result.errors)).toEqual(c.expect);
    });
  }
});

describe('prototype keys', () => {
  it('__proto__ and constructor are data, reported as unknown fields, and pollute nothing', () => {
    const text = '{"format":"inbetween-scene","version":1,"objects":[],"__proto__":{"polluted":1},"constructor":{"prototype":{"x":1}}}';
    const result = parseScene(text, F);
    expect(result.ok).toBe(false);
    if (!result.ok) {
      expect(formatErrors(F, result.errors)).toEqual([
        `${F}: __proto__: unknown field; expected one of format, version, name, timeline, background, meshes, materials, objects, cameras, lights`,
        `${F}: constructor: unknown field; expected one of format, version, name, timeline, background, meshes, materials, objects, cameras, lights`,
      ]);
    }
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
    expect(({} as Record<string, unknown>).x).toBeUndefined();
  });

  it('objects may be named __proto__ and constructor', () => {
    const d = base();
    d.objects[0].name = '__proto__';
    d.objects[1].parent = '__proto__';
    d.objects[2].name = 'constructor';
    const result = parseScene(JSON.stringify(d), F);
    expect(result.ok).toBe(true);
    if (result.ok) expect(result.scene.objects.map((o) => o.name)).toEqual(['__proto__', 'Arm', 'constructor']);
  });
});

describe('a deep parent chain', () => {
  it('validates 5,000 nested objects and names a long cycle', () => {
    const objects = Array.from({ length: 5000 }, (_, i) => ({ name: `n${i}`, parent: i > 0 ? `n${i - 1}` : null, mesh: null, matrix: tr(0, 1, 0) }));
    const doc = { format: 'inbetween-scene', version: 1, objects };
    expect(parseScene(JSON.stringify(doc), F).ok).toBe(true);
    objects[0].parent = 'n2';
    const result = parseScene(JSON.stringify(doc), F);
    expect(result.ok).toBe(false);
    if (!result.ok) expect(result.errors.map((e) => e.message)).toEqual(['parent cycle n0 -> n2 -> n1 -> n0 (an object cannot be its own ancestor)']);
  });
});
