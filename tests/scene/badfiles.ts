// Bad scene files, each with the exact `FILE: path: message` lines the
// validator must give, and whether JSON Schema (public/scene.schema.json) can
// see the problem too: `json` (not JSON at all), `schema` (a structural
// problem the schema also rejects) or `validator` (beyond what a schema can
// say: uniqueness, references, cycles, ranges between fields, OBJ text,
// repeated keys).
import { base, I, rz } from './fixtures';

export type Doc = ReturnType<typeof base>;
export interface Case {
  name: string;
  file: string | ((d: Doc) => void | string);
  expect: string[];
  /** Who can see the problem besides the validator (see the header). */
  kind?: 'json' | 'schema' | 'validator';
}

export const F = 'bad.json';
const MODES = 'step, linear-matrix, polar-slerp, catmull-rom';
const EASES = 'one of linear, ease, ease-in, ease-out, ease-in-out, hold, or [x1, y1, x2, y2]';
const CURVE = '[x1, y1, x2, y2] with x1, x2 in [0, 1] and y1, y2 in [-1, 2]';
const RANGE = '[from, to]: two integer frames with start <= from < to <= end';

/** Makes the base file a version 2 file, then applies `edit`. */
const v2 = (edit: (d: Doc) => void) => (d: Doc) => {
  d.version = 2;
  edit(d);
};

