// Issue 12, WebGL context loss: the context is taken away and given back with
// WEBGL_lose_context on a lesson page showing LIC. While it is lost the page says so (a note,
// no dead page); once restored the app has made its GPU resources again: the scene, camera,
// LIC settings and lesson progress are as before, picking works, and the picture drawn is the
// one before the loss (within a small tolerance).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, waitForReady, canvasPixels, differingFraction, countPixels, colourDistance, saveArtifact } from './harness.mjs';

let env, context, page;

// What the loss must not change.
const facts = () => page.evaluate(() => {
  const b = window.bcs, st = b.state();
  const ls = b.lessonState();
  const { phase, ...lic } = st.lic;
  return {
    scene: b.sceneJson(false), camera: st.camera, lic, picked: st.picked, mode: st.mode, panelsVisible: st.panelsVisible,
    lesson: { lesson: ls.lesson, step: ls.step, tasks: ls.tasks, completedSteps: ls.completedSteps },
  };
});

// Polls (from Node, a frame at a time) until pred(state().gl) holds.
async function untilGl(pred, what) {
  for (let i = 0; i < 400; ++i) {
    const gl = await page.evaluate(() => window.bcs.state().gl);
    if (pred(gl)) return gl;
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r())));
  }
  throw new Error(`the context was not ${what} after 400 animation frames`);
}

before(async () => {
  env = await launch();
  context = await env.browser.newContext({ viewport: { width: 1000, height: 700 } });
  page = await context.newPage();
  page.on('pageerror', (e) => console.error(`page error: ${e.message}`));
  await page.goto(`${env.baseUrl}#lesson=layers&step=1`);
  await waitForReady(page);
  await page.evaluate(() => window.bcs.lessonsReady);
});

after(async () => {
  await context?.close();
  await env?.close();
});

test('a lost WebGL context is restored with the scene, camera, LIC and lesson progress intact, and the same picture', async () => {
  assert.equal((await page.evaluate(() => window.bcs.answerTask('sheets', '3'))).correct, true);
  await page.evaluate(async () => {
    window.bcs.setCamera({ yaw: 30, pitch: 20 });
    window.bcs.setLic({ on: true, animate: false, phase: 0.25 });
    await window.bcs.waitFrames(4);
  });
  const before = await facts();
  // A canvas point on a surface, to pick there again once restored.
  const probe = await page.evaluate(() => {
    for (let f = 0; f < 400; f += 7) {
      const p = window.bcs.project(window.bcs.faceWorld(f, 0));
      const hit = window.bcs.hitTest(p.x, p.y);
      if (hit) return { x: p.x, y: p.y, hit };
    }
    return null;
  });
  assert.ok(probe, 'some base face is under its projected centre');
  assert.equal(before.lic.on, true);
  assert.ok(before.lic.shownFields > 0, 'LIC shows the scene\'s fields');
  const shot = await canvasPixels(page);
  const background = await page.evaluate(() => window.bcs.state().background.map((c) => Math.round(255 * c)));
  const drawn = (img) => countPixels(img, { x: 0, y: 0, w: img.width, h: img.height }, (p) => colourDistance(p, background) > 30);
  assert.ok(drawn(shot) > 20000, `surfaces drawn before the loss: ${drawn(shot)} pixels`);

  await page.evaluate(() => {
    window.__loseContext = document.getElementById('canvas').getContext('webgl2').getExtension('WEBGL_lose_context');
    window.__loseContext.loseContext();
  });
  await untilGl((gl) => gl.lost, 'lost');
  assert.match(await page.locator('#message-text').textContent(), /lost its graphics context.*comes back by itself/);
  assert.equal(await page.locator('#message-live').textContent(), await page.locator('#message-text').textContent());
  // The app still answers while the context is away.
  assert.equal((await page.evaluate(() => window.bcs.lessonState())).lesson, 'layers');

  await page.evaluate(() => window.__loseContext.restoreContext());
  const gl = await untilGl((g) => !g.lost && g.restores === 1, 'restored');
  assert.equal(gl.restores, 1);
  await page.evaluate(() => window.bcs.waitFrames(4));
  assert.equal(await page.locator('#message').isHidden(), true, 'the note goes once the view is back');
  const after = await facts();
  assert.deepEqual(after, before, 'scene, camera, LIC settings, pick and lesson progress are kept');
  const shot2 = await canvasPixels(page);
  saveArtifact('context_restored.png', await page.locator('#canvas').screenshot());
  assert.ok(drawn(shot2) > 0.98 * drawn(shot), `drawn again: ${drawn(shot2)} pixels, ${drawn(shot)} before`);
  const changed = differingFraction(shot, shot2, 24);
  console.log(`context_loss: ${drawn(shot)} surface pixels before, ${drawn(shot2)} after; ${(100 * changed).toFixed(3)} % of pixels differ by more than 24`);
  assert.ok(changed < 0.005, `the picture is the one before: ${(100 * changed).toFixed(3)} % of the pixels differ`);
  // Picking (its own render target) works on the new context.
  const hit = await page.evaluate(({ x, y }) => window.bcs.hitTest(x, y), probe);
  assert.deepEqual(hit, probe.hit, 'a pick at the same point hits the same face');
});
