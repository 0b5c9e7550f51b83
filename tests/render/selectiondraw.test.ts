// A selection-only redraw (instances.ts packItems, shading.ts uploadBatch)
// against a recording stand-in for WebGL2 that keeps the instance buffer's
// bytes: the redraw sends only the changed selection flags, and what the GPU
// then holds is exactly what a full pack of the new state would upload. A
// moved world (new version), a new view, new items or a new stream repack and
// upload whole.
import { describe, expect, it } from 'vitest';
import { mat4 } from 'gl-matrix';
import { InstanceBatch, INSTANCE_FLOATS, SLOT, type Instanceable } from '../../src/render/instances';
import { createCatalog } from '../../src/render/mesh';
import { cube, sphere } from '../../src/render/primitives';
import { createViewCull, setViewCull, type ViewCull } from '../../src/render/culling';
import { drawBatch } from '../../src/render/shading';
import { createStreamBuffer } from '../../src/render/buffer';
import type { MeshTable } from '../../src/render/geometry';

const ARRAY_BUFFER = 0x8892;

/** WebGL2 stand-in: logs uploads and draws, and keeps each buffer's bytes. */
function fakeGl() {
  const log: string[] = [];
  const store = new Map<object, Float32Array>();
  let bound: object | null = null;
  const gl = {
    ARRAY_BUFFER, FLOAT: 0x1406, UNSIGNED_INT: 0x1405, TRIANGLES: 4, CW: 0x900, CCW: 0x901, DYNAMIC_DRAW: 0x88e8,
    createBuffer: () => ({}),
    bindBuffer: (_t: number, b: object) => { bound = b; },
    bufferData(_t: number, size: number) { log.push(`bufferData ${size}`); store.set(bound!, new Float32Array(size / 4)); },
    bufferSubData(_t: number, at: number, src: Float32Array, from: number, length: number) {
      log.push(`bufferSubData ${at} ${length}`);
      store.get(bound!)!.set(src.subarray(from, from + length), at / 4);
    },
    bindVertexArray() {}, vertexAttribPointer() {}, vertexAttribIPointer() {}, frontFace() {},
    drawElementsInstanced(_m: number, _n: number, _t: number, _o: number, count: number) { log.push(`draw ${count}`); },
  };
  return { gl: gl as unknown as WebGL2RenderingContext, log, store };
}

const catalog = createCatalog(new Map([['Cube', cube()], ['Sphere', sphere(8, 4)]]));
const table: MeshTable = { catalog, meshes: Array.from({ length: catalog.meshCount }, () => ({ vao: {}, indexCount: 36 })) as unknown as MeshTable['meshes'] };

/** n items in a row along x, alternating meshes (so the pack reorders them), none selected. */
function items(n: number): Instanceable[] {
  return Array.from({ length: n }, (_, i) => ({
    mesh: i % 2 ? 'Sphere' : 'Cube', world: mat4.fromTranslation(new Float64Array(16), [0.3 * (i - n / 2), 0, -10]),
    color: [0.5, 0.5, 0.5] as const, selected: false,
  }));
}

/** A camera at the origin looking down -z, `height` device pixels tall. */
function view(height = 600, x = 0): ViewCull {
  const proj = mat4.perspective(new Float64Array(16), 1, 1.5, 0.1, 100);
  const v = mat4.fromTranslation(new Float64Array(16), [x, 0, 0]);
  const vp = mat4.multiply(new Float64Array(16), proj, v);
  return setViewCull(createViewCull(), vp, proj[0], proj[5], height);
}

const counts = () => ({ drawCalls: 0, triangles: 0 });

/** What a fresh batch would upload for `list` now. */
function fullPack(list: Instanceable[], cull: ViewCull): Float32Array {
  const b = new InstanceBatch();
  b.pack(list, catalog, cull);
  return b.data.slice(0, b.count * INSTANCE_FLOATS);
}

