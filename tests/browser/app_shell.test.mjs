// The app shell in headless Chromium (SwiftShader): the wasm loads, WebGL2 draws a shaded
// torus and the ImGui "View" window, real mouse and keys move the camera, the bridge reports
// the core's counts, the wireframe shows, core errors become page messages, and the layout
// and drawing buffer follow a narrow high-DPI screen.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import {
  launch, openPage, waitForReady, state, waitFrames, bridge, canvasPixels, colourDistance,
  differingFraction, countPixels, artifactsDir, saveArtifact,
} from './harness.mjs';
import { decodePng } from './png.mjs';

let env, tab, page;
const W = 900, H = 600;  // the canvas gets the width the lesson panel leaves
let CW, CH, CENTRE;        // canvas CSS size and its central region
const rgb255 = (c) => c.map((v) => Math.round(v * 255));
const isDark = (p) => p[0] < 60 && p[1] < 60 && p[2] < 60;
// The ImGui "View" window opens at (8, 8); this box lies inside it whatever its final size.
const PANEL = { x: 12, y: 12, w: 150, h: 90 };

before(async () => {
  env = await launch();
  tab = await openPage(env, { pagePath: '?shell=1', viewport: { width: W, height: H } });
  page = tab.page;
  await waitForReady(page);
  const s = await state(page);
  [CW, CH] = [s.canvas.cssWidth, s.canvas.cssHeight];
  CENTRE = { x: Math.round(CW * 0.25), y: Math.round(CH * 0.2), w: Math.round(CW * 0.5), h: Math.round(CH * 0.6) };
});

after(async () => {
  await tab?.close();
  await env?.close();
});

test('WebGL2 context and the core counts of the built-in torus', async () => {
  const isWebGL2 = await page.evaluate(() => {
    const gl = document.getElementById('canvas').getContext('webgl2');
    return gl instanceof WebGL2RenderingContext && !gl.isContextLost();
  });
  assert.equal(isWebGL2, true, 'the canvas holds a live WebGL2 context');
  const s = await state(page);
  assert.match(s.gl.version, /WebGL 2\.0/);
  assert.equal(s.mesh, 'torus');
  // A closed triangulated torus: every edge has two faces (3F = 2E) and chi = V - E + F = 0.
  assert.equal(s.chi, 0);
  assert.equal(s.V - s.E + s.F, s.chi);
  assert.equal(2 * s.E, 3 * s.F);
  assert.ok(Math.abs(s.F - 2048) / 2048 < 0.1, `about 2048 faces requested, got ${s.F}`);
  assert.ok(s.frames >= 3, 'frames were drawn');
});

test('the torus and the ImGui panel are drawn', async () => {
  const s = await state(page);
  const img = await canvasPixels(page, path.join(artifactsDir, 'app_shell.png'));
  const bg = rgb255(s.background);
  assert.equal(img.width, CW);
  assert.ok(CW >= 560, `the canvas keeps most of the width (${CW} px)`);
  // The tube's nearest point to the camera (outer equator towards the eye) and the far side.
  const yaw = (s.camera.yaw * Math.PI) / 180;
  const near = await bridge(page, 'project', [1.4 * Math.cos(yaw), 1.4 * Math.sin(yaw), 0.0]);
  const far = await bridge(page, 'project', [-1.0 * Math.cos(yaw), -1.0 * Math.sin(yaw), 0.4]);
  for (const p of [near.value, far.value]) {
    const c = img.at(p.x, p.y);
    assert.ok(colourDistance(c, bg) > 40, `surface pixel at (${p.x.toFixed(0)}, ${p.y.toFixed(0)}) is ${c}, background ${bg}`);
    assert.ok(c[2] > c[0], `the default surface colour is blue, got ${c}`);
  }
  // Seen from 45 degrees above, the hole at the centre shows the background.
  const hole = (await bridge(page, 'project', [0, 0, 0])).value;
  assert.ok(colourDistance(img.at(hole.x, hole.y), bg) <= 6, `the hole at the centre is background, got ${img.at(hole.x, hole.y)}`);
  // Shading, not a flat fill: the central region has many distinct colours.
  const shades = new Set();
  for (let y = CENTRE.y; y < CENTRE.y + CENTRE.h; y += 3) for (let x = CENTRE.x; x < CENTRE.x + CENTRE.w; x += 3) {
    const c = img.at(x, y);
    if (colourDistance(c, bg) > 40) shades.add(c.slice(0, 3).join());
  }
  assert.ok(shades.size > 150, `smooth shading gives many shades, got ${shades.size}`);
  // The ImGui window: its text is the only near-black in the default view; hiding the
  // panels removes it.
  const darkWithPanel = countPixels(img, PANEL, isDark);
  assert.ok(darkWithPanel > 80, `ImGui text pixels in the panel box: ${darkWithPanel}`);
  bridge(page, 'setPanelsVisible', false);
  await waitFrames(page, 2);
  const noPanel = await canvasPixels(page);
  assert.ok(countPixels(noPanel, PANEL, isDark) < darkWithPanel / 10, 'the dark pixels came from the ImGui window');
  await bridge(page, 'setPanelsVisible', true);
  await waitFrames(page, 3);
});

