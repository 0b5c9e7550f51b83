import { describe, expect, it } from 'vitest';
import { baseName, parseIndex } from '../../../src/ui/files/loader';

describe('example index', () => {
  it('reads objects, plain names and a { scenes } wrapper', () => {
    expect(parseIndex([{ file: 'robot.json', name: 'Robot arm' }, 'solar-system.json'])).toEqual([
      { label: 'Robot arm', url: 'scenes/robot.json' },
      { label: 'Solar system', url: 'scenes/solar-system.json' },
    ]);
    expect(parseIndex({ scenes: ['scenes/a.json'] })).toEqual([{ label: 'A', url: 'scenes/a.json' }]);
  });
  it('skips entries that are not plain scene files', () => {
    expect(parseIndex(['../secret.json', 'index.json', 'x.txt', 42, { file: 'https://evil/x.json' }])).toEqual([]);
    expect(parseIndex('nope')).toEqual([]);
  });
});

describe('baseName', () => {
  it('takes the last path segment without query', () => {
    expect(baseName('scenes/robot.json?x=1')).toBe('robot.json');
    expect(baseName('robot.json')).toBe('robot.json');
    expect(baseName('http://h/a/b.json#f')).toBe('b.json');
  });
});
