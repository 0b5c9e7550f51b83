// warmManipulator (run at idle before the first selection) packs stand-ins
// and leaves the batch empty: a real manipulator packed afterwards gives the
// same instances, groups and order as one packed into a fresh batch.
import { describe, expect, it } from 'vitest';
import { mat4 } from 'gl-matrix';
import { InstanceBatch } from '../../src/render/instances';
import { createCatalog } from '../../src/render/mesh';
import { handleMeshes, packManipulator, warmManipulator } from '../../src/render/manipulator';
import type { Manipulator } from '../../src/render/frame';

const catalog = createCatalog(handleMeshes());
const view = mat4.lookAt(new Float64Array(16), [3, 2, 6], [0.5, 0, 0], [0, 1, 0]);
const proj = mat4.perspective(new Float64Array(16), 0.9, 1.6, 0.1, 100);

function packed(batch: InstanceBatch, m: Manipulator) {
  const n = packManipulator(batch, m, view, proj, 720, catalog);
  return {
    n, data: Array.from(batch.data.subarray(0, 32 * n)), groups: batch.groupCount,
    mesh: Array.from(batch.groupMesh.subarray(0, batch.groupCount)), length: Array.from(batch.groupLength.subarray(0, batch.groupCount)),
  };
}

describe('warmManipulator', () => {
  it('leaves the batch empty', () => {
    const batch = new InstanceBatch();
    warmManipulator(batch, catalog);
    expect(batch.count).toBe(0);
    expect(batch.groupCount).toBe(0);
  });

  for (const kind of ['translate', 'rotate', 'scale'] as const) {
    it(`a ${kind} manipulator packed after it is the one a fresh batch packs`, () => {
      const m: Manipulator = { kind, origin: [0.5, 0.25, -1], basis: [0.8, 0.6, 0, -0.6, 0.8, 0, 0, 0, 1], size: 90, hovered: 1 };
      const warmed = new InstanceBatch();
      warmManipulator(warmed, catalog);
      const fresh = packed(new InstanceBatch(), m);
      expect(fresh.n).toBe(kind === 'rotate' ? 4 : 7);
      expect(packed(warmed, m)).toEqual(fresh);
    });
  }
});