test('dragging with the real mouse orbits the camera and changes the image', async () => {
  await bridge(page, 'resetCamera');
  await waitFrames(page, 2);
  const before = await canvasPixels(page);
  const yaw0 = (await state(page)).camera.yaw;
  const box = await page.locator('#canvas').boundingBox();
  const [x0, y0] = [box.x + CW * 0.45, box.y + CH * 0.8];
  await page.mouse.move(x0, y0);
  await page.mouse.down();
  for (let i = 1; i <= 6; ++i) await page.mouse.move(x0 + 20 * i, y0 - 6 * i);
  await page.mouse.up();
  await waitFrames(page, 2);
  const after = await canvasPixels(page);
  const s = await state(page);
  assert.notEqual(s.camera.yaw, yaw0, 'the drag changed the camera');
  const changed = differingFraction(before, after, 24, CENTRE);
  assert.ok(changed > 0.05, `the drag changed ${(100 * changed).toFixed(1)}% of the central pixels`);
});

test('a drag that starts on the ImGui window does not move the camera', async () => {
  const cam0 = (await state(page)).camera;
  const box = await page.locator('#canvas').boundingBox();
  await page.mouse.move(box.x + 60, box.y + 17);  // the "View" title bar: ImGui moves its window
  await page.mouse.down();
  await page.mouse.move(box.x + 75, box.y + 22);
  await page.mouse.up();
  await waitFrames(page, 2);
  assert.deepEqual((await state(page)).camera, cam0);
});

test('wheel zooms, keys orbit and R resets', async () => {
  await bridge(page, 'resetCamera');
  const d0 = (await state(page)).camera.distance;
  const box = await page.locator('#canvas').boundingBox();
  await page.mouse.move(box.x + CW * 0.7, box.y + CH * 0.7);
  await page.mouse.wheel(0, -200);
  await waitFrames(page, 2);
  assert.ok((await state(page)).camera.distance < d0, 'wheel up zooms in');
  await page.locator('#canvas').focus();
  const yaw0 = (await state(page)).camera.yaw;
  await page.keyboard.press('ArrowLeft');
  await waitFrames(page, 1);
  assert.ok(Math.abs((await state(page)).camera.yaw - yaw0 - 5) < 1e-2, 'ArrowLeft orbits by 5 degrees');
  await page.keyboard.press('r');
  await waitFrames(page, 1);
  const s = await state(page);
  assert.ok(Math.abs(s.camera.distance - d0) < 1e-4 && Math.abs(s.camera.yaw - yaw0) < 1e-3, 'R resets the view');
});

test('the wireframe toggle draws the edges', async () => {
  await bridge(page, 'resetCamera');
  await waitFrames(page, 2);
  const plain = await canvasPixels(page);
  assert.equal((await bridge(page, 'setWireframe', true)).value, true);
  await waitFrames(page, 2);
  const wire = await canvasPixels(page);
  assert.equal((await state(page)).wireframe, true);
  const centre = CENTRE;
  const changed = differingFraction(plain, wire, 24, centre);
  assert.ok(changed > 0.03, `wireframe changed ${(100 * changed).toFixed(1)}% of the central pixels`);
  assert.ok(countPixels(wire, centre, isDark) > 4 * countPixels(plain, centre, isDark) + 200, 'dark edge lines appear');
  await bridge(page, 'setWireframe', false);
  await waitFrames(page, 2);
  assert.ok(differingFraction(plain, await canvasPixels(page), 24, centre) < 0.002, 'toggling back restores the image');
});

