// Issue 12, recovery: running out of wasm memory, or an abort or trap inside the module, never
// leaves the page dead.
// - Out of memory: Chromium is started with its wasm memory capped (V8's --wasm-max-mem-pages),
//   as a phone whose memory.grow fails far below the app's 2 GB maximum. A cover the budget's
//   estimate lets through (?memory=1024) then fails to grow the heap: malloc fails, the core's
//   operator new throws std::bad_alloc, and the edit is refused in one line while the scene shown
//   stays, drawn as before, and takes the next edit.
// - A lost module: the documented diagnostic `injectFault` aborts (std::abort) or traps
//   (`unreachable`) inside the module, in a bridge call or in the animation callback. The page
//   restarts the module and reopens the autosaved scene (the same scene JSON and camera, the
//   picture a reload shows) or, in lesson mode, the step with the progress kept.
// Every wait is on a state the page reports (bcs.whenRunning, the saved scene), never a sleep.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, waitForReady, bridgeAsync, differingFraction } from './harness.mjs';
import { decodePng } from './png.mjs';

const MB = 1 << 20;
const CAP_MB = 96;  // the device's limit: V8 grows no wasm memory beyond it
const ABORT_LINE = /^Aborted\(\)/;  // the Emscripten runtime's own console line

let env;
before(async () => { env = await launch({ args: [`--js-flags=--wasm-max-mem-pages=${CAP_MB * 16}`] }); });
after(async () => { await env?.close(); });

async function openExplorer(pagePath) {
  const tab = await openPage(env, { pagePath, viewport: { width: 900, height: 600 } });
  await waitForReady(tab.page);
  await tab.page.evaluate(() => window.bcs.sceneReady);
  await tab.page.evaluate(() => window.bcs.setPanelsVisible(false));
  return tab;
}
// The 3D view's own pixels (no page element over it), read inside a frame.
async function picture(page) {
  const url = await page.evaluate(() => window.bcs.screenshot());
  return decodePng(Buffer.from(url.slice(url.indexOf(',') + 1), 'base64'));
}
const sceneJson = (page) => page.evaluate(() => JSON.parse(window.bcs.sceneJson(false)));
const message = (page) => page.locator('#message-text').textContent();
// Polls a frame at a time until the autosaved scene satisfies pred.
async function untilSaved(page, pred) {
  for (let i = 0; i < 300; ++i) {
    const s = await page.evaluate(() => JSON.parse(localStorage.getItem('bcs-scene-v1') ?? 'null'));
    if (s && pred(JSON.parse(s.scene))) return JSON.parse(s.scene);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r())));
  }
  throw new Error('the scene was not saved');
}
// Reloads the page; checks it opens the saved scene `saved`; returns the share of the 3D
// view's pixels that differ between before and after the reload.
async function reloadChanges(page, saved) {
  await page.evaluate(() => window.bcs.setPanelsVisible(false));
  const before = await picture(page);
  await page.reload();
  await waitForReady(page);
  await page.evaluate(() => window.bcs.sceneReady);
  assert.deepEqual(await sceneJson(page), saved, 'a reload opens the saved scene');
  await page.evaluate(() => window.bcs.setPanelsVisible(false));
  return differingFraction(before, await picture(page));
}
// Injects a fault; returns what the call threw (a fault in the next frame throws nothing).
const injectFault = (page, kind, when = 'now') => page.evaluate(([k, w]) => {
  try { window.bcs.call('injectFault', { kind: k, when: w }); return null; } catch (e) { return e.message; }
}, [kind, when]);
// Waits, a frame at a time, until the page reports `restarts` restarts done (a fault asked
// for the next frame comes a frame or two later), then for the module to run.
const untilRestarted = (page, restarts = 1) => page.evaluate(async (n) => {
  for (let i = 0; i < 600 && !window.bcs.moduleState().restarting && window.bcs.moduleState().restarts < n; ++i)
    await new Promise((r) => requestAnimationFrame(() => r()));
  await window.bcs.whenRunning();
  return window.bcs.moduleState();
}, restarts);

