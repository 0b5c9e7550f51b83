// Cross-reference checks between the parts of a scene file: unique names per
// kind, parent/mesh/material names that exist, and parent cycles (named in
// full, e.g. `A -> B -> A`).
// Invariants: each problem is reported once, at the object whose field is
// wrong; a cycle is reported at its first member in file order.
// Cost: O(objects + names).
import type { Checker } from './check';
import { BUILTIN_MESHES } from './model';
import type { ObjectDraft } from './sections';

interface Named {
  name?: string;
}

/** The parts whose references are checked. */
export interface Parts {
  meshes: Named[];
  materials: Named[];
  objects: ObjectDraft[];
  cameras: Named[];
  lights: Named[];
}

/** Reports duplicates, dangling names and parent cycles. */
export function checkReferences(c: Checker, parts: Parts): void {
  uniqueNames(c, 'meshes', 'mesh', parts.meshes);
  uniqueNames(c, 'materials', 'material', parts.materials);
  const objectIndex = uniqueNames(c, 'objects', 'object', parts.objects);
  uniqueNames(c, 'cameras', 'camera', parts.cameras);
  uniqueNames(c, 'lights', 'light', parts.lights);
  const meshes = [...BUILTIN_MESHES, ...declared(parts.meshes)];
  const materials = declared(parts.materials);
  parts.objects.forEach((o, i) => {
    if (typeof o.parent === 'string' && !objectIndex.has(o.parent)) {
      c.add(['objects', i, 'parent'], `no object named "${o.parent}"`);
    }
    if (typeof o.mesh === 'string' && !meshes.includes(o.mesh)) {
      c.add(['objects', i, 'mesh'], `no mesh named "${o.mesh}"; the meshes are ${meshes.join(', ')}`);
    }
    if (typeof o.material === 'string' && !materials.includes(o.material)) {
      const known = materials.length > 0 ? `the materials are ${materials.join(', ')}` : 'the scene declares no materials';
      c.add(['objects', i, 'material'], `no material named "${o.material}"; ${known}`);
    }
  });
  findCycles(c, parts.objects, objectIndex);
}

function declared(list: Named[]): string[] {
  const names = list.map((x) => x.name).filter((n): n is string => n !== undefined);
  return [...new Set(names)];
}

/** Reports repeated names; returns each name's first index. */
function uniqueNames(c: Checker, key: string, kind: string, list: Named[]): Map<string, number> {
  const first = new Map<string, number>();
  list.forEach((x, i) => {
    if (x.name === undefined) return;
    const j = first.get(x.name);
    if (j === undefined) first.set(x.name, i);
    else c.add([key, i, 'name'], `duplicate ${kind} name "${x.name}" (also ${key}[${j}])`);
  });
  return first;
}

/** Follows parent links iteratively (no recursion) and reports each cycle once. */
function findCycles(c: Checker, objects: ObjectDraft[], index: Map<string, number>): void {
  const state = new Uint8Array(objects.length); // 0 new, 1 on the current walk, 2 done
  const parentOf = (i: number): number | undefined => {
    const p = objects[i].parent;
    return typeof p === 'string' ? index.get(p) : undefined;
  };
  for (let i = 0; i < objects.length; i++) {
    const walk: number[] = [];
    let cur: number | undefined = i;
    while (cur !== undefined && state[cur] === 0) {
      state[cur] = 1;
      walk.push(cur);
      cur = parentOf(cur);
    }
    if (cur !== undefined && state[cur] === 1) {
      const cycle = walk.slice(walk.indexOf(cur));
      const head = cycle.reduce((a, b) => Math.min(a, b));
      const names = [head];
      for (let k = parentOf(head); k !== undefined && k !== head; k = parentOf(k)) names.push(k);
      const text = [...names, head].map((k) => objects[k].name).join(' -> ');
      c.add(['objects', head, 'parent'], `parent cycle ${text} (an object cannot be its own ancestor)`);
    }
    for (const k of walk) state[k] = 2;
  }
}
