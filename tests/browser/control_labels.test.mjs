// Issue 13, defect 4: every control in the Scene window says what it is. The app lists every
// ImGui widget it drew with the label it shows (bcs.uiControls()); none in the Scene window
// may show an empty label (there was a bare number box, "0", beside the N slider).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openScenePage, waitFrames } from './harness.mjs';

let env, tab, page;

before(async () => {
  env = await launch();
  tab = await openScenePage(env, { width: 1280, height: 900 });
  page = tab.page;
});

after(async () => {
  await tab?.close();
  await env?.close();
});

test('no control in the Scene window shows an empty label', async () => {
  await waitFrames(page, 2);
  const controls = await page.evaluate(() => window.bcs.uiControls());
  const scene = controls.filter((c) => c.window === 'Scene');
  assert.ok(scene.length >= 10, `the Scene window's controls are listed (${scene.length})`);
  assert.ok(scene.some((c) => c.label === 'N'), 'the N slider is among them');
  const bare = scene.filter((c) => c.label.trim() === '');
  assert.deepEqual(bare, [], 'controls with no label shown');
});