test(`out of wasm memory (grown to the device's ${CAP_MB} MB) below the budget's estimate: one line, the scene kept and drawn`, async () => {
  const tab = await openExplorer('?explore=1&memory=1024');
  const { page, problems } = tab;
  try {
    assert.equal((await bridgeAsync(page, 'setScenePrimitiveStaged', 'torus', 10000)).error, undefined);
    const before = await sceneJson(page);
    const shown = await picture(page);
    const { F } = (await page.evaluate(() => window.bcs.sceneState())).coverBase ?? { F: 10000 };
    // 1.6 M cover triangles: about 300 MB by the estimate (within 1024 MB); built, about 140 MB
    // (the 1.2 M triangles of N = 120 took a 103 MB heap): more than the cap.
    const N = 160;
    const r = await bridgeAsync(page, 'setNStaged', N);
    assert.match(r.error ?? '', /^out of memory: this device gave the app no more memory, so the scene shown is kept; try a smaller N/, `N = ${N} on ${F} faces: ${r.error}`);
    assert.equal(await message(page), r.error, 'the line is on the page');
    const memory = await page.evaluate(() => window.bcs.state().memory);
    assert.ok(memory.heapBytes <= CAP_MB * MB, `the heap reached ${memory.heapBytes} bytes, no more than the cap`);
    assert.ok(memory.heapBytes > (CAP_MB / 2) * MB, `it did grow to near the cap (${memory.heapBytes} bytes): the edit really ran out`);
    assert.deepEqual(await sceneJson(page), before, 'the scene is kept');
    assert.deepEqual(await page.evaluate(() => window.bcs.moduleState()), { restarting: false, restarts: 0, lastLoss: null }, 'no restart was needed');
    const after = await picture(page);
    const changed = differingFraction(shown, after);
    assert.ok(changed < 0.01, `the same picture (${(100 * changed).toFixed(2)} % of pixels differ)`);
    // The scene goes on working within the memory there is.
    const next = await bridgeAsync(page, 'setNStaged', 3);
    assert.equal(next.error, undefined);
    assert.equal(next.value.N, 3);
    assert.equal(next.value.cover.checks.coveringMap, true);
    console.log(`recovery: N = ${N} on a 10k-face torus ran out at a ${(memory.heapBytes / MB).toFixed(0)} MB heap, in use after ${(memory.usedBytes / MB).toFixed(1)} MB`);
    assert.deepEqual(problems, []);
  } finally {
    await tab.close();
  }
});

test('an abort, then a trap in the animation callback: the module restarts with the autosaved scene and camera', async () => {
  const tab = await openExplorer('?explore=1');
  const { page, problems } = tab;
  try {
    await page.evaluate(async () => {
      await window.bcs.setNStaged(3);
      window.bcs.setCamera({ yaw: 40, pitch: 15, distance: 7 });
      await window.bcs.waitFrames(2);
    });
    const saved = await untilSaved(page, (s) => s.N === 3 && Math.abs(s.view.camera.distance - 7) < 1e-3);
    assert.deepEqual(saved, await sceneJson(page));

    const thrown = await injectFault(page, 'abort');
    assert.match(thrown ?? '', /^The 3D view crashed \(an abort inside the app\): restarting it with your last saved scene/);
    let m = await untilRestarted(page);
    assert.deepEqual(m, { restarting: false, restarts: 1, lastLoss: 'an abort inside the app' });
    assert.deepEqual(await sceneJson(page), saved, 'the autosaved scene, its camera included');
    const cam = (await page.evaluate(() => window.bcs.state())).camera;
    assert.ok(Math.abs(cam.yaw - 40) < 1e-3 && Math.abs(cam.pitch - 15) < 1e-3 && Math.abs(cam.distance - 7) < 1e-3, JSON.stringify(cam));
    assert.equal(await message(page),
      'The 3D view crashed (an abort inside the app) and was restarted with your last saved scene: if it happens again, try a smaller N or surface, or reload the page.');
    assert.equal(await page.locator('canvas').count(), 1, 'one canvas');
    assert.equal(await page.locator('.bcs-text-entry').count(), 1, 'one soft-keyboard field');
    // What a reload shows of the autosaved scene is what the restarted module shows. (Where
    // the picture sits in the view is view state, not the scene's: a reload places it anew.)
    const changed = await reloadChanges(page, saved);
    assert.ok(changed < 0.01, `the picture of a reload (${(100 * changed).toFixed(2)} % of pixels differ)`);

    // A module takes edits, is saved as before, and survives a trap in its animation frame.
    assert.equal((await bridgeAsync(page, 'setNStaged', 4)).value.N, 4);
    const saved4 = await untilSaved(page, (s) => s.N === 4);
    assert.equal(await injectFault(page, 'trap', 'frame'), null, 'the fault comes in the next frame');
    m = await untilRestarted(page);
    assert.deepEqual(m, { restarting: false, restarts: 1, lastLoss: 'a fault inside the app: unreachable' });
    assert.deepEqual(await sceneJson(page), saved4);
    assert.equal((await bridgeAsync(page, 'setNStaged', 2)).value.N, 2);
    assert.deepEqual(problems.filter((p) => !ABORT_LINE.test(p.replace(/^console error: /, ''))), []);
  } finally {
    await tab.close();
  }
});