test('switching meshes reports the icosphere counts', async () => {
  const s = (await bridge(page, 'setMesh', 'icosphere')).value;
  assert.deepEqual([s.mesh, s.V, s.E, s.F, s.chi], ['icosphere', 642, 1920, 1280, 2]);
  await waitFrames(page, 2);
  await bridge(page, 'setMesh', 'torus');
  await waitFrames(page, 2);
});

test('a core error becomes a page message and keeps the scene', async () => {
  const before = await state(page);
  const r = await bridge(page, 'setMesh', 'torus', 2);
  assert.match(r.error ?? '', /out of range/, 'the core message reaches the caller');
  const shown = await page.locator('#message').isVisible();
  const text = await page.locator('#message-text').textContent();
  assert.equal(shown, true, 'the message area is visible');
  assert.match(text, /primitive resolution 2 faces is out of range/);
  await waitFrames(page, 2);  // the page is alive and still drawing
  const s = await state(page);
  assert.deepEqual([s.mesh, s.F], [before.mesh, before.F]);
  assert.equal((await bridge(page, 'setMesh', 'no-such-mesh')).error.includes('choose one of torus'), true);
  await page.locator('#message-close').click();
  assert.equal(await page.locator('#message').isVisible(), false);
});

test('a real click on the ImGui "Wireframe" checkbox toggles it', async () => {
  const items = (await bridge(page, 'uiItems')).value;
  const box = items.Wireframe;
  assert.ok(box && box.w > 0 && box.h > 0, `the panel reports where Wireframe is: ${JSON.stringify(items)}`);
  const canvas = await page.locator('#canvas').boundingBox();
  const was = (await state(page)).wireframe;
  await page.mouse.click(canvas.x + box.x + box.h / 2, canvas.y + box.y + box.h / 2);
  await waitFrames(page, 3);
  assert.equal((await state(page)).wireframe, !was, 'one click toggles it');
  await page.mouse.click(canvas.x + box.x + box.h / 2, canvas.y + box.y + box.h / 2);
  await waitFrames(page, 3);
  assert.equal((await state(page)).wireframe, was, 'a second click toggles it back');
});

test('keys reach the app only while the canvas has focus; Tab still leaves it', async () => {
  await page.locator('#canvas').focus();
  await page.keyboard.press('Tab');
  assert.notEqual(await page.evaluate(() => document.activeElement?.id), 'canvas', 'Tab moves the focus on');
  const yaw0 = (await state(page)).camera.yaw;
  await page.keyboard.press('ArrowLeft');
  await waitFrames(page, 1);
  assert.equal((await state(page)).camera.yaw, yaw0, 'arrows typed elsewhere do not orbit');
});

test('touch: one finger orbits, two fingers pinch-zoom', async () => {
  const ctx = await env.browser.newContext({ viewport: { width: 900, height: 600 }, hasTouch: true });
  const p = await ctx.newPage();
  try {
    await p.goto(`${env.baseUrl}?explore=1`);
    await waitForReady(p);
    const cdp = await ctx.newCDPSession(p);
    const box = await p.locator('#canvas').boundingBox();
    const at = (x, y, id) => ({ x: box.x + x, y: box.y + y, id });
    const touch = (type, points) => cdp.send('Input.dispatchTouchEvent', { type, touchPoints: points });
    const s0 = await state(p);
    const [cx, cy] = [s0.canvas.cssWidth * 0.55, s0.canvas.cssHeight * 0.75];
    await touch('touchStart', [at(cx, cy, 1)]);
    for (let i = 1; i <= 5; ++i) await touch('touchMove', [at(cx + 15 * i, cy, 1)]);
    await touch('touchEnd', []);
    await waitFrames(p, 2);
    const s1 = await state(p);
    assert.notEqual(s1.camera.yaw, s0.camera.yaw, 'one finger orbits');
    await touch('touchStart', [at(cx - 20, cy, 1), at(cx + 20, cy, 2)]);
    for (let i = 1; i <= 5; ++i) await touch('touchMove', [at(cx - 20 - 12 * i, cy, 1), at(cx + 20 + 12 * i, cy, 2)]);
    await touch('touchEnd', []);
    await waitFrames(p, 2);
    const s2 = await state(p);
    assert.ok(s2.camera.distance < s1.camera.distance * 0.6, `spreading two fingers zooms in: ${s1.camera.distance} -> ${s2.camera.distance}`);
    assert.ok(Math.abs(s2.camera.yaw - s1.camera.yaw) < 1e-3, 'a symmetric pinch does not orbit');
  } finally {
    await ctx.close();
  }
});

