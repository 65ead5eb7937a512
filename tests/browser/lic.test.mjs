// Line integral convolution of the field (web/render/lic_pass.h) in headless Chromium: the
// streaks follow the field where it is known (parallels / meridians of the icosphere: the LIC image's
// gradient structure is across the field, never along it), an N = 4 field shows both line
// families, the pattern moves downstream as the kernel's phase advances (and upstream for
// the opposite phase step, so opposite flows look different), frames differ over time while
// animating, the View panel's checkbox turns it on, and bad settings are refused.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import {
  launch, openPage, waitForReady, state, waitFrames, bridge, canvasPixels, differingFraction, artifactsDir,
} from './harness.mjs';

let env, tab, page;
let centre, parallel, meridian;  // canvas point of the sphere's middle, unit screen directions there

before(async () => {
  env = await launch();
  tab = await openPage(env, { viewport: { width: 560, height: 360 } });
  page = tab.page;
  await waitForReady(page);
  await bridge(page, 'setPanelsVisible', false);
  assert.equal((await bridge(page, 'setMesh', 'icosphere', 5120)).error, undefined);
  // Seen from the equator: the point facing the eye and the directions of its parallel and meridian.
  await bridge(page, 'setCamera', { yaw: 30, pitch: 0 });
  const { camera } = await state(page);
  const toEye = camera.eye.map((e, i) => e - camera.target[i]);
  const len = Math.hypot(...toEye);
  const p = toEye.map((v) => v / len);                       // on the unit sphere, facing the eye
  const east = [-p[1], p[0], 0].map((v) => v / Math.hypot(p[0], p[1]));  // z x p
  const screen = async (q) => (await bridge(page, 'project', q)).value;
  const c = await screen(p);
  const dirTo = async (d) => {
    const q = await screen(p.map((v, i) => v + 0.05 * d[i]));
    const v = [q.x - c.x, q.y - c.y];
    const l = Math.hypot(...v);
    return v.map((x) => x / l);
  };
  centre = { x: Math.round(c.x), y: Math.round(c.y) };
  parallel = await dirTo(east);
  meridian = await dirTo([0, 0, 1]);
});

after(async () => {
  await tab?.close();
  await env?.close();
});

const luminance = (img, x, y) => {
  const i = (y * img.width + x) * 4;
  return 0.299 * img.data[i] + 0.587 * img.data[i + 1] + 0.114 * img.data[i + 2];
};

// Gradient energy of the image along unit direction d in a square window around the centre:
// small along the streaks, large across them.
function gradientEnergy(img, d, half = 24) {
  let e = 0;
  for (let y = centre.y - half; y <= centre.y + half; ++y)
    for (let x = centre.x - half; x <= centre.x + half; ++x) {
      const gx = (luminance(img, x + 1, y) - luminance(img, x - 1, y)) / 2;
      const gy = (luminance(img, x, y + 1) - luminance(img, x, y - 1)) / 2;
      e += (gx * d[0] + gy * d[1]) ** 2;
    }
  return e;
}

// The shift s (pixels, along unit direction d) best matching b(x) = a(x - s d).
function patternShift(a, b, d, half = 24, range = 5) {
  let best = 0, bestScore = -Infinity;
  for (let s = -range; s <= range; ++s) {
    let sum = 0, sa = 0, sb = 0, saa = 0, sbb = 0, n = 0;
    for (let y = centre.y - half; y <= centre.y + half; ++y)
      for (let x = centre.x - half; x <= centre.x + half; ++x) {
        const va = luminance(a, Math.round(x - s * d[0]), Math.round(y - s * d[1])), vb = luminance(b, x, y);
        sum += va * vb; sa += va; sb += vb; saa += va * va; sbb += vb * vb; ++n;
      }
    const score = (sum - (sa * sb) / n) / Math.sqrt((saa - (sa * sa) / n) * (sbb - (sb * sb) / n));
    if (score > bestScore) [best, bestScore] = [s, score];
  }
  return { shift: best, score: bestScore };
}