describe('a selection-only redraw', () => {
  it('uploads only the two changed selection flags, and the GPU then holds what a full pack would', () => {
    const { gl, log, store } = fakeGl();
    const stream = createStreamBuffer(gl);
    const batch = new InstanceBatch(), list = items(40), cull = view();
    batch.packItems(list, catalog, cull, 7);
    drawBatch(gl, table, batch, stream, counts());
    const full = batch.count * INSTANCE_FLOATS;
    expect(batch.count).toBe(40);
    expect(log.filter((l) => l.startsWith('buffer'))).toEqual([`bufferData ${Math.max(4 * full, 4096)}`, `bufferSubData 0 ${full}`]);

    list[3].selected = true;
    log.length = 0;
    batch.packItems(list, catalog, cull, 7);
    drawBatch(gl, table, batch, stream, counts());
    list[3].selected = false;
    list[30].selected = true;
    batch.packItems(list, catalog, cull, 7);
    drawBatch(gl, table, batch, stream, counts());
    const uploads = log.filter((l) => l.startsWith('buffer'));
    expect(uploads).toHaveLength(3); // one flag on, then one off and one on
    expect(uploads.every((l) => / 1$/.test(l))).toBe(true);
    const slots = uploads.map((l) => (Number(l.split(' ')[1]) / 4 - SLOT.selected) / INSTANCE_FLOATS);
    expect(slots.every((s) => Number.isInteger(s) && s >= 0 && s < 40)).toBe(true);
    expect(log.filter((l) => l.startsWith('draw'))).toHaveLength(4); // both groups drawn each time
    expect(Array.from(store.get(stream.buffer)!.subarray(0, full))).toEqual(Array.from(fullPack(list, cull)));
  });

  it('with nothing changed, re-sends nothing; a new version, view, items array or stream sends the whole pack', () => {
    const { gl, log, store } = fakeGl();
    const stream = createStreamBuffer(gl);
    const batch = new InstanceBatch(), list = items(10);
    const whole = () => log.filter((l) => l.startsWith('bufferSubData 0 ')).length;
    const draw = (cull: ViewCull, version: number | undefined, l = list, s = stream) => {
      batch.packItems(l, catalog, cull, version);
      drawBatch(gl, table, batch, s, counts());
    };
    draw(view(), 1);
    log.length = 0;
    draw(view(), 1);
    expect(log.filter((l) => l.startsWith('buffer'))).toEqual([]);
    (list[2].world as Float64Array)[13] = 0.5; // a world moved: the caller changes the version
    draw(view(), 2);
    expect(whole()).toBe(1);
    expect(Array.from(store.get(stream.buffer)!.subarray(0, 10 * INSTANCE_FLOATS))).toEqual(Array.from(fullPack(list, view())));
    draw(view(600, 0.25), 2); // the camera moved
    expect(whole()).toBe(2);
    draw(view(500, 0.25), 2); // the pane got shorter (levels of detail may change)
    expect(whole()).toBe(3);
    draw(view(500, 0.25), 2, items(10)); // other items
    expect(whole()).toBe(4);
    const other = createStreamBuffer(gl);
    draw(view(500, 0.25), 2, undefined, other); // a stream holding something else (a restored context)
    expect(whole()).toBe(5);
    draw(view(500, 0.25), undefined); // no version: always repacked
    draw(view(500, 0.25), undefined);
    expect(whole()).toBe(7);
  });

  it('sends the whole pack when more flags changed than it lists', () => {
    const { gl, log, store } = fakeGl();
    const stream = createStreamBuffer(gl);
    const batch = new InstanceBatch(), list = items(30), cull = view();
    batch.packItems(list, catalog, cull, 0);
    drawBatch(gl, table, batch, stream, counts());
    for (let i = 0; i < 20; i++) list[i].selected = true;
    log.length = 0;
    batch.packItems(list, catalog, cull, 0);
    drawBatch(gl, table, batch, stream, counts());
    expect(log.filter((l) => l.startsWith('buffer'))).toEqual([`bufferSubData 0 ${30 * INSTANCE_FLOATS}`]);
    expect(Array.from(store.get(stream.buffer)!.subarray(0, 30 * INSTANCE_FLOATS))).toEqual(Array.from(fullPack(list, cull)));
  });
});

describe('a redraw after some items moved (Pane.movedItems)', () => {
  /** The moved list for items `which` since version `since`. */
  const moved = (since: number, ...which: number[]) => ({ since, items: which, count: which.length });

  it('re-sends just the moved instances, and the GPU then holds what a full pack would', () => {
    const { gl, log, store } = fakeGl();
    const stream = createStreamBuffer(gl);
    const batch = new InstanceBatch(), list = items(40), cull = view();
    batch.packItems(list, catalog, cull, 1);
    drawBatch(gl, table, batch, stream, counts());
    log.length = 0;
    (list[5].world as Float64Array)[13] = 0.25; // up a little: still in view, same group
    (list[22].world as Float64Array)[12] += 0.05;
    list[9].selected = true;
    batch.packItems(list, catalog, cull, 2, moved(1, 5, 22));
    drawBatch(gl, table, batch, stream, counts());
    const uploads = log.filter((l) => l.startsWith('buffer'));
    expect(uploads.filter((l) => l.endsWith(` ${INSTANCE_FLOATS}`))).toHaveLength(2); // two whole instances
    expect(uploads.filter((l) => l.endsWith(' 1'))).toHaveLength(1); // and one selection flag
    expect(uploads).toHaveLength(3);
    expect(Array.from(store.get(stream.buffer)!.subarray(0, 40 * INSTANCE_FLOATS))).toEqual(Array.from(fullPack(list, cull)));
  });

  it('packs anew when a moved item leaves the view or turns mirrored, when the list is from another version, or unknown', () => {
    const { gl, log, store } = fakeGl();
    const stream = createStreamBuffer(gl);
    const batch = new InstanceBatch(), list = items(12), cull = view();
    const whole = () => log.filter((l) => l.startsWith('bufferSubData 0 ')).length;
    const draw = (version: number, m: ReturnType<typeof moved> | null) => {
      batch.packItems(list, catalog, cull, version, m);
      drawBatch(gl, table, batch, stream, counts());
      expect(Array.from(store.get(stream.buffer)!.subarray(0, batch.count * INSTANCE_FLOATS))).toEqual(Array.from(fullPack(list, cull)));
    };
    draw(1, null);
    expect(whole()).toBe(1);
    (list[4].world as Float64Array)[14] = 50; // behind the camera: culled
    draw(2, moved(1, 4));
    expect(batch.count).toBe(11);
    expect(whole()).toBe(2);
    (list[4].world as Float64Array)[14] = -10; // back in view
    draw(3, moved(2, 4));
    expect(batch.count).toBe(12);
    expect(whole()).toBe(3);
    (list[6].world as Float64Array)[0] = -1; // mirrored: another group
    draw(4, moved(3, 6));
    expect(whole()).toBe(4);
    (list[7].world as Float64Array)[13] = 0.1;
    draw(5, moved(3, 7)); // listed since version 3, but the last pack is at 4
    expect(whole()).toBe(5);
    (list[7].world as Float64Array)[13] = 0.2;
    draw(6, null); // moved, which is not known
    expect(whole()).toBe(6);
    (list[8].world as Float64Array)[13] = 0.2;
    draw(7, moved(6, 8)); // and now just the one
    expect(whole()).toBe(6);
  });
});
