// Issue 13, defects 8-11: what the picture and its controls say. The View window's LIC
// section describes the scene's field in the scene, the demo fields only in the bare shell
// (8); a change of N depends only on the design and the new N, and the page says in one
// line what was rounded (9); the cover .obj is "as shown" by default, "exact, colocated" on
// request (10); "colour by component" and the component count beside the picture (11).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openScenePage, waitFrames, canvasPixels, bridgeAsync } from './harness.mjs';

let env, tab, page, initial;

const run = (name, ...args) => bridgeAsync(page, name, ...args);
const scene = () => page.evaluate(() => window.bcs.sceneState());

before(async () => {
  env = await launch();
  tab = await openScenePage(env, { width: 1000, height: 700 });
  page = tab.page;
  initial = await page.evaluate(() => window.bcs.sceneJson(false));
});

after(async () => {
  await tab?.close();
  await env?.close();
});

async function fresh() {
  await page.evaluate((j) => window.bcs.loadSceneJson(j), initial);
  await page.evaluate(() => document.getElementById('message-close').click());
  await run('setLic', { on: false });
  await waitFrames(page, 2);
}

test('in the scene the LIC section shows the scene\'s field and N; demo fields only in the shell (defect 8)', async () => {
  await fresh();
  await run('setPanelsVisible', true);
  let lic = (await run('setLic', { on: true })).value;
  assert.equal(lic.field, 'scene', 'LIC describes the scene\'s field');
  assert.equal(lic.N, 2, 'with the scene\'s N');
  await run('setNStaged', 3);
  await waitFrames(page, 3);
  lic = (await page.evaluate(() => window.bcs.state())).lic;
  assert.equal(lic.N, 3, 'and follows it');
  let items = await page.evaluate(() => window.bcs.uiItems());
  assert.ok(items['LIC scene field'], 'the View window says which field it shows');
  assert.equal(items['LIC field'], undefined, 'no demo-field choice in the scene');
  assert.equal(items['LIC N'], undefined, 'no N of its own in the scene');
  assert.match((await run('setLic', { field: 'parallels' })).error ?? '', /the scene's field/, 'a demo field is refused in the scene');
  // The bare shell keeps its demo fields.
  await run('showScene', false);
  await waitFrames(page, 3);
  lic = (await page.evaluate(() => window.bcs.state())).lic;
  assert.equal(lic.field, 'parallels');
  items = await page.evaluate(() => window.bcs.uiItems());
  assert.ok(items['LIC field'], 'the shell offers its demo fields');
  await run('showScene', true);
  await run('setLic', { on: false });
});

test('N along 2 -> 3 -> 4 -> 6 ends where 2 -> 6 does, and the page says what was rounded (defect 9)', async () => {
  const finals = [];
  let note3 = null, message3 = null;
  for (const path of [[6], [3, 4, 6]]) {
    await fresh();
    const design = (await scene()).singularities;
    for (const N of path) {
      const r = await run('setNStaged', N);
      assert.equal(r.error, undefined, r.error);
      if (N === 3) {
        note3 = r.value.fieldNote;
        message3 = (await page.locator('#message').isVisible()) ? await page.locator('#message-text').textContent() : null;
      }
    }
    const s = await scene();
    finals.push({ singularities: s.singularities.map((x) => [x.vertex, x.k]), chi: s.cover.chi, note: s.fieldNote });
    assert.deepEqual(finals.at(-1).singularities, design.map((x) => [x.vertex, 3 * x.k]), `path ${path}: indices +-1/2 at the same vertices`);
  }
  assert.deepEqual(finals[1], finals[0], 'the same final state along both paths');
  assert.equal(finals[0].chi, -6);
  assert.equal(finals[0].note, 'N 2 -> 6: every index kept');
  assert.match(note3 ?? '', /^N 2 -> 3: 2 indices rounded to the nearest k\/3 \(vertex \d+: [+-]1\/2 -> [+-]2\/3/);
  assert.equal(message3, note3, 'the page says it in one line');
  const items = await page.evaluate(async () => { window.bcs.setPanelsVisible(true); await window.bcs.waitFrames(3); return window.bcs.uiItems(); });
  assert.ok(items['N note'], 'the Scene window shows the note under N');
});

const distinctPositions = (obj) => new Set(obj.split('\n').filter((l) => l.startsWith('v ')).map((l) => l.trim())).size;
const counts = (obj) => ({
  V: obj.split('\n').filter((l) => l.startsWith('v ')).length,
  F: obj.split('\n').filter((l) => l.startsWith('f ')).length,
});

test('the cover .obj is "as shown" by default and "exact, colocated" on request (defect 10)', async () => {
  await fresh();
  await run('setRealization', { mode: 'stacked', explode: 0.5 });
  const s = await scene();
  const shown = (await run('coverObj')).value;
  const exact = (await run('coverObj', 'exact')).value;
  assert.deepEqual(counts(shown), counts(exact), 'the same cover either way');
  assert.equal(counts(shown).V, s.cover.V);
  assert.ok(distinctPositions(exact) <= s.coverBase.V, 'exact: every lift at its base vertex');
  assert.ok(distinctPositions(shown) > 1.5 * s.coverBase.V, `as shown: the layers apart (${distinctPositions(shown)} positions for ${s.cover.V} vertices)`);
  // The page's download button gives the picture on screen, the other one the exact file.
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#save-obj')]);
  const text = await new Promise((resolve, reject) => {
    download.createReadStream().then((stream) => {
      let t = '';
      stream.on('data', (c) => { t += c; });
      stream.on('end', () => resolve(t));
      stream.on('error', reject);
    }, reject);
  });
  assert.equal(distinctPositions(text), distinctPositions(shown), 'the download is "as shown"');
  assert.equal(await page.locator('#save-obj-exact').count(), 1, 'and "exact, colocated" is offered beside it');
});

// Chromaticity of a pixel (brightness removed: shading scales all three channels).
const chroma = ([r, g, b]) => { const s = r + g + b || 1; return [r / s, g / s, b / s]; };
const chromaDistance = (a, b) => Math.max(...a.map((x, i) => Math.abs(x - b[i])));

// A pixel of each cover layer: a face centre where hitTest says that layer is in front.
async function layerPixels(N) {
  return page.evaluate(async (n) => {
    const out = [];
    for (let l = 0; l < n; ++l) {
      for (let f = 0; f < 1200; f += 7) {
        const w = window.bcs.faceWorld(f, l + 1);
        const q = window.bcs.project(w);
        const hit = window.bcs.hitTest(q.x, q.y);
        if (hit && hit.layer === l + 1) { out.push([Math.round(q.x), Math.round(q.y)]); break; }
      }
    }
    return out;
  }, N);
}

test('"colour by component" tells a connected cover from two components, and the count is beside the picture (defect 11)', async () => {
  await fresh();
  const s0 = await scene();
  // Two components: no singularities, trivial holonomies (the torus N = 2 without the pair).
  const [a, b] = s0.singularities.map((x) => x.vertex);
  await run('removePair', a, b);
  await run('setHolonomy', 0, 0);
  let s = (await run('setHolonomy', 1, 0)).value;
  assert.equal(s.cover.components, 2);
  await run('setArrangement', 'cover');
  await run('setRealization', { mode: 'stacked', explode: 0.3 });
  const r = await run('setColourBy', 'component');
  assert.equal(r.error, undefined, r.error);
  assert.equal(r.value.colourBy, 'component');
  await run('setPanelsVisible', false);
  await waitFrames(page, 3);
  const where = await layerPixels(2);
  assert.equal(where.length, 2, 'both layers are in view');
  let img = await canvasPixels(page);
  const two = where.map(([x, y]) => chroma(img.at(x, y)));
  assert.ok(chromaDistance(two[0], two[1]) > 0.1, `two components, two colours: ${JSON.stringify(two)}`);
  // Connected (holonomy 1 on one loop): one component, one colour.
  s = (await run('setHolonomy', 0, 1)).value;
  assert.equal(s.cover.components, 1);
  await waitFrames(page, 3);
  img = await canvasPixels(page);
  const one = (await layerPixels(2)).map(([x, y]) => chroma(img.at(x, y)));
  assert.ok(chromaDistance(one[0], one[1]) < 0.05, `one component, one colour: ${JSON.stringify(one)}`);
  // The count beside the picture.
  const label = (await scene()).componentLabel;
  assert.equal(label, 'cover: connected (1 component)');
  await run('setPanelsVisible', true);
  await waitFrames(page, 3);
  const items = await page.evaluate(() => window.bcs.uiItems());
  const at = items['cover components'];
  assert.ok(at, 'the count is drawn on the canvas');
  const size = await page.evaluate(() => window.bcs.state().canvas);
  assert.ok(at.x >= 0 && at.y >= 0 && at.x + at.w <= size.cssWidth && at.y + at.h <= size.cssHeight, `inside the canvas: ${JSON.stringify(at)}`);
  await run('setHolonomy', 0, 0);
  await waitFrames(page, 2);
  assert.equal((await scene()).componentLabel, 'cover: 2 components');
  await run('setColourBy', 'layer');
});
