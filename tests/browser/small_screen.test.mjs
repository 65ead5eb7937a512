// The panels on a phone-sized canvas (issue 6: "crowded panels at small sizes" must not hide
// the surface): at 360 x 640 the windows start folded or as a summary, none overlaps another
// or leaves the canvas, and most of the free canvas shows the surfaces; widening the page
// lays the windows out again for a wide canvas.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { launch, openScenePage, waitFrames, canvasPixels, countPixels, artifactsDir } from './harness.mjs';

let env, tab, page;

before(async () => {
  env = await launch();
  tab = await openScenePage(env, { width: 360, height: 640 });
  page = tab.page;
});

after(async () => {
  await tab?.close();
  await env?.close();
});

const windows = async () => {
  const ui = await page.evaluate(() => window.bcs.uiItems());
  return Object.fromEntries(Object.entries(ui).filter(([k]) => k.startsWith('window:')).map(([k, r]) => [k.slice(7), r]));
};
const overlap = (a, b) => a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;

test('on a 360 px wide screen the windows leave the surfaces visible', async () => {
  await waitFrames(page, 3);
  const st = await page.evaluate(() => window.bcs.state());
  const w = await windows();
  assert.deepEqual(Object.keys(w).sort(), ['Scene', 'Topology', 'View']);
  const names = Object.keys(w);
  for (const n of names) {
    const r = w[n];
    assert.ok(r.x >= 0 && r.y >= 0 && r.x + r.w <= st.canvas.cssWidth + 0.5 && r.y + r.h <= st.canvas.cssHeight + 0.5,
              `${n} inside the canvas: ${JSON.stringify(r)}`);
    for (const m of names) if (m < n) assert.ok(!overlap(w[n], w[m]), `${n} and ${m} do not overlap`);
  }
  assert.ok(w.Topology.h < 150, `Topology shows its summary (${w.Topology.h} px high)`);
  // The free canvas (below Topology, above Scene) mostly shows the surfaces.
  const img = await canvasPixels(page, path.join(artifactsDir, 'small_screen.png'));
  const bg = st.background.map((c) => Math.round(255 * c));
  const free = { x: 0, y: Math.ceil(w.Topology.y + w.Topology.h), w: img.width, h: 0 };
  free.h = Math.floor(w.Scene.y) - free.y;
  assert.ok(free.h > 150, `free canvas ${free.h} px high`);
  const surface = countPixels(img, free, ([r, g, b]) => Math.max(Math.abs(r - bg[0]), Math.abs(g - bg[1]), Math.abs(b - bg[2])) > 30);
  assert.ok(surface / (free.w * free.h) > 0.15, `surfaces cover ${(100 * surface / (free.w * free.h)).toFixed(0)}% of the free canvas`);
});

test('widening the page lays the windows out for a wide canvas', async () => {
  await page.setViewportSize({ width: 1280, height: 720 });
  await waitFrames(page, 4);
  const st = await page.evaluate(() => window.bcs.state());
  const w = await windows();
  assert.ok(w.Scene.h > 200, `Scene is open (${w.Scene.h} px high)`);
  assert.ok(w.Topology.x > st.canvas.cssWidth / 2, 'Topology moved to the right');
  assert.ok(w.Topology.h > 150, 'Topology shows every line');
  assert.ok(!overlap(w.Scene, w.Topology) && !overlap(w.View, w.Topology));
});
