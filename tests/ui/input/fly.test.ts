import { describe, expect, it } from 'vitest';
import { FlyKeys, SHIFT_DELAY_MS } from '../../../src/ui/input/fly';

function held(keys: FlyKeys, now: number): string[] {
  const out: string[] = [];
  keys.apply(now, (code, down) => {
    if (down) out.push(code);
  });
  return out;
}

describe('FlyKeys', () => {
  it('reports held fly keys and ignores others', () => {
    const keys = new FlyKeys();
    expect(keys.down('KeyW', 0)).toBe(true);
    expect(keys.down('ArrowLeft', 0)).toBe(true);
    expect(keys.down('KeyN', 0)).toBe(false);
    expect(held(keys, 10)).toEqual(['KeyW', 'ArrowLeft']);
    expect(keys.active()).toBe(true);
    keys.up('KeyW');
    keys.up('ArrowLeft');
    expect(held(keys, 20)).toEqual([]);
    expect(keys.active()).toBe(false);
  });

  it('counts a key held twice (auto-repeat) once', () => {
    const keys = new FlyKeys();
    keys.down('KeyA', 0);
    keys.down('KeyA', 30);
    keys.up('KeyA');
    expect(keys.active()).toBe(false);
  });

  it('Shift flies down only after the delay and not in a chord', () => {
    const keys = new FlyKeys();
    keys.down('ShiftLeft', 0);
    expect(keys.effective('ShiftLeft', SHIFT_DELAY_MS - 1)).toBe(false);
    expect(keys.effective('ShiftLeft', SHIFT_DELAY_MS)).toBe(true);
    keys.chord();
    expect(held(keys, SHIFT_DELAY_MS + 100)).toEqual([]);
    keys.up('ShiftLeft');
    keys.down('ShiftLeft', 1000);
    expect(held(keys, 1000 + SHIFT_DELAY_MS)).toEqual(['ShiftLeft', 'ShiftRight']); // either Shift, reported for both
  });

  it('clear() releases everything', () => {
    const keys = new FlyKeys();
    keys.down('KeyA', 0);
    keys.down('ShiftRight', 0);
    keys.clear();
    expect(keys.active()).toBe(false);
    expect(held(keys, 1000)).toEqual([]);
  });
});
