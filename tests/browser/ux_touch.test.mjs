// Issue 13, defect 13: on a phone every tap lands, and typing into an ImGui number box brings
// up the soft keyboard. Touch is emulated (contexts with touch; taps are touch events, which
// the page sees as pointer events of type "touch").
// Taps: a finger does not hover, and ImGui read a second tap on a fold arrow soon after the
// first (within its 0.3 s double-click time) as a double-click on the title bar as well,
// which folded the window back. Each tap here follows the previous one as soon as the app has
// replayed it (state().inputPending), so the taps come well within that time: the bare shell's
// View window over an 80-face sphere, whose frames are cheap even on a software renderer.
// Keyboard: a tap on the "type N" box focuses a real HTML input with a numeric keyboard, and
// "3" + Enter typed there sets N = 3, on a phone and on a tablet.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, waitForReady, waitFrames } from './harness.mjs';

let env;

before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

async function openTouch(viewport, pagePath) {
  const context = await env.browser.newContext({ viewport, hasTouch: true });
  const page = await context.newPage();
  await page.goto(`${env.baseUrl}${pagePath}`);
  await waitForReady(page);
  const box = await page.locator('#canvas').boundingBox();
  return { context, page, tap: (x, y) => page.touchscreen.tap(box.x + x, box.y + y) };
}

const windowNamed = (page, name) => page.evaluate((n) => window.bcs.state().windows.find((w) => w.name === n), name);
// Until the app has replayed every press and release to ImGui (one per frame).
const replayed = (page) => page.waitForFunction(() => {
  window.bcs.call('requestFrames', { n: 1 });
  return !window.bcs.state().inputPending;
}, null, { polling: 'raf', timeout: 10_000 });

test('8 of 8 quick taps on a fold arrow toggle the window', async () => {
  const { context, page, tap } = await openTouch({ width: 360, height: 640 }, '?shell=1');
  try {
    await page.evaluate(() => window.bcs.setMesh('icosphere', 80));  // cheap frames
    await waitFrames(page, 3);
    let w = await windowNamed(page, 'View');
    assert.ok(w, 'the View window is shown');
    const toggles = [];
    for (let i = 0; i < 8; ++i) {
      await tap(w.x + 10, w.y + 9);  // the arrow, at the left of the title bar
      await replayed(page);          // ImGui folds it in the frame after the release: the last one replayed
      const now = await windowNamed(page, 'View');
      toggles.push(now.collapsed !== w.collapsed);
      w = now;
    }
    assert.deepEqual(toggles, Array(8).fill(true), 'every tap folded or unfolded the View window');
  } finally {
    await context.close();
  }
});

for (const [what, viewport] of [['phone', { width: 360, height: 640 }], ['tablet', { width: 1024, height: 768 }]]) {
  test(`${what}: a tap on a number box focuses a numeric HTML input; "3" + Enter there sets N`, async () => {
    const { context, page, tap } = await openTouch(viewport, '?explore=1');
    try {
      await page.evaluate(() => window.bcs.sceneReady);
      await waitFrames(page, 3);
      const scene = await windowNamed(page, 'Scene');
      if (scene.collapsed) {
        await tap(scene.x + 10, scene.y + 9);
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
    } finally {
      await context.close();
    }
  });
}
