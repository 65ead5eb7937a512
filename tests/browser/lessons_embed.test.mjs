// Embedding (issue 11): public/embed_example.html served from one local port embeds the
// lesson page from ANOTHER port (cross-origin) with ?embed=1&origin=HOST. The host receives
// bcs:ready, bcs:step-shown, bcs:step-completed and bcs:lesson-completed; its bcs:goto and
// bcs:set-scene commands act; a malformed command is answered with bcs:error; with the origin
// parameter naming another host, the page neither sends to nor obeys this one. The compact
// layout fills the frame and follows its size.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { launch, root } from './harness.mjs';
import { startServer } from '../../scripts/static_server.mjs';

let env, hostServer, hostUrl, context, page;

const events = () => page.evaluate(() => window.hostEvents);
// Resolves with the first event of `type` for which pred(event) holds, waiting for each new
// event the host page logs (no timers).
async function waitEvent(type, pred = () => true) {
  for (;;) {
    const ev = await events();
    const hit = ev.find((e) => e.type === type && pred(e));
    if (hit) return hit;
    await page.waitForFunction((n) => window.hostEvents.length > n, ev.length, { timeout: 120_000 });
  }
}
const frame = () => page.frames().find((f) => f.url().includes('embed=1'));

before(async () => {
  env = await launch();
  hostServer = await startServer(path.join(root, 'public'), 0);
  hostUrl = `http://127.0.0.1:${hostServer.address().port}/`;
  assert.notEqual(new URL(hostUrl).origin, new URL(env.baseUrl).origin, 'two origins');
  context = await env.browser.newContext({ viewport: { width: 1100, height: 900 } });
  page = await context.newPage();
  await page.goto(`${hostUrl}embed_example.html?app=${encodeURIComponent(`${env.baseUrl}index.html`)}`);
  await page.waitForFunction(() => Array.isArray(window.hostEvents));
});

after(async () => {
  await context?.close();
  await new Promise((r) => hostServer?.close(r));
  await env?.close();
});

test('the embedded lesson says it is ready and which step it shows', async () => {
  await waitEvent('bcs:ready');
  await waitEvent('bcs:step-shown', (e) => e.lesson === 'layers' && e.step === 0);
  const ready = (await events()).find((e) => e.type === 'bcs:ready');
  assert.ok(ready.lessons.includes('layers') && ready.lessons.length === 9);
  const f = frame();
  assert.ok(f, 'the lesson frame');
  assert.equal(await f.evaluate(() => document.body.classList.contains('embed')), true);
  assert.equal(await f.evaluate(() => getComputedStyle(document.querySelector('.side-head')).display), 'none', 'compact: no page header');
});

test('bcs:goto and bcs:set-scene from the host act; bad commands get bcs:error', async () => {
  await page.locator('#goto-lesson').fill('lifting');
  await page.locator('#goto-step').fill('1');
  await page.locator('#send-goto').click();
  await waitEvent('bcs:step-shown', (e) => e.lesson === 'lifting' && e.step === 1);
  assert.deepEqual(await frame().evaluate(() => [window.bcs.lessonState().lesson, window.bcs.lessonState().step]), ['lifting', 1]);
  await page.locator('#send-scene').click();
  await frame().waitForFunction(() => window.bcs.state().scene.mesh.name === 'icosphere' && window.bcs.state().scene.singularities.length === 4);
  await page.evaluate(() => window.sendToLesson({ type: 'bcs:goto', lesson: 'nope', step: 0 }));
  await waitEvent('bcs:error', (e) => e.command === 'bcs:goto' && /no lesson 'nope'/.test(e.message));
  await page.evaluate(() => window.sendToLesson({ type: 'bcs:set-scene', scene: { surface: 'torus', wormholes: 3 } }));
  await waitEvent('bcs:error', (e) => e.command === 'bcs:set-scene' && /unknown scene key 'wormholes'/.test(e.message));
  await page.evaluate(() => window.sendToLesson({ type: 'bcs:goto', lesson: 'layers', step: 1.5 }));
  await waitEvent('bcs:error', (e) => /whole number/.test(e.message));
  await page.evaluate(() => window.sendToLesson({ type: 'bcs:launch-rockets' }));
  await waitEvent('bcs:error', (e) => /unknown command/.test(e.message));
  assert.equal(await frame().evaluate(() => window.bcs.lessonState().lesson), 'lifting', 'refused commands change nothing');
});