export const cases: Case[] = [
  { name: 'not JSON: trailing comma', kind: 'json', file: '{\n  "format": "inbetween-scene",\n}',
    expect: [`${F}: (root): not valid JSON: line 3, column 1: expected a property name in double quotes, found "}"`] },
  { name: 'not JSON: cut short', kind: 'json', file: '{"format": "inbetween-scene", "objects": [',
    expect: [`${F}: (root): not valid JSON: line 1, column 43: expected a value, found the end of the file`] },
  { name: 'not JSON: single quotes', kind: 'json', file: "{\n\n    'format': 1 }",
    expect: [`${F}: (root): not valid JSON: line 3, column 5: expected a property name in double quotes, found "'"`] },
  { name: 'not JSON: garbage after the value', kind: 'json', file: '{}\n{}',
    expect: [`${F}: (root): not valid JSON: line 2, column 1: unexpected "{" after the end of the JSON value`] },
  { name: 'not JSON: empty file', kind: 'json', file: '',
    expect: [`${F}: (root): not valid JSON: line 1, column 1: expected a value, found the end of the file`] },
  { name: 'not JSON: NaN literal', kind: 'json', file: '{"version": NaN}',
    expect: [`${F}: (root): not valid JSON: line 1, column 13: expected a value, found "N"`] },
  { name: 'root is an array', kind: 'schema', file: '[1, 2]',
    expect: [`${F}: (root): expected a JSON object (an Inbetween scene), got an array`] },
  { name: 'missing format and version', kind: 'schema', file: '{"objects": []}',
    expect: [
      `${F}: format: missing; expected "inbetween-scene" (is this an Inbetween scene file?)`,
      `${F}: version: missing; expected a version number (supported versions: 1, 2)`,
    ] },
  { name: 'wrong format', kind: 'schema', file: (d) => { d.format = 'gltf'; },
    expect: [`${F}: format: expected "inbetween-scene", got "gltf"`] },
  { name: 'unsupported version', kind: 'schema', file: (d) => { d.version = 3; },
    expect: [`${F}: version: unsupported version 3 (supported versions: 1, 2)`] },
  { name: 'version as a string', kind: 'schema', file: (d) => { d.version = '1'; },
    expect: [`${F}: version: expected a version number (supported versions: 1, 2), got a string`] },
  { name: 'unknown root field with a near spelling', kind: 'schema', file: (d) => { d.objetcs = []; },
    expect: [`${F}: objetcs: unknown field; did you mean "objects"?`] },
  { name: 'missing objects', kind: 'schema', file: (d) => { delete d.objects; },
    expect: [`${F}: objects: missing; expected an array of objects`] },
  { name: 'duplicate key', kind: 'validator', file: '{"format": "inbetween-scene", "version": 1, "objects": [], "name": "a", "name": "b"}',
    expect: [`${F}: name: the field "name" appears more than once in the same object`] },
  { name: 'matrix with 15 numbers', kind: 'schema', file: (d) => { d.objects[0].keyframes[1].matrix = I.slice(1); },
    expect: [`${F}: objects[0].keyframes[1].matrix: expected 16 finite numbers, got 15`] },
  { name: 'matrix element a string', kind: 'schema', file: (d) => { d.objects[1].matrix = [...I.slice(0, 5), '1', ...I.slice(6)]; },
    expect: [`${F}: objects[1].matrix: expected 16 finite numbers, element 5 is a string`] },
  { name: 'matrix overflowing number', kind: 'schema', file: (d) => JSON.stringify(d).replace('"matrix":[1,0,0,0', '"matrix":[1e999,0,0,0'),
    expect: [`${F}: objects[0].matrix: expected 16 finite numbers, element 0 is a number too large to represent`] },
  { name: 'matrix not affine', kind: 'schema', file: (d) => { d.objects[2].matrix = [1, 0, 0, 0.5, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]; },
    expect: [`${F}: objects[2].matrix: the last row (elements 3, 7, 11, 15) must be 0, 0, 0, 1 for an affine transform, got 0.5, 0, 0, 1`] },
  { name: 'matrix is an object', kind: 'schema', file: (d) => { d.cameras[0].matrix = { m: 1 }; },
    expect: [`${F}: cameras[0].matrix: expected 16 finite numbers, got an object`] },
  { name: 'fractional keyframe frame', kind: 'schema', file: (d) => { d.objects[0].keyframes[1].frame = 12.5; },
    expect: [`${F}: objects[0].keyframes[1].frame: expected an integer frame, got the number 12.5`] },
  { name: 'duplicate keyframe frame', kind: 'validator', file: (d) => { d.objects[0].keyframes.push({ frame: 24, matrix: rz(90) }); },
    expect: [`${F}: objects[0].keyframes[2].frame: duplicate keyframe at frame 24 (also keyframes[1])`] },
  { name: 'keyframes not an array', kind: 'schema', file: (d) => { d.objects[0].keyframes = { frame: 0 }; },
    expect: [`${F}: objects[0].keyframes: expected an array of keyframes, got an object`] },
  { name: 'unknown field in a keyframe', kind: 'schema', file: (d) => { d.objects[0].keyframes[0].time = 3; },
    expect: [`${F}: objects[0].keyframes[0].time: unknown field; expected one of frame, matrix`] },
  { name: 'unknown parent', kind: 'validator', file: (d) => { d.objects[1].parent = 'Rot'; },
    expect: [`${F}: objects[1].parent: no object named "Rot"`] },
  { name: 'unknown mesh', kind: 'validator', file: (d) => { d.objects[0].mesh = 'Cone'; },
    expect: [`${F}: objects[0].mesh: no mesh named "Cone"; the meshes are Cube, Sphere, Cylinder, Plane, Torus, Tri, Ball`] },
  { name: 'unknown material', kind: 'validator', file: (d) => { d.objects[2].material = 'Blue'; },
    expect: [`${F}: objects[2].material: no material named "Blue"; the materials are Red`] },
  { name: 'material without any declared', kind: 'validator', file: (d) => { d.materials = []; },
    expect: [`${F}: objects[0].material: no material named "Red"; the scene declares no materials`] },
  { name: 'parent cycle of three', kind: 'validator', file: (d) => { d.objects[0].parent = 'Pivot'; },
    expect: [`${F}: objects[0].parent: parent cycle Root -> Pivot -> Arm -> Root (an object cannot be its own ancestor)`] },
  { name: 'object is its own parent', kind: 'validator', file: (d) => { d.objects[2].parent = 'Pivot'; },
    expect: [`${F}: objects[2].parent: parent cycle Pivot -> Pivot (an object cannot be its own ancestor)`] },
  { name: 'duplicate object names', kind: 'validator', file: (d) => { d.objects[2].name = 'Root'; },
    expect: [`${F}: objects[2].name: duplicate object name "Root" (also objects[0])`] },
  { name: 'empty object name', kind: 'schema', file: (d) => { d.objects[2].name = ''; },
    expect: [`${F}: objects[2].name: expected a non-empty string, got an empty string`] },
  { name: 'missing parent field', kind: 'schema', file: (d) => { delete d.objects[0].parent; },
    expect: [`${F}: objects[0].parent: missing; expected a non-empty string or null`] },
  { name: 'empty timeline range', kind: 'validator', file: (d) => { d.timeline.end = 0; },
    expect: [`${F}: timeline.end: the range is empty: end (0) must be greater than start (0)`] },
  { name: 'inverted timeline range', kind: 'validator', file: (d) => { d.timeline.start = 50; },
    expect: [`${F}: timeline.end: the range is inverted: end (48) must be greater than start (50)`] },
  { name: 'fractional timeline start', kind: 'schema', file: (d) => { d.timeline.start = 0.5; },
    expect: [`${F}: timeline.start: expected an integer frame, got the number 0.5`] },
  { name: 'fps zero', kind: 'schema', file: (d) => { d.timeline.fps = 0; },
    expect: [`${F}: timeline.fps: expected a positive number of frames per second, got the number 0`] },
  { name: 'unknown scene interpolation', kind: 'schema', file: (d) => { d.timeline.interpolation = 'slerp'; },
    expect: [`${F}: timeline.interpolation: unknown interpolation "slerp"; expected one of ${MODES}`] },
  { name: 'object interpolation not a string', kind: 'schema', file: (d) => { d.objects[1].interpolation = 3; },
    expect: [`${F}: objects[1].interpolation: expected null or one of ${MODES}, got the number 3`] },
  { name: 'colour component out of range', kind: 'schema', file: (d) => { d.materials[0].color = [0.5, 1.5, 0]; },
    expect: [`${F}: materials[0].color: expected a colour of 3 numbers between 0 and 1, element 1 is 1.5`] },
  { name: 'background with alpha', kind: 'schema', file: (d) => { d.background = [0, 0, 0, 1]; },
    expect: [`${F}: background: expected a colour of 3 numbers between 0 and 1, got 4`] },
  { name: 'background as a hex string', kind: 'schema', file: (d) => { d.background = '#202020'; },
    expect: [`${F}: background: expected a colour of 3 numbers between 0 and 1, got a string`] },
  { name: 'negative shininess', kind: 'schema', file: (d) => { d.materials[0].shininess = -1; },
    expect: [`${F}: materials[0].shininess: expected a number >= 0, got the number -1`] },
  { name: 'mesh with both obj and primitive', kind: 'schema', file: (d) => { d.meshes[1].obj = 'v 0 0 0'; },
    expect: [`${F}: meshes[1]: expected exactly one of "obj" (OBJ text) or "primitive", got both`] },
  { name: 'unknown primitive', kind: 'schema', file: (d) => { d.meshes[1].primitive = 'cone'; },
    expect: [`${F}: meshes[1].primitive: unknown primitive "cone"; expected one of cube, sphere, cylinder, plane, torus`] },
  { name: 'bad OBJ text', kind: 'validator', file: (d) => { d.meshes[0].obj = 'v 0 0 0\nv 1 0\nf 1 2 5\n'; },
    expect: [
      `${F}: meshes[0].obj: line 2: "v" needs 3 to 7 numbers, got 2`,
      `${F}: meshes[0].obj: line 3: vertex index 2 is out of range (1 vertex so far)`,
    ] },
  { name: 'duplicate mesh names', kind: 'validator', file: (d) => { d.meshes[1].name = 'Tri'; },
    expect: [`${F}: meshes[1].name: duplicate mesh name "Tri" (also meshes[0])`] },
  { name: 'camera far before near', kind: 'validator', file: (d) => { d.cameras[0].near = 10; d.cameras[0].far = 5; },
    expect: [`${F}: cameras[0].far: must be greater than near (10), got 5`] },
  { name: 'camera field of view too wide', kind: 'schema', file: (d) => { d.cameras[0].fovY = 180; },
    expect: [`${F}: cameras[0].fovY: expected degrees between 0 and 180 (exclusive), got the number 180`] },
  { name: 'camera near zero', kind: 'schema', file: (d) => { d.cameras[0].near = 0; },
    expect: [`${F}: cameras[0].near: expected a positive distance, got the number 0`] },
  { name: 'light without intensity, position too short', kind: 'schema', file: (d) => { delete d.lights[0].intensity; d.lights[0].position = [1, 2]; },
    expect: [
      `${F}: lights[0].position: expected 3 finite numbers, got 2`,
      `${F}: lights[0].intensity: missing; expected a number >= 0`,
    ] },
  { name: 'objects element not an object', kind: 'schema', file: (d) => { d.objects.push('Head'); },
    expect: [`${F}: objects[3]: expected an object, got a string`] },
  { name: 'odd key names are quoted in paths', kind: 'schema', file: (d) => { d.objects[0]['my key'] = 1; },
    expect: [`${F}: objects[0]["my key"]: unknown field; expected one of name, parent, mesh, material, matrix, keyframes, interpolation`] },
  { name: 'several problems at once, in file order', kind: 'schema', file: (d) => {
    d.timeline.fps = -24;
    d.objects[0].keyframes[0].matrix = [1, 2, 3];
    d.objects[1].parent = 'Nobody';
    d.lights[0].color = [1, 1];
  },
  expect: [
    `${F}: timeline.fps: expected a positive number of frames per second, got the number -24`,
    `${F}: objects[0].keyframes[0].matrix: expected 16 finite numbers, got 3`,
    `${F}: lights[0].color: expected a colour of 3 numbers between 0 and 1, got 2`,
    `${F}: objects[1].parent: no object named "Nobody"`,
  ] },
  // Version 2: timing fields (design.md 3.6).
  { name: 'ease x1 above 1', kind: 'schema', file: v2((d) => { d.objects[0].keyframes[0].ease = [1.5, 0, 1, 1]; }),
    expect: [`${F}: objects[0].keyframes[0].ease: x1 (element 0) must be between 0 and 1, got 1.5`] },
  { name: 'ease x2 below 0', kind: 'schema', file: v2((d) => { d.objects[0].keyframes[0].ease = [0, 0, -0.25, 1]; }),
    expect: [`${F}: objects[0].keyframes[0].ease: x2 (element 2) must be between 0 and 1, got -0.25`] },
  { name: 'ease y2 above 2', kind: 'schema', file: v2((d) => { d.objects[0].keyframes[1].ease = [0, 0, 1, 2.5]; }),
    expect: [`${F}: objects[0].keyframes[1].ease: y2 (element 3) must be between -1 and 2, got 2.5`] },
  { name: 'ease y1 below -1', kind: 'schema', file: v2((d) => { d.objects[0].keyframes[1].ease = [0, -3, 1, 1]; }),
    expect: [`${F}: objects[0].keyframes[1].ease: y1 (element 1) must be between -1 and 2, got -3`] },
  { name: 'unknown ease preset', kind: 'schema', file: v2((d) => { d.objects[0].keyframes[0].ease = 'bounce'; }),
    expect: [`${F}: objects[0].keyframes[0].ease: unknown ease "bounce"; expected ${EASES}`] },
  { name: 'ease with 3 numbers', kind: 'schema', file: v2((d) => { d.objects[0].keyframes[0].ease = [0, 0, 1]; }),
    expect: [`${F}: objects[0].keyframes[0].ease: expected ${CURVE}, got 3`] },
  { name: 'ease element a string', kind: 'schema', file: v2((d) => { d.objects[0].keyframes[0].ease = [0, '0', 1, 1]; }),
    expect: [`${F}: objects[0].keyframes[0].ease: expected ${CURVE}, element 1 is a string`] },
  { name: 'ease a number', kind: 'schema', file: v2((d) => { d.objects[0].keyframes[0].ease = 3; }),
    expect: [`${F}: objects[0].keyframes[0].ease: expected ${EASES}, got the number 3`] },
  { name: 'ease misspelled', kind: 'schema', file: v2((d) => { d.objects[0].keyframes[0].eas = 'ease'; }),
    expect: [`${F}: objects[0].keyframes[0].eas: unknown field; did you mean "ease"?`] },
  { name: 'loop mode "bounce"', kind: 'schema', file: v2((d) => { d.timeline.loop = 'bounce'; }),
    expect: [`${F}: timeline.loop: unknown loop mode "bounce"; expected one of loop, once, ping-pong`] },
  { name: 'loop mode not a string', kind: 'schema', file: v2((d) => { d.timeline.loop = true; }),
    expect: [`${F}: timeline.loop: expected one of loop, once, ping-pong, got true`] },
  { name: 'speed 0', kind: 'schema', file: v2((d) => { d.timeline.speed = 0; }),
    expect: [`${F}: timeline.speed: expected a non-zero number (negative plays backwards), got the number 0`] },
  { name: 'speed a string', kind: 'schema', file: v2((d) => { d.timeline.speed = 'fast'; }),
    expect: [`${F}: timeline.speed: expected a non-zero number (negative plays backwards), got a string`] },
  { name: 'play range past the end', kind: 'validator', file: v2((d) => { d.timeline.playRange = [10, 60]; }),
    expect: [`${F}: timeline.playRange: the play range 10..60 must lie within the timeline's start..end (0..48)`] },
  { name: 'play range before the start', kind: 'validator', file: v2((d) => { d.timeline.start = 5; d.timeline.playRange = [0, 10]; }),
    expect: [`${F}: timeline.playRange: the play range 0..10 must lie within the timeline's start..end (5..48)`] },
  { name: 'play range with from = to', kind: 'validator', file: v2((d) => { d.timeline.playRange = [20, 20]; }),
    expect: [`${F}: timeline.playRange: from (20) must be less than to (20)`] },
  { name: 'play range inverted', kind: 'validator', file: v2((d) => { d.timeline.playRange = [30, 10]; }),
    expect: [`${F}: timeline.playRange: from (30) must be less than to (10)`] },
  { name: 'play range of non-integers', kind: 'schema', file: v2((d) => { d.timeline.playRange = [1.5, 20]; }),
    expect: [`${F}: timeline.playRange: expected ${RANGE}, element 0 is 1.5, not an integer`] },
  { name: 'play range of 3 numbers', kind: 'schema', file: v2((d) => { d.timeline.playRange = [1, 2, 3]; }),
    expect: [`${F}: timeline.playRange: expected ${RANGE}, got 3`] },
  { name: 'play range null', kind: 'schema', file: v2((d) => { d.timeline.playRange = null; }),
    expect: [`${F}: timeline.playRange: expected ${RANGE}, got null`] },
  { name: 'play range misspelled', kind: 'schema', file: v2((d) => { d.timeline.playrange = [1, 2]; }),
    expect: [`${F}: timeline.playrange: unknown field; did you mean "playRange"?`] },
  { name: 'version 2 timeline fields in a version 1 file', kind: 'schema', file: (d) => { d.timeline.loop = 'once'; d.timeline.speed = 2; },
    expect: [
      `${F}: timeline.loop: a version 2 field, but the file says "version": 1; set "version": 2 to use it`,
      `${F}: timeline.speed: a version 2 field, but the file says "version": 1; set "version": 2 to use it`,
    ] },
  { name: 'an ease in a version 1 file', kind: 'schema', file: (d) => { d.objects[0].keyframes[1].ease = 'linear'; },
    expect: [`${F}: objects[0].keyframes[1].ease: a version 2 field, but the file says "version": 1; set "version": 2 to use it`] },
];

/** The file text of a case. */
export function textOf(c: Case): string {
  if (typeof c.file === 'string') return c.file;
  const d = base();
  const replaced = c.file(d);
  return typeof replaced === 'string' ? replaced : JSON.stringify(d, null, 2);
}

