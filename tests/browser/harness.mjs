// Reusable browser-test harness: serves public/ on 127.0.0.1, drives Debian's Chromium
// (headless, SwiftShader WebGL2) with playwright-core, collects console errors/warnings and
// page errors, waits on the app's bridge (window.bcs) instead of sleeping, and reads the
// pixels the page shows (a PNG screenshot of the canvas, decoded).
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { startServer } from '../../scripts/static_server.mjs';
import { decodePng } from './png.mjs';

export const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const artifactsDir = path.join(root, 'tests/artifacts');

const CHROMIUM_ARGS = [
  '--headless', '--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
  '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update',
  '--disable-sync',
];

// Headless Chromium without a GPU composites in software and reads every WebGL frame back,
// which SwiftShader reports as a performance warning. A page that only calls gl.clear()
// gets it too, so it says nothing about the app: it is the one console message ignored.
const SOFTWARE_COMPOSITING_NOTICE =
  /^\[\.WebGL-[0-9a-fx]+\]GL Driver Message \(OpenGL, Performance, [A-Z_]+, High\): GPU stall due to ReadPixels( \(this message will no longer repeat\))?$/;

// Starts the server and the browser. Returns { browser, server, baseUrl, close() }. `args`:
// more Chromium switches (recovery.test.mjs caps wasm memory as a small device does).
export async function launch({ publicDir = path.join(root, 'public'), args = [] } = {}) {
  const server = await startServer(publicDir, 0);
  const baseUrl = `http://127.0.0.1:${server.address().port}/`;
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: [...CHROMIUM_ARGS, ...args] });
  return {
    browser, server, baseUrl,
    async close() {
      await browser.close();
      await new Promise((resolve) => server.close(resolve));
    },
  };
}

// Opens `pagePath` in a new context (default: the explorer; '' is the lesson page). `problems` collects console errors and warnings and
// uncaught page errors (each as a line of text) for the test to assert on.
export async function openPage(env, { pagePath = '?explore=1', viewport = { width: 800, height: 600 }, deviceScaleFactor = 1 } = {}) {
  const context = await env.browser.newContext({ viewport, deviceScaleFactor });
  const page = await context.newPage();
  const problems = [];
  page.on('console', (m) => {
    if (m.type() !== 'error' && m.type() !== 'warning') return;
    if (SOFTWARE_COMPOSITING_NOTICE.test(m.text())) return;
    problems.push(`console ${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.on('requestfailed', (r) => problems.push(`request failed: ${r.url()} ${r.failure()?.errorText}`));
  await page.goto(env.baseUrl + pagePath);
  return { context, page, problems, close: () => context.close() };
}

// Resolves when the bridge's `ready` promise resolves; rejects with the app's own message
// when it rejects (the wasm failed to load, no WebGL2 ...).
export async function waitForReady(page, timeout = 120_000) {
  await page.waitForFunction(() => window.bcs !== undefined, null, { timeout });
  await page.evaluate((t) => Promise.race([
    window.bcs.ready,
    new Promise((_, reject) => setTimeout(() => reject(new Error(`bcs.ready not settled after ${t} ms`)), t)),
  ]), timeout);
}

export const state = (page) => page.evaluate(() => window.bcs.state());
export const waitFrames = (page, n = 2) => page.evaluate((k) => window.bcs.waitFrames(k), n);
// Runs bridge method `name` with `args` in the page; a thrown Error comes back as { error }.
export const bridge = (page, name, ...args) => page.evaluate(([n, a]) => {
  try { return { value: window.bcs[n](...a) }; } catch (e) { return { error: e.message }; }
}, [name, args]);

// As bridge, awaiting the method's promise (staged edits, sample loading).
export const bridgeAsync = (page, name, ...args) => page.evaluate(async ([n, a]) => {
  try { return { value: await window.bcs[n](...a) }; } catch (e) { return { error: e.message }; }
}, [name, args]);

// The set-up the scene tests share: a browser, the default scene page with its panels
// hidden, and the scene JSON it opened with (what a test's fresh() goes back to).
export async function launchScenePage(viewport) {
  const env = await launch();
  const tab = await openScenePage(env, viewport);
  await tab.page.evaluate(() => window.bcs.setPanelsVisible(false));
  const initial = await tab.page.evaluate(() => window.bcs.sceneJson(false));
  return { env, tab, page: tab.page, initial, close: async () => { await tab.close(); await env.close(); } };
}

// A page showing the default scene (the bridge ready, the scene shown).
export async function openScenePage(env, viewport = { width: 900, height: 600 }) {
  const tab = await openPage(env, { viewport });
  await waitForReady(tab.page);
  await tab.page.evaluate(() => window.bcs.sceneReady);
  return tab;
}

// The canvas as the user sees it: { width, height, data (RGBA), at(x, y) -> [r, g, b, a] },
// in CSS pixels when deviceScaleFactor is 1. `file` (optional) also saves the PNG.
export async function canvasPixels(page, file) {
  const png = await page.locator('#canvas').screenshot(file ? { path: file } : {});
  return decodePng(png);
}

export function colourDistance(a, b) {
  return Math.max(Math.abs(a[0] - b[0]), Math.abs(a[1] - b[1]), Math.abs(a[2] - b[2]));
}

// Fraction of pixels in the rectangle (default: all) whose colour differs by more than
// `threshold` (0..255 per channel) between two images of the same size.
export function differingFraction(a, b, threshold = 24, rect = { x: 0, y: 0, w: a.width, h: a.height }) {
  if (a.width !== b.width || a.height !== b.height) throw new Error('images differ in size');
  let n = 0;
  for (let y = rect.y; y < rect.y + rect.h; ++y)
    for (let x = rect.x; x < rect.x + rect.w; ++x) {
      const i = (y * a.width + x) * 4;
      if (Math.max(Math.abs(a.data[i] - b.data[i]), Math.abs(a.data[i + 1] - b.data[i + 1]),
                   Math.abs(a.data[i + 2] - b.data[i + 2])) > threshold) ++n;
    }
  return n / (rect.w * rect.h);
}

// Number of pixels in `rect` for which predicate([r, g, b, a]) holds.
export function countPixels(img, rect, predicate) {
  let n = 0;
  for (let y = rect.y; y < rect.y + rect.h; ++y)
    for (let x = rect.x; x < rect.x + rect.w; ++x) if (predicate(img.at(x, y))) ++n;
  return n;
}

export function saveArtifact(name, bytes) {
  fs.mkdirSync(artifactsDir, { recursive: true });
  const file = path.join(artifactsDir, name);
  fs.writeFileSync(file, bytes);
  return file;
}