test('completing steps and a lesson in the frame reaches the host as events', async () => {
  await page.evaluate(() => window.sendToLesson({ type: 'bcs:goto', lesson: 'sphere-covers', step: 0 }));
  await waitEvent('bcs:step-shown', (e) => e.lesson === 'sphere-covers' && e.step === 0);
  const f = frame();
  const steps = await f.evaluate(() => window.bcs.lessons().find((l) => l.id === 'sphere-covers').steps);
  for (let i = 0; i < steps; ++i) {
    await f.evaluate(async () => {
      const b = window.bcs;
      await b.lessonSettled();
      const ls = b.lessonState();
      for (const t of ls.tasks.filter((x) => x.step === ls.step && !x.done)) {
        if (t.kind === 'do') await b.runSolution(t.id);
        else b.revealAnswer(t.id);
      }
      await b.nextStep();
    });
  }
  await waitEvent('bcs:step-completed', (e) => e.lesson === 'sphere-covers' && e.step === 0 && e.correct === false);
  await waitEvent('bcs:lesson-completed', (e) => e.lesson === 'sphere-covers');
  const done = (await events()).find((e) => e.type === 'bcs:lesson-completed');
  assert.deepEqual(done, { type: 'bcs:lesson-completed', lesson: 'sphere-covers', score: 0, total: 5 });
  const completed = (await events()).filter((e) => e.type === 'bcs:step-completed' && e.lesson === 'sphere-covers');
  assert.deepEqual(completed.map((e) => e.step), [0, 1, 2, 3, 4]);
});

test('the frame follows the host page\'s size', async () => {
  await page.setViewportSize({ width: 600, height: 900 });
  const f = frame();
  await f.waitForFunction(() => window.bcs.state().canvas.cssWidth <= 600);
  const s = await f.evaluate(() => ({ w: document.documentElement.scrollWidth, vw: innerWidth, canvas: window.bcs.state().canvas.cssWidth }));
  assert.ok(s.w <= s.vw, `no horizontal scrolling in the frame (${s.w} > ${s.vw})`);
  assert.ok(s.canvas > 200, 'the 3D view still fills the frame\'s width');
});

test('with ?origin= naming another host, this host gets no events and cannot command', async () => {
  const other = await context.newPage();
  try {
    const app = `${env.baseUrl}index.html?embed=1&origin=${encodeURIComponent('http://127.0.0.1:9')}#lesson=layers&step=1`;
    await other.goto(`${hostUrl}embed_example.html`);
    await other.evaluate((src) => {
      window.hostEvents = [];
      const f = document.getElementById('lesson-frame');
      f.src = src;
      window.addEventListener('message', (e) => window.hostEvents.push(e.data));
    }, app);
    const f = await (async () => {
      for (;;) {
        const x = other.frames().find((fr) => fr.url().includes('origin=http'));
        if (x) return x;
        await other.waitForEvent('frameattached');
      }
    })();
    await f.waitForFunction(() => window.bcs?.lessonsReady !== undefined);
    await f.evaluate(() => window.bcs.lessonsReady);
    await other.evaluate((origin) => document.getElementById('lesson-frame').contentWindow.postMessage({ type: 'bcs:goto', lesson: 'lifting', step: 0 }, origin), new URL(env.baseUrl).origin);
    await f.evaluate(() => window.bcs.waitFrames(3));
    assert.equal(await f.evaluate(() => window.bcs.lessonState().lesson), 'layers', 'the command from the wrong host was ignored');
    assert.deepEqual((await other.evaluate(() => window.hostEvents)).filter((e) => e?.type?.startsWith('bcs:')), [], 'no event went to it');
  } finally {
    await other.close();
  }
});