test('resizing the page resizes the drawing buffer and redraws by itself', async () => {
  const before = await state(page);
  await page.setViewportSize({ width: 760, height: 520 });
  await page.waitForFunction((f) => {
    const s = window.bcs.state();
    return s.canvas.cssHeight === 520 && s.frames > f;
  }, before.frames, { timeout: 60_000 });
  const s = await state(page);
  assert.equal(s.canvas.height, 520);
  assert.equal(s.canvas.width, Math.round(s.canvas.cssWidth));
  assert.ok(s.canvas.cssWidth < before.canvas.cssWidth);
  const img = await canvasPixels(page);
  assert.deepEqual([img.width, img.height], [Math.round(s.canvas.cssWidth), 520], 'the picture fills the new canvas');
  await page.setViewportSize({ width: W, height: H });
  await page.waitForFunction(() => window.bcs.state().canvas.cssHeight === 600, null, { timeout: 60_000 });
  await waitFrames(page, 2);
});

test('bcs.screenshot() gives the picture the page shows', async () => {
  await waitFrames(page, 2);
  const url = await page.evaluate(() => window.bcs.screenshot());
  assert.match(url, /^data:image\/png;base64,/);
  const own = decodePng(Buffer.from(url.split(',')[1], 'base64'));
  const shown = await canvasPixels(page);
  assert.deepEqual([own.width, own.height], [shown.width, shown.height]);
  const diff = differingFraction(own, shown, 8);
  assert.ok(diff < 0.01, `the exported PNG differs from the page in ${(100 * diff).toFixed(2)}% of pixels`);
  const bg = rgb255((await state(page)).background);
  assert.ok(countPixels(own, CENTRE, (p) => colourDistance(p, bg) > 40) > 0.2 * CENTRE.w * CENTRE.h, 'and shows the torus');
});

test('no console errors or warnings so far', () => {
  assert.deepEqual(tab.problems, []);
});

test('narrow high-DPI screen: panel below the view, sharp drawing buffer', async () => {
  const phone = await openPage(env, { pagePath: '', viewport: { width: 360, height: 640 }, deviceScaleFactor: 2 });  // the lesson page
  try {
    await waitForReady(phone.page);
    const s = await state(phone.page);
    assert.equal(s.canvas.pixelRatio, 2);
    assert.equal(s.canvas.width, Math.round(s.canvas.cssWidth * 2));
    assert.equal(s.canvas.cssWidth, 360);
    const [canvasBox, lessonBox] = await Promise.all([
      phone.page.locator('#canvas').boundingBox(), phone.page.locator('#lesson').boundingBox()]);
    assert.ok(lessonBox.y >= canvasBox.y + canvasBox.height - 1, 'the lesson panel is below the 3D view');
    assert.ok(lessonBox.width <= 360 && canvasBox.width <= 360, 'nothing is wider than the screen');
    const scrollWidth = await phone.page.evaluate(() => document.documentElement.scrollWidth);
    assert.equal(scrollWidth, 360, 'no horizontal scrolling');
    saveArtifact('app_shell_narrow.png', await phone.page.screenshot());
    assert.deepEqual(phone.problems, []);
  } finally {
    await phone.close();
  }
});
