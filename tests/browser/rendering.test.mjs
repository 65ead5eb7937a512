// Rendering modes through the bridge and real clicks: dual depth peeling is independent of
// the order layers are submitted in (plain blending is not), a back layer shows through a
// front one, more peels reveal more layers, and clicking the surface picks a face and
// focuses the camera on the clicked point.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import {
  launch, openPage, waitForReady, state, waitFrames, bridge, canvasPixels, colourDistance,
  differingFraction, artifactsDir,
} from './harness.mjs';

let env, tab, page;
const ORANGE = [0.902, 0.624, 0.0], BLUE = [0.0, 0.447, 0.698];
const A = { translate: [-0.3, 0, 0], color: ORANGE };
const B = { translate: [0.3, 0, 0.2], color: BLUE };

before(async () => {
  env = await launch();
  tab = await openPage(env, { viewport: { width: 900, height: 600 } });
  page = tab.page;
  await waitForReady(page);
  await bridge(page, 'setPanelsVisible', false);  // the whole canvas shows the surfaces
});

after(async () => {
  await tab?.close();
  await env?.close();
});

// Draws `layers` in `mode`; with `camera` ({yaw, pitch, distance, target}) the view is set to
// it (setLayers reframes the camera on the layers).
async function render(layers, mode, options = {}, camera = null) {
  assert.equal((await bridge(page, 'setLayers', layers)).value, layers.length || 1);
  if (camera) await bridge(page, 'setCamera', camera);
  const r = await bridge(page, 'setSurfaceMode', mode, options);
  assert.equal(r.error, undefined);
  await waitFrames(page, 2);
  return canvasPixels(page);
}

test('this Chromium runs dual depth peeling', async () => {
  const s = await state(page);
  assert.equal(s.gl.floatRenderTargets && s.gl.floatBlending, true, 'EXT_color_buffer_float + EXT_float_blend');
  assert.equal(s.peelingSupported, true);
});

test('depth peeling is order-independent, plain blending is not', async () => {
  const opts = { peels: 8, opacity: 0.5 };
  const ab = await render([A, B], 'peeling', opts);
  await canvasPixels(page, path.join(artifactsDir, 'depth_peeling.png'));
  const ba = await render([B, A], 'peeling', opts);
  const peelDiff = differingFraction(ab, ba, 6);
  assert.ok(peelDiff < 0.001, `peeled images differ in ${(100 * peelDiff).toFixed(2)}% of pixels`);
  const blendAb = await render([A, B], 'blending', { opacity: 0.5 });
  const blendBa = await render([B, A], 'blending', { opacity: 0.5 });
  const blendDiff = differingFraction(blendAb, blendBa, 6);
  assert.ok(blendDiff > 0.02, `plain blending changes ${(100 * blendDiff).toFixed(2)}% of pixels with the order`);
  // Translucent, not opaque: the peeled image differs from the opaque one.
  const opaque = await render([A, B], 'opaque');
  assert.ok(differingFraction(ab, opaque, 24) > 0.05);
});

test('a back layer shows through a front one', async () => {
  const front = { translate: [0, 0, 0], color: ORANGE };
  const opts = { peels: 8, opacity: 0.5 };
  const onlyFront = await render([front], 'peeling', opts);
  const { camera } = await state(page);
  const view = [0, 1, 2].map((i) => (camera.target[i] - camera.eye[i]) / camera.distance);
  const back = { translate: view.map((v) => 0.8 * v), color: BLUE };  // straight behind
  const both = await render([front, back], 'peeling', opts, camera);
  const bothOrange = await render([front, { ...back, color: ORANGE }], 'peeling', opts, camera);
  const yaw = (camera.yaw * Math.PI) / 180;
  const p = (await bridge(page, 'project', [1.3 * Math.cos(yaw), 1.3 * Math.sin(yaw), 0.3])).value;
  const [c1, c2, c3] = [onlyFront, both, bothOrange].map((img) => img.at(p.x, p.y));
  assert.ok(colourDistance(c1, c2) > 10, `the layer behind changes the front pixel: ${c1} vs ${c2}`);
  // Only the hidden layer's colour differs between these two: it shows through.
  assert.ok(colourDistance(c2, c3) > 6, `the back layer's colour shows: blue ${c2} vs orange ${c3}`);
  assert.ok(c2[2] - c2[0] > c3[2] - c3[0], `a blue back layer makes the pixel bluer: ${c2} vs ${c3}`);
});

