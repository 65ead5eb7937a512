// Issue 12, offline use: after a first visit the service worker (public/sw.js, written by
// scripts/build_web.mjs) holds the build's files in one cache named after the build; with the
// network cut (the browser offline and the server stopped) a reload still opens the lessons,
// another lesson and the explorer with a sample mesh. The cache is the current build's only,
// and a new build's worker replaces the old build's cache on the next online visit.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { chromium } from 'playwright-core';
import { root, waitForReady } from './harness.mjs';
import { startServer } from '../../scripts/static_server.mjs';
import { writeServiceWorker } from '../../scripts/build_web.mjs';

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

const stopServer = async (s) => {
  s.closeAllConnections();
  await new Promise((r) => s.close(r));
};

// The page is controlled by a worker and the cache names once the worker has taken over.
// Polled from Node: the controller changes when a new worker claims the page.
async function workerCaches(p, { until = () => true } = {}) {
  for (let i = 0; i < 600; ++i) {
    const now = await p.evaluate(async () => ({
      controlled: Boolean(navigator.serviceWorker.controller),
      keys: await window.caches.keys(),
    }));
    if (now.controlled && until(now)) return now;
    await p.waitForTimeout(50);
  }
  throw new Error('the service worker did not take over the page');
}

test('after a first visit the lessons and the explorer work with the network cut', async () => {
  const base = `http://127.0.0.1:${server.address().port}/`;
  await page.goto(`${base}#lesson=layers&step=1`);
  await waitForReady(page);
  await page.evaluate(() => window.bcs.lessonsReady);
  // The worker installs (caching every file of the build) and takes over this page.
  const caches = await workerCaches(page);
  assert.equal(caches.controlled, true, 'the page is controlled by the worker');
  assert.deepEqual(caches.keys, [`bcs-${version}`], 'one cache, the current build\'s');
  const files = await page.evaluate(async (name) => (await (await window.caches.open(name)).keys()).length, `bcs-${version}`);
  assert.ok(files > 50, `${files} files cached`);

  // Cut the network: the browser offline and the server stopped.
  await context.setOffline(true);
  await stopServer(server);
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

test("a new build's worker replaces the old build's cache, and offline the new build is served", async () => {
  // A copy of the site, so that the test can make a second build of it.
  const site = fs.mkdtempSync(path.join(os.tmpdir(), 'bcs-site-'));
  const ctx = await browser.newContext({ viewport: { width: 1000, height: 700 } });
  let copy;
  try {
    fs.cpSync(path.join(root, 'public'), site, { recursive: true });
    const first = writeServiceWorker(site);
    assert.equal(first, version, 'a copy of the build hashes to the same version');
    copy = await startServer(site, 0);
    const base = `http://127.0.0.1:${copy.address().port}/`;
    const p = await ctx.newPage();
    await p.goto(`${base}?explore=1`);
    await waitForReady(p);
    assert.deepEqual((await workerCaches(p)).keys, [`bcs-${first}`]);

    // The second build: the explorer page changed, so the worker's VERSION changes.
    const marker = '<!-- second build -->';
    const index = path.join(site, 'index.html');
    fs.writeFileSync(index, `${fs.readFileSync(index, 'utf8')}${marker}\n`);
    const second = writeServiceWorker(site);
    assert.notEqual(second, first);

    // The next online visit finds the new worker, which installs, takes over and deletes the
    // first build's cache.
    await p.reload();
    await waitForReady(p);
    const now = await workerCaches(p, { until: (c) => c.keys.length === 1 && c.keys[0] === `bcs-${second}` });
    assert.deepEqual(now.keys, [`bcs-${second}`], 'only the new build\'s cache is left');

    // Offline, the new build's page is the one served.
    await ctx.setOffline(true);
    await stopServer(copy);
    copy = null;
    await p.reload();
    await waitForReady(p);
    const html = await p.evaluate(() => fetch('index.html').then((r) => r.text()));
    assert.ok(html.includes(marker), 'the cached page is the second build\'s');
    assert.ok((await p.evaluate(() => window.bcs.state().scene.cover.F)) > 0, 'the app works from the new cache');
  } finally {
    if (copy) await stopServer(copy);
    await ctx.close();
    fs.rmSync(site, { recursive: true, force: true });
  }
});
