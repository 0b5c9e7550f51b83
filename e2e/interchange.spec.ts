// glTF and XML in the studio (design.md 3.7): a .glb built in the test and
// dropped on the page opens (its nodes in the outliner, its notes in
// [data-testid=import-notes]); a .gltf dropped without its .bin and a
// truncated .glb show an error and keep the scene; an .xml dropped with its
// OBJ opens; [data-testid=export-gltf] downloads `<scene name>.glb`, which
// the Khronos validator accepts with 0 errors.
import type { Page } from '@playwright/test';
import { Document, WebIO } from '@gltf-transform/core';
// @ts-expect-error the validator ships no types
import validator from 'gltf-validator';
import { expect, test, testScene, openScene, waitReady } from './fixtures';

/** A small animated, skinned-free glTF: a textured-material triangle spinning, under a parent. */
async function sampleGlb(): Promise<Uint8Array> {
  const doc = new Document();
  const buffer = doc.createBuffer();
  const pos = doc.createAccessor().setType('VEC3').setBuffer(buffer).setArray(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]));
  const tex = doc.createTexture('tex').setImage(new Uint8Array([137, 80, 78, 71])).setMimeType('image/png');
  const mat = doc.createMaterial('Paint').setBaseColorFactor([0.9, 0.2, 0.1, 1]).setBaseColorTexture(tex);
  const mesh = doc.createMesh('Tri').addPrimitive(doc.createPrimitive().setAttribute('POSITION', pos).setMaterial(mat));
  const spinner = doc.createNode('Spinner').setMesh(mesh);
  const base = doc.createNode('Base').setTranslation([0, 1, 0]);
  base.addChild(spinner);
  doc.createScene('s').addChild(base);
  const input = doc.createAccessor().setType('SCALAR').setBuffer(buffer).setArray(new Float32Array([0, 1]));
  const output = doc.createAccessor().setType('VEC4').setBuffer(buffer).setArray(new Float32Array([0, 0, 0, 1, 0, Math.SQRT1_2, 0, Math.SQRT1_2]));
  const sampler = doc.createAnimationSampler().setInput(input).setOutput(output).setInterpolation('LINEAR');
  doc.createAnimation('spin').addSampler(sampler).addChannel(doc.createAnimationChannel().setTargetNode(spinner).setTargetPath('rotation').setSampler(sampler));
  return new WebIO().writeBinary(doc);
}

/** Drops files (name and bytes) on the page as one drag. */
async function dropFiles(page: Page, files: { name: string; bytes: Uint8Array }[]): Promise<void> {
  const payload = files.map((f) => ({ name: f.name, data: Array.from(f.bytes) }));
  const dataTransfer = await page.evaluateHandle((list) => {
    const dt = new DataTransfer();
    for (const f of list) dt.items.add(new File([new Uint8Array(f.data)], f.name));
    return dt;
  }, payload);
  await page.dispatchEvent('body', 'dragenter', { dataTransfer });
  await page.dispatchEvent('body', 'dragover', { dataTransfer });
  await page.dispatchEvent('body', 'drop', { dataTransfer });
}

const objectNames = (page: Page) => page.getByTestId('object-item').evaluateAll((els) => els.map((e) => e.getAttribute('data-name')));

test('a dropped .glb opens with its notes; Export glTF downloads a valid <name>.glb', async ({ page }) => {
  await openScene(page, testScene({ name: 'Before' }));
  await dropFiles(page, [{ name: 'spinner.glb', bytes: await sampleGlb() }]);
  await expect.poll(() => objectNames(page)).toEqual(['Base', 'Spinner']);
  const notes = page.getByTestId('import-notes');
  await expect(notes).toBeVisible();
  await expect(notes.getByTestId('import-note')).toHaveText(['Paint: texture: the base colour texture is left out; its base colour factor is used']);
  await page.locator('[data-testid=object-item][data-name="Spinner"]').click();
  await expect.poll(() => page.getByTestId('keyframe-marker').evaluateAll((els) => els.map((e) => Number(e.getAttribute('data-frame'))))).toEqual([0, 24]);

  const pending = page.waitForEvent('download');
  await page.getByTestId('export-gltf').click();
  const download = await pending;
  expect(download.suggestedFilename()).toBe('spinner.glb');
  const chunks: Buffer[] = [];
  for await (const chunk of await download.createReadStream()) chunks.push(chunk as Buffer);
  const report = await validator.validateBytes(new Uint8Array(Buffer.concat(chunks)));
  expect(report.issues.numErrors).toBe(0);
});

test('a .gltf without its .bin and a truncated .glb show an error and keep the scene', async ({ page }) => {
  await openScene(page, testScene({ name: 'Kept' }));
  const before = await objectNames(page);
  const doc = new Document();
  const buffer = doc.createBuffer();
  const pos = doc.createAccessor().setType('VEC3').setBuffer(buffer).setArray(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]));
  doc.createScene('s').addChild(doc.createNode('N').setMesh(doc.createMesh('m').addPrimitive(doc.createPrimitive().setAttribute('POSITION', pos))));
  const { json } = await new WebIO().writeJSON(doc, { basename: 'model' });
  await dropFiles(page, [{ name: 'model.gltf', bytes: new TextEncoder().encode(JSON.stringify(json)) }]);
  await expect(page.getByTestId('error')).toHaveText(/model\.gltf: buffers\[0\]\.uri: the file "model\.bin" is missing/);
  expect(await objectNames(page)).toEqual(before);
  const glb = await sampleGlb();
  await dropFiles(page, [{ name: 'cut.glb', bytes: glb.slice(0, 40) }]);
  await expect(page.getByTestId('error')).toHaveText(`cut.glb: (root): truncated GLB: the header says ${glb.length} bytes, the file has 40`);
  expect(await objectNames(page)).toEqual(before);
  await expect(page.getByTestId('import-notes')).toBeHidden();
});

test('an .xml dropped with its OBJ file opens at the framework\'s placement', async ({ page }) => {
  await page.goto('/');
  await waitReady(page);
  const xml = '<?xml version="1.0"?><scene><mesh><name>Tri.obj</name><data><file>data/meshes/tri.obj</file></data></mesh>'
    + '<object><name>Body</name><data><mesh>Cube</mesh><translation>0 1 0</translation></data></object>'
    + '<object><name>Head</name><data><parent>Body</parent><mesh>Tri.obj</mesh><translation>0 2 0</translation></data></object></scene>';
  await dropFiles(page, [
    { name: 'Robot.xml', bytes: new TextEncoder().encode(xml) },
    { name: 'tri.obj', bytes: new TextEncoder().encode('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n') },
  ]);
  await expect.poll(() => objectNames(page)).toEqual(['Body', 'Body#mesh', 'Head']);
  await expect(page.getByTestId('import-notes')).toBeHidden();
});