test('more peels reveal more layers', async () => {
  const one = await render([A, B], 'peeling', { peels: 1, opacity: 0.5 });
  const eight = await render([A, B], 'peeling', { peels: 8, opacity: 0.5 });
  assert.ok(differingFraction(one, eight, 6) > 0.02, 'with one peel (2 layers) the inner layers are missing');
});

test('clicking the surface picks a face and keeps the camera; a double-click focuses it there', async () => {
  await render([], 'opaque');
  await bridge(page, 'setSurfaceColor', [0.34, 0.61, 0.84]);  // blue: the highlight is reddish
  await bridge(page, 'resetCamera');
  await waitFrames(page, 2);
  const s0 = await state(page);
  const yaw = (s0.camera.yaw * Math.PI) / 180;
  const point = [1.4 * Math.cos(yaw), 1.4 * Math.sin(yaw), 0];  // outer equator, facing the eye
  const p = (await bridge(page, 'project', point)).value;
  const box = await page.locator('#canvas').boundingBox();
  await page.mouse.click(box.x + p.x, box.y + p.y);
  await waitFrames(page, 2);
  const picked = await state(page);
  assert.ok(picked.picked && picked.picked.face >= 0 && picked.picked.face < picked.F, `a face was picked: ${JSON.stringify(picked.picked)}`);
  assert.deepEqual(picked.camera, s0.camera, 'a click picks without moving the camera');
  await page.mouse.dblclick(box.x + p.x, box.y + p.y);
  await waitFrames(page, 2);
  const s1 = await state(page);
  const dist = Math.hypot(...s1.camera.target.map((t, i) => t - point[i]));
  assert.ok(dist < 0.1, `the camera now orbits the clicked point (off by ${dist.toFixed(3)})`);
  const eyeMoved = Math.hypot(...s1.camera.eye.map((e, i) => e - s0.camera.eye[i]));
  assert.ok(eyeMoved < 1e-3, 'focusing turns the camera, it does not move the eye');
  // The picked face is drawn in the highlight colour (reddish purple over the blue surface).
  const q = (await bridge(page, 'project', s1.picked.point)).value;
  const c = (await canvasPixels(page)).at(q.x, q.y);
  assert.ok(c[0] > c[2], `the picked face is highlighted at (${q.x.toFixed(0)}, ${q.y.toFixed(0)}): ${c}`);
  // The hole at the centre is background: clicking it picks nothing and keeps the camera.
  const hole = (await bridge(page, 'project', [0, 0, 0])).value;
  assert.equal((await bridge(page, 'pick', hole.x, hole.y)).value, null);
});

test('without float render targets, peeling falls back to blending and the panel says so', async () => {
  const other = await openPage(env, { pagePath: '?floatTargets=0', viewport: { width: 900, height: 600 } });
  try {
    await waitForReady(other.page);
    let s = await state(other.page);
    assert.equal(s.peelingSupported, false);
    await bridge(other.page, 'setLayers', [A, B]);
    assert.equal((await bridge(other.page, 'setSurfaceMode', 'peeling', { peels: 4 })).error, undefined);
    await waitFrames(other.page, 3);
    const note = (await bridge(other.page, 'uiItems')).value['Peeling unsupported'];
    assert.ok(note && note.w > 0 && note.h > 0, 'the View panel shows the fallback note');
    const img = await canvasPixels(other.page);
    const centre = img.at(img.width / 2 + 60, img.height / 2 + 60);
    s = await state(other.page);
    assert.equal(s.mode, 'peeling');
    assert.ok(colourDistance(centre, s.background.map((v) => Math.round(v * 255))) > 20, 'the layers are still drawn');
    assert.deepEqual(other.problems, []);
  } finally {
    await other.close();
  }
});

test('no console errors or warnings', () => {
  assert.deepEqual(tab.problems, []);
});