async function licImage(settings, file) {
  const r = await bridge(page, 'setLic', { on: true, animate: false, phase: 0, ...settings });
  assert.equal(r.error, undefined);
  await waitFrames(page, 2);
  return canvasPixels(page, file && path.join(artifactsDir, file));
}

test('the view sees the sphere from the equator', () => {
  assert.ok(Math.abs(parallel[0]) > 0.99, `parallels run across the screen: ${parallel}`);
  assert.ok(Math.abs(meridian[1]) > 0.99, `meridians run up the screen: ${meridian}`);
});

test('LIC streaks run along the parallels for a field along the parallels', async (t) => {
  const img = await licImage({ field: 'parallels', N: 1 }, 'lic_parallels.png');
  const s = await state(page);
  assert.equal(s.lic.on, true);
  assert.equal(s.lic.field, 'parallels');
  const ratio = gradientEnergy(img, meridian) / gradientEnergy(img, parallel);
  t.diagnostic(`parallels: gradient energy across / along = ${ratio.toFixed(2)}`);
  assert.ok(ratio > 3, `across / along the parallels gradient energy: ${ratio.toFixed(2)}`);
});

test('LIC streaks run along the meridians for a field along the meridians', async (t) => {
  const img = await licImage({ field: 'meridians', N: 1 }, 'lic_meridians.png');
  const ratio = gradientEnergy(img, parallel) / gradientEnergy(img, meridian);
  t.diagnostic(`meridians: gradient energy across / along = ${ratio.toFixed(2)}`);
  assert.ok(ratio > 3, `across / along the meridians gradient energy: ${ratio.toFixed(2)}`);
});

test('an N-RoSy shows all its directions: N = 2 one line family, N = 4 a crosshatch', async (t) => {
  const two = await licImage({ field: 'parallels', N: 2 });
  const r2 = gradientEnergy(two, meridian) / gradientEnergy(two, parallel);
  assert.ok(r2 > 3, `N = 2 along the parallels: ${r2.toFixed(2)}`);
  const four = await licImage({ field: 'parallels', N: 4 }, 'lic_cross.png');
  const r4 = gradientEnergy(four, meridian) / gradientEnergy(four, parallel);
  t.diagnostic(`N = 2: ${r2.toFixed(2)}, N = 4: ${r4.toFixed(2)} (meridian / parallel gradient energy)`);
  assert.ok(r4 > 0.5 && r4 < 2, `N = 4 has streaks both ways (ratio ${r4.toFixed(2)})`);
});

test('the pattern moves downstream as the phase advances, upstream when it goes back', async (t) => {
  const { lic } = (await state(page));
  const period = lic.length / 2;  // CSS pixels (web/scene/lic_view.cpp)
  const a = await licImage({ field: 'parallels', N: 1, phase: 0 });
  const ahead = await licImage({ field: 'parallels', N: 1, phase: 0.4 });
  const back = await licImage({ field: 'parallels', N: 1, phase: -0.4 });
  const expected = 0.4 * period;
  const f = patternShift(a, ahead, parallel), r = patternShift(a, back, parallel);
  t.diagnostic(`shift +0.4: ${f.shift} px (r ${f.score.toFixed(2)}), -0.4: ${r.shift} px (r ${r.score.toFixed(2)}), expected ${expected}`);
  assert.ok(f.shift >= expected - 1.5 && f.shift <= expected + 1.5 && f.score > 0.5,
            `phase +0.4 moves the streaks ${f.shift} px along the flow (expected ${expected}, correlation ${f.score.toFixed(2)})`);
  assert.ok(r.shift <= -expected + 1.5 && r.shift >= -expected - 1.5 && r.score > 0.5,
            `phase -0.4 moves them ${r.shift} px (expected ${-expected}, correlation ${r.score.toFixed(2)})`);
});

