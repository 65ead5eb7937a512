// Issue 13, defect 12: no keyboard trap. Tab and Shift+Tab move focus into and out of the
// canvas at any time, and the app's keys (arrows orbit) work whenever the canvas has focus,
// however it got it.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openScenePage, state, waitFrames } from './harness.mjs';

let env, tab, page;

before(async () => {
  env = await launch();
  tab = await openScenePage(env);
  page = tab.page;
});

after(async () => {
  await tab?.close();
  await env?.close();
});

const focused = () => page.evaluate(() => document.activeElement?.id || document.activeElement?.tagName);
const yaw = async () => (await state(page)).camera.yaw;

async function arrowOrbits(what) {
  const y0 = await yaw();
  await page.keyboard.press('ArrowLeft');
  await waitFrames(page, 2);
  assert.notEqual(await yaw(), y0, `ArrowLeft orbits the camera (${what})`);
}

test('Tab out, Shift+Tab back: arrows still orbit, and Tab still leaves the canvas', async () => {
  await page.locator('#canvas').focus();
  assert.equal(await focused(), 'canvas');
  await arrowOrbits('focused canvas');
  for (let round = 0; round < 3; ++round) {
    await page.keyboard.press('Tab');
    await waitFrames(page, 2);
    assert.notEqual(await focused(), 'canvas', `Tab moves focus out of the canvas (round ${round})`);
    await page.keyboard.press('Shift+Tab');
    await waitFrames(page, 2);
    assert.equal(await focused(), 'canvas', `Shift+Tab brings focus back (round ${round})`);
    await arrowOrbits(`after Shift+Tab, round ${round}`);
  }
  await page.keyboard.press('Shift+Tab');
  await waitFrames(page, 2);
  assert.notEqual(await focused(), 'canvas', 'Shift+Tab leaves the canvas backwards too');
  await page.keyboard.press('Tab');
  await waitFrames(page, 2);
  assert.equal(await focused(), 'canvas', 'Tab comes back');
  await arrowOrbits('after Tab back');
});
