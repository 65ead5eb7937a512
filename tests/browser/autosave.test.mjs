// Issue 12, autosave: the explorer's scene is saved as it changes and opened again after a
// reload (a crash or a closed tab alike: nothing is saved on the way out); a link that names a
// scene wins over the saved one; "Reset saved work" forgets the saved scene and the lesson
// progress; where localStorage.setItem throws (Safari's private mode) or storage is blocked
// the page works on with the scene kept for the visit and a one-line notice.
// (Lesson progress surviving a reload: lessons.test.mjs.)
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, waitForReady } from './harness.mjs';

let env;

before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

async function open(context, pagePath = '?explore=1') {
  const page = context.pages()[0] ?? await context.newPage();
  await page.goto(env.baseUrl + pagePath);
  await waitForReady(page);
  await page.evaluate(() => window.bcs.sceneReady);
  return page;
}
const saved = (page) => page.evaluate(() => JSON.parse(localStorage.getItem('bcs-scene-v1') ?? 'null'));
// Polls, a frame at a time, until the saved scene satisfies pred.
async function untilSaved(page, pred) {
  for (let i = 0; i < 300; ++i) {
    const s = await saved(page);
    if (s && pred(JSON.parse(s.scene))) return JSON.parse(s.scene);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r())));
  }
  throw new Error('the scene was not saved');
}

test('the explorer\'s scene and view are saved as they change and come back after a reload; a scene link wins', async () => {
  const context = await env.browser.newContext({ viewport: { width: 900, height: 600 } });
  const errors = [];
  try {
    let page = await open(context);
    page.on('pageerror', (e) => errors.push(e.message));
    assert.equal(await saved(page), null, 'nothing saved before the first change');
    await page.evaluate(async () => {
      await window.bcs.setNStaged(3);
      window.bcs.setCamera({ yaw: 40, pitch: 15, distance: 7 });
      await window.bcs.waitFrames(2);
    });
    const scene = await untilSaved(page, (s) => s.N === 3 && Math.abs(s.view.camera.distance - 7) < 1e-3);
    const json = await page.evaluate(() => window.bcs.sceneJson(false));
    assert.deepEqual(scene, JSON.parse(json));
    page = await open(context);
    assert.deepEqual(JSON.parse(await page.evaluate(() => window.bcs.sceneJson(false))), JSON.parse(json), 'the same scene and camera after the reload');
    const cam = (await page.evaluate(() => window.bcs.state())).camera;
    assert.ok(Math.abs(cam.yaw - 40) < 1e-3 && Math.abs(cam.distance - 7) < 1e-3, JSON.stringify(cam));
    // A link that names a scene opens that one (and is saved from then on).
    const link = await page.evaluate(() => { window.bcs.setN(2); return window.bcs.sceneUrl(); });
    await page.evaluate(() => window.bcs.setN(4));
    await untilSaved(page, (s) => s.N === 4);
    page = await open(context, link.slice(link.indexOf('?')));
    assert.equal((await page.evaluate(() => window.bcs.sceneState())).N, 2, 'the link\'s scene, not the saved one');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('"Reset saved work" forgets the saved scene and the lesson progress', async () => {
  const context = await env.browser.newContext({ viewport: { width: 900, height: 600 } });
  try {
    let page = await open(context, '#lesson=layers&step=1');
    await page.evaluate(() => window.bcs.lessonsReady);
    assert.equal((await page.evaluate(() => window.bcs.answerTask('sheets', '3'))).correct, true);
    assert.ok(await page.evaluate(() => localStorage.getItem('bcs-lessons-v1')), 'progress saved');
    page = await open(context);
    await page.evaluate(() => window.bcs.setN(3));
    await untilSaved(page, (s) => s.N === 3);
    await Promise.all([page.waitForEvent('load'), page.locator('#reset-saved').click()]);
    await waitForReady(page);
    await page.evaluate(() => window.bcs.sceneReady);
    assert.equal(await page.evaluate(() => localStorage.getItem('bcs-scene-v1')), null);
    assert.equal(await page.evaluate(() => localStorage.getItem('bcs-lessons-v1')), null);
    assert.equal((await page.evaluate(() => window.bcs.sceneState())).N, 2, 'the default scene');
    assert.match(page.url(), /\?explore=1$/);
  } finally {
    await context.close();
  }
});

for (const [name, init, notice] of [
  ['setItem throws', () => { Storage.prototype.setItem = () => { throw new DOMException('The quota has been exceeded.', 'QuotaExceededError'); }; }, /kept for this visit only: the browser’s storage is full/],
  ['storage is blocked', () => Object.defineProperty(window, 'localStorage', { get() { throw new DOMException('blocked', 'SecurityError'); } }), /kept for this visit only: this browser does not let the page store it/],
]) {
  test(`when ${name} the explorer works on and says the scene is kept for this visit`, async () => {
    const context = await env.browser.newContext({ viewport: { width: 900, height: 600 } });
    await context.addInitScript(init);
    const errors = [];
    try {
      const page = await context.newPage();
      page.on('pageerror', (e) => errors.push(e.message));
      await open(context);
      await page.evaluate(async () => {
        await window.bcs.setNStaged(3);
        await window.bcs.waitFrames(2);
      });
      await page.locator('#storage-notice').waitFor({ state: 'visible' });
      const text = await page.locator('#storage-notice').textContent();
      assert.match(text, notice);
      assert.doesNotMatch(text, /\n/);
      assert.equal((await page.evaluate(() => window.bcs.sceneState())).N, 3, 'the edit took');
      assert.equal((await page.evaluate(() => window.bcs.setN(4))).N, 4, 'and the next one');
      assert.deepEqual(errors, []);
    } finally {
      await context.close();
    }
  });
}