test('animated LIC frames differ over time', async (t) => {
  await bridge(page, 'setLic', { on: true, animate: true, speed: 20, field: 'parallels', N: 1 });
  await waitFrames(page, 2);
  const rect = { x: centre.x - 40, y: centre.y - 40, w: 80, h: 80 };
  // Frames come at whatever times the browser gives: one of a few later frames differs
  // unless the phase happened to land on the same value each time.
  const first = await canvasPixels(page);
  const phases = [(await state(page)).lic.phase];
  let diff = 0;
  for (let k = 0; k < 4 && diff <= 0.1; ++k) {
    await waitFrames(page, 1);
    phases.push((await state(page)).lic.phase);
    diff = Math.max(diff, differingFraction(first, await canvasPixels(page), 10, rect));
  }
  t.diagnostic(`phases ${phases.map((p) => p.toFixed(3)).join(' ')}, frames differ in ${(100 * diff).toFixed(1)}% of pixels`);
  assert.ok(new Set(phases).size > 1, 'the phase advances while animating');
  assert.ok(diff > 0.1, `two animated frames differ in ${(100 * diff).toFixed(1)}% of the sphere's pixels`);
  // Paused: frames are equal (nothing else changes), and drawing stops (frames on demand).
  await bridge(page, 'setLic', { animate: false });
  await waitFrames(page, 2);
  const still1 = await canvasPixels(page);
  await waitFrames(page, 2);
  const still2 = await canvasPixels(page);
  assert.ok(differingFraction(still1, still2, 10, rect) < 0.001, 'a paused LIC is still');
  const plain = await (async () => {
    await bridge(page, 'setLic', { on: false });
    await waitFrames(page, 2);
    return canvasPixels(page);
  })();
  assert.ok(differingFraction(still1, plain, 10, rect) > 0.2, 'LIC changes the shaded image');
});

test('the View panel has a Flow (LIC) checkbox that turns it on', async () => {
  await bridge(page, 'setPanelsVisible', true);
  await waitFrames(page, 3);
  const item = (await bridge(page, 'uiItems')).value['Flow (LIC)'];
  assert.ok(item && item.w > 0, 'the checkbox is drawn');
  assert.equal((await state(page)).lic.on, false);
  const box = await page.locator('#canvas').boundingBox();
  await page.mouse.click(box.x + item.x + item.h / 2, box.y + item.y + item.h / 2);
  await waitFrames(page, 3);
  assert.equal((await state(page)).lic.on, true);
  await bridge(page, 'setLic', { on: false });
  await bridge(page, 'setPanelsVisible', false);
});

test('bad LIC settings are refused with a message and change nothing', async () => {
  const before = (await state(page)).lic;
  const r = await bridge(page, 'setLic', { on: true, N: 0 });
  assert.match(r.error, /N must be between 1 and 255/);
  const f = await bridge(page, 'setLic', { field: 'spirals' });
  assert.match(f.error, /field must be 'parallels', 'meridians' or 'smoothest'/);
  const after = (await state(page)).lic;
  assert.equal(after.on, before.on);
  assert.equal(after.N, before.N);
  assert.match(await page.locator('#message-text').textContent(), /field must be/, 'the page shows the refusal');
});

test('the smoothest field of the torus draws with LIC', async () => {
  await bridge(page, 'setMesh', 'torus');
  const img = await licImage({ field: 'smoothest', N: 4 }, 'lic_torus_smoothest.png');
  const s = await state(page);
  assert.equal(s.lic.field, 'smoothest');
  assert.equal(s.lic.error, '');
  const plain = await (async () => {
    await bridge(page, 'setLic', { on: false });
    await waitFrames(page, 2);
    return canvasPixels(page);
  })();
  assert.ok(differingFraction(img, plain, 10) > 0.05, 'the streaks show');
});

test('no console errors or warnings', () => {
  assert.deepEqual(tab.problems, []);
});
