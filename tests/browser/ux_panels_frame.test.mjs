// Issue 13, defects 1 and 2: the windows stay inside the canvas, and the picture stays out
// from under them. The app reports every ImGui window it drew (state().windows) and the part
// of the canvas the picture is framed in (state().viewArea); the positions checked come from
// the scene itself (bcs.project of bcs.baseVertexWorld / bcs.faceWorld), not from that area.
// Defect 1: with a second pair or the Eight sample, and Layers and "Cut graph and
// construction" open, no window extends past a 1280 x 800 canvas; on a 360 x 640 touch screen
// the Scene window opens upwards, inside the canvas. Defect 2: the + glyph is under no window,
// stacked layers are clear of Topology, and folding or moving a window moves the picture.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openScenePage, waitForReady, waitFrames, bridgeAsync } from './harness.mjs';

let env;

before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

const state = (page) => page.evaluate(() => window.bcs.state());
const panels = async (page) => (await state(page)).windows.filter((w) => w.kind === 'panel');
const byName = async (page) => Object.fromEntries((await panels(page)).map((w) => [w.name, w]));
const overlap = (a, b) => a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
const inside = (p, r) => p.x >= r.x && p.x <= r.x + r.w && p.y >= r.y && p.y <= r.y + r.h;
const centre = (r) => ({ x: r.x + r.w / 2, y: r.y + r.h / 2 });

// ImGui sizes a window from the previous frame's contents: draw until no window changes.
async function settle(page) {
  let last = '';
  for (let i = 0; i < 30; ++i) {
    await waitFrames(page, 2);
    const now = JSON.stringify((await state(page)).windows);
    if (now === last) return;
    last = now;
  }
  throw new Error('the windows did not settle in 60 frames');
}

// Waits, a frame at a time, until state() satisfies `ready(state, arg)` (tested here, not
// evaluated in the page: the page's CSP refuses code made from strings).
async function until(page, ready, arg) {
  for (let i = 0; i < 400; ++i) {
    const s = await page.evaluate(async () => { await window.bcs.waitFrames(1); return window.bcs.state(); });
    if (ready(s, arg)) return s;
  }
  throw new Error(`the app's state never satisfied ${ready}`);
}

async function assertAllInside(page, what) {
  const s = await state(page);
  const [W, H] = [s.canvas.cssWidth, s.canvas.cssHeight];
  assert.ok(s.windows.length >= 3, `${what}: the windows are listed`);
  const outside = s.windows.filter((w) => !(w.x >= 0 && w.y >= 0 && w.x + w.w <= W + 0.5 && w.y + w.h <= H + 0.5))
    .map((w) => `${w.name} (${w.kind}) at ${JSON.stringify([w.x, w.y, w.w, w.h])}`);
  assert.deepEqual(outside, [], `${what}: windows past the ${W} x ${H} canvas`);
}

// Opens one of the Scene window's collapsing headers by its label (pointer: 'mouse' | 'touch').
async function openHeader(page, label, pointer) {
  const c = (await page.evaluate(() => window.bcs.uiControls())).find((x) => x.window === 'Scene' && x.label === label);
  assert.ok(c, `the Scene window shows "${label}"`);
  const box = await page.locator('#canvas').boundingBox();
  const p = centre(c);
  if (pointer === 'touch') await page.touchscreen.tap(box.x + p.x, box.y + p.y);
  else await page.mouse.click(box.x + p.x, box.y + p.y);
  await settle(page);
}

// The fold arrow: at the left of the window's title bar.
const foldArrow = (w) => ({ x: w.x + 10, y: w.y + 9 });

const plusGlyph = async (page) => {
  const s = await page.evaluate(() => window.bcs.sceneState());
  const plus = s.singularities.find((x) => x.k > 0);
  return page.evaluate((v) => window.bcs.project(window.bcs.baseVertexWorld(v)), plus.vertex);
};

// The bounding box on the canvas of drawn surface `id`'s face centres.
const layerBox = (page, id) => page.evaluate((surface) => {
  const F = window.bcs.sceneState().coverBase.F;
  let [x0, y0, x1, y1] = [Infinity, Infinity, -Infinity, -Infinity];
  for (let f = 0; f < F; ++f) {
    const { x, y } = window.bcs.project(window.bcs.faceWorld(f, surface));
    x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y);
  }
  return { x: x0, y: y0, w: x1 - x0, h: y1 - y0 };
}, id);

test('at 1280 x 800 no window extends past the canvas, with a second pair or the Eight sample (defect 1)', async () => {
  const tab = await openScenePage(env, { width: 1280, height: 800 });
  const { page } = tab;
  try {
    const r = await bridgeAsync(page, 'addPair', 5, 400);
    assert.equal(r.error, undefined, r.error);
    await settle(page);
    await openHeader(page, 'Cut graph and construction', 'mouse');
    await openHeader(page, 'Layers', 'mouse');
    await assertAllInside(page, 'a second pair, Layers and construction open');
    const loaded = await bridgeAsync(page, 'loadSample', 'genus2_eight.off');
    assert.equal(loaded.error, undefined, loaded.error);
    await settle(page);
    await assertAllInside(page, 'the Eight sample, Layers and construction open');
    assert.deepEqual(tab.problems, []);
  } finally {
    await tab.close();
  }
});

