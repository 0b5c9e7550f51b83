import { describe, expect, it } from 'vitest';
import { BINDINGS, matchBinding, type KeyLike } from '../../../src/ui/input/keys';

function ev(key: string, mods: Partial<KeyLike> = {}): KeyLike {
  return { key, code: '', ctrlKey: false, metaKey: false, altKey: false, shiftKey: false, repeat: false, ...mods };
}
const action = (e: KeyLike) => matchBinding(e)?.action ?? null;

describe('matchBinding', () => {
  it('maps every plain key of design.md 3.4', () => {
    const expected: Record<string, string> = {
      '[': 'prev-frame', ']': 'next-frame', '{': 'prev-key', '}': 'next-key', n: 'key', m: 'unkey',
      '\\': 'play', "'": 'pin-timeline', g: 'grid', t: 'translate', r: 'rotate', y: 'scale',
      p: 'parent-space', '=': 'next-camera', '-': 'prev-camera', o: 'orbit', f: 'fly',
      F3: 'open', F4: 'save', Home: 'first-frame', End: 'last-frame', '?': 'help',
    };
    for (const [key, act] of Object.entries(expected)) expect(action(ev(key)), key).toBe(act);
  });

  it('needs Ctrl for open, save, undo and redo, and Ctrl never triggers plain keys', () => {
    expect(action(ev('o', { ctrlKey: true }))).toBe('open');
    expect(action(ev('s', { ctrlKey: true }))).toBe('save');
    expect(action(ev('z', { ctrlKey: true }))).toBe('undo');
    expect(action(ev('Z', { ctrlKey: true, shiftKey: true }))).toBe('redo');
    expect(action(ev('z', { metaKey: true }))).toBe('undo');
    expect(action(ev('n', { ctrlKey: true }))).toBeNull();
    expect(action(ev('s'))).toBeNull();
    expect(action(ev('z'))).toBeNull();
  });

  it('treats Shift as part of the character for plain keys', () => {
    expect(action(ev('N', { shiftKey: true }))).toBe('key');
    expect(action(ev('{', { shiftKey: true }))).toBe('prev-key');
  });

  it('counts AltGr (Ctrl+Alt) as no Ctrl and ignores Alt chords', () => {
    expect(action(ev('[', { ctrlKey: true, altKey: true }))).toBe('prev-frame');
    expect(action(ev('n', { altKey: true }))).toBeNull();
  });

  it('fires held-key repeats only for stepping keys', () => {
    expect(action(ev(']', { repeat: true }))).toBe('next-frame');
    expect(action(ev('\\', { repeat: true }))).toBeNull();
    expect(action(ev('g', { repeat: true }))).toBeNull();
  });

  it('documents every binding', () => {
    for (const b of BINDINGS) {
      expect(b.label.length).toBeGreaterThan(0);
      expect(b.help.length).toBeGreaterThan(0);
    }
  });
});
