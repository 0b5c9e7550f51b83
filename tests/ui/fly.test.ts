import { describe, expect, it } from 'vitest';
import { createFlyInput, FlyKeys, SHIFT_DELAY_MS } from '../../src/ui/fly';

describe('FlyKeys', () => {
  it('samples held keys into move and turn vectors', () => {
    const keys = new FlyKeys();
    const out = createFlyInput();
    expect(keys.down('KeyW', 0)).toBe(true);
    expect(keys.down('KeyD', 0)).toBe(true);
    expect(keys.down('ArrowLeft', 0)).toBe(true);
    expect(keys.down('KeyN', 0)).toBe(false);
    expect(keys.sample(out, 10)).toBe(true);
    expect([...out.move]).toEqual([1, 0, -1]);
    expect([...out.turn]).toEqual([0, 1, 0]);
    keys.up('KeyW');
    keys.up('KeyD');
    keys.up('ArrowLeft');
    expect(keys.sample(out, 20)).toBe(false);
    expect([...out.move]).toEqual([0, 0, 0]);
  });

  it('opposite keys cancel', () => {
    const keys = new FlyKeys();
    const out = createFlyInput();
    keys.down('KeyQ', 0);
    keys.down('KeyE', 0);
    keys.sample(out, 1);
    expect(out.turn[2]).toBe(0);
  });

  it('Shift flies down only after the delay and not in a chord', () => {
    const keys = new FlyKeys();
    const out = createFlyInput();
    keys.down('ShiftLeft', 0);
    expect(keys.sample(out, SHIFT_DELAY_MS - 1)).toBe(false);
    expect(keys.sample(out, SHIFT_DELAY_MS)).toBe(true);
    expect(out.move[1]).toBe(-1);
    keys.chord();
    expect(keys.sample(out, SHIFT_DELAY_MS + 100)).toBe(false);
    keys.up('ShiftLeft');
    keys.down('ShiftLeft', 1000);
    expect(keys.sample(out, 1000 + SHIFT_DELAY_MS)).toBe(true);
  });

  it('clear() forgets everything', () => {
    const keys = new FlyKeys();
    keys.down('KeyA', 0);
    keys.clear();
    expect(keys.active()).toBe(false);
  });
});