test('lost again while reopening the saved scene: the module starts on its default scene, which is saved instead, so no crash loop', async () => {
  const tab = await openExplorer('?explore=1');
  const { page, problems } = tab;
  try {
    const initial = await sceneJson(page);
    assert.equal((await bridgeAsync(page, 'setNStaged', 3)).value.N, 3);
    await untilSaved(page, (s) => s.N === 3);
    // The saved scene kills the module as it is reopened: a restart hook after the page's own
    // one (which reopened it) traps inside the module, before the restart is done.
    await page.evaluate(() => {
      window.unhookTrap = window.bcs.onRestart(() => window.bcs.call('injectFault', { kind: 'trap', when: 'now' }));
    });
    assert.match(await injectFault(page, 'trap') ?? '', /^The 3D view crashed \(a fault inside the app: unreachable\): restarting it/);
    const m = await untilRestarted(page);
    await page.evaluate(() => window.unhookTrap());
    assert.deepEqual(m, { restarting: false, restarts: 1, lastLoss: 'a fault inside the app: unreachable' },
      'one restart done: the one the second loss overtook never finished');
    assert.equal(await message(page),
      'The 3D view crashed (a fault inside the app: unreachable) again while reopening your saved scene, so it was restarted on its default scene: open a smaller scene, or reload the page.');
    assert.deepEqual(await sceneJson(page), initial, 'the default scene, not the saved one');
    // The default scene replaces the saved one, so a reload does not reopen what killed it.
    await untilSaved(page, (s) => s.N === initial.N && JSON.stringify(s) === JSON.stringify(initial));
    assert.equal(await page.locator('canvas').count(), 1, 'one canvas');
    assert.equal(await page.locator('.bcs-text-entry').count(), 1, 'one soft-keyboard field');
    // It is drawn (not left hidden, as a module is before its page shows a scene), as a reload
    // that opens the newly saved scene draws it.
    const changed = await reloadChanges(page, initial);
    assert.ok(changed < 0.01, `the picture of a reload (${(100 * changed).toFixed(2)} % of pixels differ)`);
    assert.equal((await bridgeAsync(page, 'setNStaged', 4)).value.N, 4, 'the module takes edits');
    assert.deepEqual(problems.filter((p) => !/^restart hook: /.test(p.replace(/^console error: /, ''))), []);
  } finally {
    await tab.close();
  }
});

test('a trap in lesson mode: the module restarts on the step shown, with the lesson progress kept', async () => {
  const tab = await openPage(env, { pagePath: '#lesson=layers&step=1', viewport: { width: 900, height: 600 } });
  const { page, problems } = tab;
  try {
    await waitForReady(page);
    await page.evaluate(() => window.bcs.lessonsReady);
    assert.equal((await page.evaluate(() => window.bcs.answerTask('sheets', '3'))).correct, true);
    // The lesson's state but its clock (the summary's seconds go on counting).
    const lessonState = () => page.evaluate(() => {
      const { lesson, step, tasks, completedSteps, completed } = window.bcs.lessonState();
      return { lesson, step, tasks, completedSteps, completed };
    });
    const lesson = await lessonState();
    const scene = await sceneJson(page);
    assert.equal(await injectFault(page, 'trap', 'frame'), null);
    assert.equal((await untilRestarted(page)).restarts, 1);
    await page.evaluate(() => window.bcs.lessonSettled());
    assert.deepEqual(await lessonState(), lesson, 'the same step, the task still answered');
    assert.deepEqual(await sceneJson(page), scene, 'the step\'s scene');
    assert.equal((await page.evaluate(() => window.bcs.state())).panelsVisible, false, 'the lesson layout');
    assert.match(await message(page), /was restarted with your last saved scene/);
    assert.deepEqual(problems, []);
  } finally {
    await tab.close();
  }
});
