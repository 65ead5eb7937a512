// Issue 13, defect 13: on a phone every tap lands, and typing into an ImGui number box brings
// up the soft keyboard. Touch is emulated (a 360 x 640 context with touch; taps are touch
// events, which the page sees as pointer events of type "touch"). Eight quick taps on the
// Scene window's fold arrow toggle it eight times (ImGui read a quick second tap there as a
// double-click on the title bar too, which undid it); a tap on the "type N" box focuses a
// real HTML input with a numeric keyboard, and "3" + Enter typed there sets N = 3.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, waitForReady, waitFrames } from './harness.mjs';

let env, context, page, box;

before(async () => {
  env = await launch();
  context = await env.browser.newContext({ viewport: { width: 360, height: 640 }, hasTouch: true });
  page = await context.newPage();
  await page.goto(`${env.baseUrl}?explore=1`);
  await waitForReady(page);
  await page.evaluate(() => window.bcs.sceneReady);
  box = await page.locator('#canvas').boundingBox();
});

after(async () => {
  await context?.close();
  await env?.close();
});

const sceneWindow = () => page.evaluate(() => window.bcs.state().windows.find((w) => w.name === 'Scene'));
const tap = (x, y) => page.touchscreen.tap(box.x + x, box.y + y);

test('8 of 8 quick taps on a fold arrow toggle the window', async () => {
  await waitFrames(page, 3);
  let folded = (await sceneWindow()).collapsed;
  const toggles = [];
  for (let i = 0; i < 8; ++i) {
    const w = await sceneWindow();
    await tap(w.x + 10, w.y + 9);  // the arrow, at the left of the title bar
    await waitFrames(page, 6);     // the tap's hover, press, release and the fold are drawn
    const now = (await sceneWindow()).collapsed;
    toggles.push(now !== folded);
    folded = now;
  }
  assert.deepEqual(toggles, Array(8).fill(true), 'every tap folded or unfolded the Scene window');
});

test('a tap on a number box focuses a numeric HTML input; "3" + Enter there sets N', async () => {
  if ((await sceneWindow()).collapsed) {
    const w = await sceneWindow();
    await tap(w.x + 10, w.y + 9);
    await page.waitForFunction(() => !window.bcs.state().windows.find((w) => w.name === 'Scene').collapsed);
  }
  await waitFrames(page, 3);
  const field = (await page.evaluate(() => window.bcs.uiControls())).find((c) => c.window === 'Scene' && c.label === 'type N');
  assert.ok(field, 'the Scene window shows the "type N" box');
  await tap(field.x + field.w / 2, field.y + field.h / 2);
  await page.waitForFunction(() => document.activeElement?.tagName === 'INPUT', null, { timeout: 10_000 });
  const mode = await page.evaluate(() => document.activeElement.inputMode);
  assert.match(mode, /^(decimal|numeric)$/, `the focused input asks for a number keyboard (inputmode ${mode})`);
  await page.keyboard.type('3');
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => {
    window.bcs.call('requestFrames', { n: 1 });
    const s = window.bcs.sceneState();
    return s.N === 3 && !s.job;
  }, null, { timeout: 30_000, polling: 100 });
  assert.equal((await page.evaluate(() => window.bcs.sceneState())).N, 3, 'N read back');
  assert.notEqual(await page.evaluate(() => document.activeElement?.className), 'bcs-text-entry', 'Enter ended the edit');
});
