// Issue 12, offline use: after a first visit the service worker (public/sw.js, written by
// scripts/build_web.mjs) holds the build's files in one cache named after the build; with the
// network cut (the browser offline and the server stopped) a reload still opens the lessons,
// another lesson and the explorer with a sample mesh. The cache is the current build's only.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { chromium } from 'playwright-core';
import { root, waitForReady } from './harness.mjs';
import { startServer } from '../../scripts/static_server.mjs';

let server, browser, context, page;
const version = fs.readFileSync(path.join(root, 'public/sw.js'), 'utf8').match(/const VERSION = '([0-9a-f]+)'/)[1];

before(async () => {
  server = await startServer(path.join(root, 'public'), 0);
  browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ['--headless', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-background-networking'] });
  context = await browser.newContext({ viewport: { width: 1000, height: 700 } });
  page = await context.newPage();
});

after(async () => {
  await context?.close();
  await browser?.close();
  server?.closeAllConnections();
  await new Promise((r) => server?.close(r));
});

test('after a first visit the lessons and the explorer work with the network cut', async () => {
  const base = `http://127.0.0.1:${server.address().port}/`;
  await page.goto(`${base}#lesson=layers&step=1`);
  await waitForReady(page);
  await page.evaluate(() => window.bcs.lessonsReady);
  // The worker installs (caching every file of the build) and takes over this page.
  const caches = await page.evaluate(async () => {
    await navigator.serviceWorker.ready;
    for (let i = 0; i < 600 && !navigator.serviceWorker.controller; ++i) await new Promise((r) => setTimeout(r, 50));
    return { controlled: Boolean(navigator.serviceWorker.controller), keys: await window.caches.keys() };
  });
  assert.equal(caches.controlled, true, 'the page is controlled by the worker');
  assert.deepEqual(caches.keys, [`bcs-${version}`], 'one cache, the current build\'s');
  const files = await page.evaluate(async (name) => (await (await window.caches.open(name)).keys()).length, `bcs-${version}`);
  assert.ok(files > 50, `${files} files cached`);

  // Cut the network: the browser offline and the server stopped.
  await context.setOffline(true);
  server.closeAllConnections();
  await new Promise((r) => server.close(r));
  const failed = await page.evaluate(() => fetch('index.html', { cache: 'no-store' }).then(() => 'answered', () => 'failed'));
  assert.equal(failed, 'answered', 'the worker answers for the site');

  await page.reload();
  await waitForReady(page);
  await page.evaluate(() => window.bcs.lessonsReady);
  assert.equal((await page.evaluate(() => window.bcs.lessonState())).lesson, 'layers');
  const other = await page.evaluate(() => window.bcs.openLesson('lifting', 1));
  assert.equal(other.lesson, 'lifting');
  assert.equal(other.step, 1);
  assert.ok((await page.evaluate(() => window.bcs.state().scene.cover.F)) > 0, 'the step\'s scene is built');

  await page.goto(`${base}?explore=1`);
  await waitForReady(page);
  await page.evaluate(() => window.bcs.sceneReady);
  const s = await page.evaluate(() => window.bcs.loadSample('genus2_eight.off'));
  assert.equal(s.mesh.name, 'genus2_eight.off');
  assert.equal(s.inputMesh.chi, -2);
});