test('on a 360 x 640 touch screen the Scene window opens upwards, inside the canvas (defect 1)', async () => {
  const context = await env.browser.newContext({ viewport: { width: 360, height: 640 }, hasTouch: true });
  const page = await context.newPage();
  try {
    await page.goto(`${env.baseUrl}?explore=1`);
    await waitForReady(page);
    await page.evaluate(() => window.bcs.sceneReady);
    await settle(page);
    let scene = (await byName(page)).Scene;
    assert.ok(scene.collapsed, 'the Scene window starts folded on a phone');
    const box = await page.locator('#canvas').boundingBox();
    const arrow = foldArrow(scene);
    await page.touchscreen.tap(box.x + arrow.x, box.y + arrow.y);
    await until(page, (s) => s.windows.some((w) => w.name === 'Scene' && !w.collapsed));
    await settle(page);
    scene = (await byName(page)).Scene;
    assert.ok(scene.h > 150, `the Scene window is open (${scene.h} px high)`);
    await assertAllInside(page, 'phone, Scene open');
    await openHeader(page, 'Cut graph and construction', 'touch');
    await openHeader(page, 'Layers', 'touch');
    await assertAllInside(page, 'phone, Layers and construction open');
  } finally {
    await context.close();
  }
});

test('the + glyph is under no window, stacked layers are clear of Topology (defect 2)', async () => {
  const tab = await openScenePage(env, { width: 1280, height: 800 });
  const { page } = tab;
  try {
    await settle(page);
    const glyph = await plusGlyph(page);
    for (const w of await panels(page))
      assert.ok(!inside(glyph, w), `the + glyph at ${JSON.stringify(glyph)} is not under ${w.name} ${JSON.stringify(w)}`);
    const r = await bridgeAsync(page, 'setRealization', { mode: 'stacked' });
    assert.equal(r.error, undefined, r.error);
    await settle(page);
    const topology = (await byName(page)).Topology;
    const N = (await page.evaluate(() => window.bcs.sceneState())).N;
    for (let id = 0; id <= N; ++id) {
      const b = await layerBox(page, id);
      assert.ok(!overlap(b, topology), `stacked surface ${id} ${JSON.stringify(b)} is clear of Topology ${JSON.stringify(topology)}`);
    }
    assert.deepEqual(tab.problems, []);
  } finally {
    await tab.close();
  }
});

test('folding or moving a window re-frames the picture (defect 2)', async () => {
  const tab = await openScenePage(env, { width: 1280, height: 800 });
  const { page } = tab;
  try {
    await settle(page);
    const box = await page.locator('#canvas').boundingBox();
    // Fold the Scene window: the picture takes the room it leaves.
    const before = (await state(page)).viewArea;
    const arrow = foldArrow((await byName(page)).Scene);
    await page.mouse.click(box.x + arrow.x, box.y + arrow.y);
    await until(page, (s, a) => s.windows.some((w) => w.name === 'Scene' && w.collapsed) && s.viewArea.w * s.viewArea.h > a, before.w * before.h);
    await settle(page);
    const folded = await state(page);
    for (const w of folded.windows.filter((x) => x.kind === 'panel'))
      assert.ok(!overlap(folded.viewArea, w), `the view area ${JSON.stringify(folded.viewArea)} is clear of ${w.name}`);
    const glyph = await plusGlyph(page);
    for (const w of await panels(page)) assert.ok(!inside(glyph, w), `folded: the + glyph is not under ${w.name}`);
    // Move Topology to the middle of the canvas, over the stacked layers: they move away.
    await bridgeAsync(page, 'setRealization', { mode: 'stacked' });
    await settle(page);
    const topology = (await byName(page)).Topology;
    const grab = { x: topology.x + topology.w / 2, y: topology.y + 9 };
    const to = { x: 640, y: 300 };
    await page.mouse.move(box.x + grab.x, box.y + grab.y);
    await page.mouse.down();
    for (let i = 1; i <= 8; ++i) {
      await page.mouse.move(box.x + grab.x + (to.x - grab.x) * i / 8, box.y + grab.y + (to.y - grab.y) * i / 8);
      await waitFrames(page, 1);
    }
    await page.mouse.up();
    await until(page, (s, x) => s.windows.some((w) => w.name === 'Topology' && Math.abs(w.x - x) > 100), topology.x);
    await settle(page);
    const moved = (await byName(page)).Topology;
    const N = (await page.evaluate(() => window.bcs.sceneState())).N;
    for (let id = 0; id <= N; ++id) {
      const b = await layerBox(page, id);
      assert.ok(!overlap(b, moved), `after the move, surface ${id} ${JSON.stringify(b)} is clear of Topology ${JSON.stringify(moved)}`);
    }
    assert.deepEqual(tab.problems, []);
  } finally {
    await tab.close();
  }
});
