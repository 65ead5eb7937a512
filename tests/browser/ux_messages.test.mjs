// Issue 13, defects 5-7: messages and silent no-ops. A message lives until the next
// successful edit or until dismissed (5); a refusal that a repair fixes offers that repair as
// a button, without naming command-line flags, and the button opens the repaired mesh (6);
// holonomy - / + in smoothest mode continue as a designed field and say so (7).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openScenePage, waitFrames, bridgeAsync } from './harness.mjs';

let env, tab, page, initial;

// A cube without its top: 8 vertices, 5 quads, one boundary loop of 4 edges.
const OPEN_BOX = `v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1
f 1 4 3 2\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n`;

const run = (name, ...args) => bridgeAsync(page, name, ...args);
const openBox = () => page.evaluate(async (text) => {
  try { return { value: await window.bcs.loadMeshFile('open_box.obj', new TextEncoder().encode(text)) }; }
  catch (e) { return { error: e.message }; }
}, OPEN_BOX);
const message = page => page.locator('#message');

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
  await waitFrames(page, 2);
}

test('a message lives until the next successful edit, or until dismissed (defect 5)', async () => {
  await fresh();
  const refused = await openBox();
  assert.match(refused.error ?? '', /boundary loop/);
  assert.equal(await message(page).isVisible(), true, 'the refusal is shown');
  // A failed edit keeps a message up (its own).
  const bad = await run('setN', 0);
  assert.ok(bad.error, 'N = 0 is refused');
  assert.equal(await message(page).isVisible(), true);
  // The next edit that succeeds takes it down (the staged N slider's path, here N = 12).
  const ok = await run('setNStaged', 12);
  assert.equal(ok.error, undefined);
  assert.equal(ok.value.N, 12);
  assert.equal(await message(page).isVisible(), false, 'the old message went with the successful edit');
  // And a direct edit does too.
  await run('setN', 0);
  assert.equal(await message(page).isVisible(), true);
  await run('setN', 2);
  assert.equal(await message(page).isVisible(), false);
});

test('an open mesh is offered the repair as a button, which opens it repaired (defect 6)', async () => {
  await fresh();
  const refused = await openBox();
  assert.match(refused.error ?? '', /boundary loop/);
  const text = await page.locator('#message-text').textContent();
  assert.match(text, /1 boundary loop \(4 edges\): branched covers need a closed surface/);
  assert.doesNotMatch(text, /--/, `the page names no command-line flag: "${text}"`);
  const repair = page.locator('#message button.repair');
  assert.equal(await repair.count(), 1, 'the message offers one repair');
  assert.equal(await repair.textContent(), 'Fill 1 hole and open');
  await repair.click();
  // The repair runs as a staged load: wait for the scene the app reports.
  await page.waitForFunction(() => window.bcs.sceneState().mesh.name === 'open_box.obj' && !window.bcs.sceneState().job);
  const s = await page.evaluate(() => window.bcs.sceneState());
  assert.equal(s.cover.checks.closed, true);
  assert.equal(s.inputMesh.chi, 2, 'the filled box is a sphere');
  assert.equal(s.inputMesh.F, 14, '10 triangles and a fan of 4 round a new centre vertex');
  assert.match(await page.locator('#message-text').textContent(), /fill-holes: closed 1 boundary loop/, 'the page says what the repair did');
  assert.equal(await repair.count(), 0, 'the repaired mesh needs no further repair');
  // The scene remembers the repair: its file names it.
  assert.deepEqual(JSON.parse(await page.evaluate(() => window.bcs.sceneJson(false))).mesh.repairs, ['fill-holes']);
});

test('holonomy - / + in smoothest mode switch to the designed field and say so (defect 7)', async () => {
  await fresh();
  let s = (await run('smoothestStaged')).value;
  assert.equal(s.fieldMode, 'smoothest');
  const before = s.holonomy.slice();
  const target = (before[0] + 1) % s.N;
  const r = await run('setHolonomy', 0, target);
  assert.equal(r.error, undefined);
  assert.equal(r.value.fieldMode, 'prescribed', 'the field is now designed');
  assert.equal(r.value.holonomy[0], target, 'and has the holonomy asked for');
  assert.match(await page.locator('#message-text').textContent(), /switched to the designed field/);
  assert.equal(await message(page).isVisible(), true, 'the page says so');
  // The same through the Scene window's + button, from smoothest mode again.
  s = (await run('smoothestStaged')).value;
  assert.equal(await message(page).isVisible(), false, 'the note went with the next edit');
  await run('setPanelsVisible', true);
  await waitFrames(page, 3);
  const items = await page.evaluate(() => window.bcs.uiItems());
  const plus = items['loop 0 +'];
  assert.ok(plus, `the Scene window names loop 0's + button: ${Object.keys(items).join(', ')}`);
  const box = await page.locator('#canvas').boundingBox();
  await page.mouse.click(box.x + plus.x + plus.w / 2, box.y + plus.y + plus.h / 2);
  await page.waitForFunction(() => window.bcs.sceneState().fieldMode === 'prescribed');
  s = await page.evaluate(() => window.bcs.sceneState());
  assert.equal(s.holonomy[0], (before[0] + 1) % s.N);
  assert.match(await page.locator('#message-text').textContent(), /switched to the designed field/);
});
