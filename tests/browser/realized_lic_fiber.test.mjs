// LIC, fibers and hover on a realized cover (issue 10): with the Laplacian connection and with
// tubes, LIC draws streaks of the lifted field pushed onto the realized faces (the cover's
// pixels gain local contrast well above the plain shading, and where the surface stays put
// the streaks change when the field does); a real click on a realized layer pins the whole
// fiber over the base point under it, N points drawn where the realization puts them (a
// pick at each point's pixel, from a side where it is in view, returns its cover face), and
// the hover shows that fiber too.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { waitFrames, canvasPixels, bridge, bridgeAsync, state, launchScenePage } from './harness.mjs';

let env, tab, page, initial;
const W = 900, H = 600;
const scene = () => page.evaluate(() => window.bcs.sceneState());
const TUBES = JSON.stringify({ schema: 1, preset: 'sphere-4', realization: { mode: 'colocated' } });

let shared;
before(async () => {
  shared = await launchScenePage({ width: W, height: H });
  ({ env, tab, page, initial } = shared);
});

after(async () => { await shared?.close(); });

// The scene `json` shown alone (no base) in realization `mode`, LIC off.
async function realized(json, mode) {
  const r = await bridgeAsync(page, 'loadSceneJson', json);
  assert.equal(r.error, undefined, r.error);
  await bridge(page, 'setArrangement', 'cover');
  await bridge(page, 'setLic', { on: false });
  const m = await bridgeAsync(page, 'setRealization', { mode });
  assert.equal(m.error, undefined, m.error);
  await waitFrames(page, 3);
  const s = await scene();
  assert.equal(s.realization.mode, mode);
  return s;
}

const luminance = (img, x, y) => {
  const i = (y * img.width + x) * 4;
  return 0.299 * img.data[i] + 0.587 * img.data[i + 1] + 0.114 * img.data[i + 2];
};

// Pixels of the drawn cover (away from the background colour), with their 4 neighbours too,
// so differences inside the mask never straddle a silhouette.
function coverMask(img) {
  const bg = img.at(2, 2);
  const on = new Uint8Array(img.width * img.height);
  for (let y = 0; y < img.height; ++y)
    for (let x = 0; x < img.width; ++x) {
      const p = img.at(x, y);
      on[y * img.width + x] = Math.max(Math.abs(p[0] - bg[0]), Math.abs(p[1] - bg[1]), Math.abs(p[2] - bg[2])) > 24 ? 1 : 0;
    }
  const inner = new Uint8Array(on.length);
  for (let y = 1; y < img.height - 1; ++y)
    for (let x = 1; x < img.width - 1; ++x) {
      const i = y * img.width + x;
      inner[i] = on[i] & on[i - 1] & on[i + 1] & on[i - img.width] & on[i + img.width];
    }
  return inner;
}

// Mean absolute luminance step to the right and downwards neighbours over the mask: smooth
// shading gives a few units, LIC streaks tens.
function localContrast(img, mask) {
  let sum = 0, n = 0;
  for (let y = 1; y < img.height - 1; ++y)
    for (let x = 1; x < img.width - 1; ++x) {
      if (!mask[y * img.width + x]) continue;
      const l = luminance(img, x, y);
      sum += Math.abs(luminance(img, x + 1, y) - l) + Math.abs(luminance(img, x, y + 1) - l);
      ++n;
    }
  return { contrast: sum / Math.max(n, 1), pixels: n };
}

async function licShot() {
  const r = await bridge(page, 'setLic', { on: true, animate: false, phase: 0 });
  assert.equal(r.error, undefined, r.error);
  await waitFrames(page, 3);
  const img = await canvasPixels(page);
  const lic = (await state(page)).lic;
  await bridge(page, 'setLic', { on: false });
  await waitFrames(page, 2);
  return { img, lic };
}

for (const [label, json, mode] of [['laplacian', null, 'laplacian'], ['tubes', TUBES, 'tubes']]) {
  test(`LIC draws streaks of the pushed-forward field on the ${label} realization`, async (t) => {
    const s = await realized(json ?? initial, mode);
    const plain = await canvasPixels(page);
    const { img, lic } = await licShot();
    assert.equal(lic.error, '', lic.error);
    const stations = s.realization.stations > 0 ? 1 : 0;  // tubes: the docking stations are a drawn surface of their own
    assert.equal(lic.shownFields, 1 + s.N + stations, 'the base, every realized layer and the stations have a field');
    const mask = coverMask(plain);
    const a = localContrast(plain, mask), b = localContrast(img, mask);
    t.diagnostic(`${label}: ${a.pixels} cover pixels, contrast ${a.contrast.toFixed(2)} shaded, ${b.contrast.toFixed(2)} with LIC`);
    assert.ok(a.pixels > 5000, `${label}: the cover covers ${a.pixels} pixels`);
    assert.ok(b.contrast > 3 * a.contrast, `${label}: LIC contrast ${b.contrast.toFixed(2)} vs shading ${a.contrast.toFixed(2)}`);
  });
}

test('the streaks on the realized cover change with the field where the surface stays put', async (t) => {
  const s0 = await realized(initial, 'laplacian');
  const plain0 = await canvasPixels(page);
  const lic0 = (await licShot()).img;
  const again = (await licShot()).img;  // nothing changed: the same streaks
  // Move the positive singularity elsewhere: the field turns round it.
  const plus = s0.singularities.find((x) => x.k > 0).vertex;
  const others = new Set(s0.singularities.map((x) => x.vertex));
  let moved = null;
  for (const to of [plus + 41, plus + 29, plus + 13, plus + 7]) {
    if (others.has(to)) continue;
    const r = await bridgeAsync(page, 'moveSingularity', plus, to);
    if (r.error === undefined && (await scene()).revision > s0.revision) { moved = to; break; }
  }
  assert.ok(moved !== null, 'a singularity moved');
  const sm = await scene();
  assert.equal(sm.realization.mode, 'laplacian');
  await waitFrames(page, 3);
  const plain1 = await canvasPixels(page);
  const lic1 = (await licShot()).img;
  // Pixels whose plain shading barely changed: the surface is (nearly) where it was there.
  const m0 = coverMask(plain0), m1 = coverMask(plain1);
  let still = 0, changed = 0, flicker = 0;
  for (let y = 1; y < H - 1; ++y)
    for (let x = 1; x < W - 1; ++x) {
      const i = y * W + x;
      if (!m0[i] || !m1[i] || Math.abs(luminance(plain0, x, y) - luminance(plain1, x, y)) > 3) continue;
      ++still;
      if (Math.abs(luminance(lic0, x, y) - luminance(lic1, x, y)) > 40) ++changed;
      if (Math.abs(luminance(lic0, x, y) - luminance(again, x, y)) > 40) ++flicker;
    }
  t.diagnostic(`moved to ${moved}: ${still} pixels kept their shading; the streaks changed on ${changed}, ${flicker} without a change`);
  assert.ok(still > 2000, `${still} cover pixels kept their shading`);
  assert.ok(changed / still > 0.02, `the streaks changed on ${(100 * changed / still).toFixed(1)}% of them`);
  assert.ok(changed > 20 * flicker, `${changed} changed pixels, ${flicker} without a field change`);
});

// A pixel of a realized layer near the middle of the canvas whose point is inside a face
// (not snapped to a vertex), found by hit tests.
async function layerPixel(N) {
  for (let r = 0; r < 260; r += 6)
    for (let k = 0; k < 16; ++k) {
      const x = Math.round(W / 2 + r * Math.cos(k * Math.PI / 8)), y = Math.round(H / 2 + r * Math.sin(k * Math.PI / 8));
      const hit = (await bridge(page, 'hitTest', x, y)).value;
      if (hit && hit.layer >= 1 && hit.layer <= N) return { x, y, hit };
    }
  return null;
}

// Whether the pick at the pixel of `world` returns cover face `coverFace` (F faces per
// layer), from the present camera or, failing that, from one of 26 sides round the point.
async function pickedThere(world, coverFace, F) {
  const saved = (await state(page)).camera;
  const tryNow = async () => {
    const p = (await bridge(page, 'project', world)).value;
    if (!(p.x >= 0 && p.x < W && p.y >= 0 && p.y < H)) return false;
    const part = (await bridge(page, 'partAt', p.x, p.y)).value;  // the realized cover face drawn there
    return part?.coverFace === coverFace;
  };
  let ok = await tryNow();
  for (let pitch = -60; pitch <= 60 && !ok; pitch += 30)
    for (let yaw = 0; yaw < 360 && !ok; yaw += pitch === -60 || pitch === 60 ? 120 : 45) {
      await bridge(page, 'setCamera', { yaw, pitch, target: world, distance: 0.6 * saved.distance });
      ok = await tryNow();
    }
  await bridge(page, 'setCamera', { yaw: (saved.yaw * 180) / Math.PI, pitch: (saved.pitch * 180) / Math.PI,
                                    distance: saved.distance, target: saved.target });
  return ok;
}

for (const [label, json, mode] of [['laplacian', null, 'laplacian'], ['tubes', TUBES, 'tubes']]) {
  test(`a click on a ${label} layer pins its whole fiber at the realized positions`, async () => {
    const s = await realized(json ?? initial, mode);
    const N = s.N, F = s.realization.coverFaces / N;
    await bridge(page, 'clearFiber');
    const at = await layerPixel(N);
    assert.ok(at, 'a realized layer is on the canvas');
    const box = await page.locator('#canvas').boundingBox();
    await page.mouse.click(box.x + at.x, box.y + at.y);
    await waitFrames(page, 3);
    const fb = (await scene()).fiber;
    assert.ok(fb, 'the click pinned a fiber');
    assert.equal(fb.from, 'realized');
    assert.equal(fb.points[0].layer, -1, 'the base point first');
    const lifts = fb.points.slice(1);
    if (fb.baseVertex < 0) assert.equal(fb.count, N, 'N points over a point inside a face');
    assert.equal(lifts.length, fb.count);
    if (fb.baseVertex < 0) assert.deepEqual(lifts.map((p) => p.layer), [...Array(N).keys()], 'one on each layer');
    const clicked = (await bridge(page, 'partAt', at.x, at.y)).value.coverFace;
    assert.ok(lifts.some((p) => p.coverFace === clicked), 'the clicked face carries one of them');
    for (const p of lifts) {
      assert.equal(p.coverFace % F, fb.baseFace, 'every point lies over the picked base face');
      if (fb.baseVertex < 0) assert.ok(await pickedThere(p.world, p.coverFace, F), `layer ${p.layer}'s point is on its drawn face`);
    }
  });
}

test('hovering a realized layer lights up the fiber under the pointer', async () => {
  const s = await realized(initial, 'laplacian');
  await bridge(page, 'clearFiber');
  const at = await layerPixel(s.N);
  assert.ok(at);
  const box = await page.locator('#canvas').boundingBox();
  await page.mouse.move(box.x + at.x - 3, box.y + at.y);
  await page.mouse.move(box.x + at.x, box.y + at.y);
  await page.waitForFunction(() => window.bcs.sceneState().hoverFiberCount > 0, null, { timeout: 10_000 });
  const h = await scene();
  assert.equal(h.hover.kind, 'part', 'the realized cover names its part');
  assert.equal(h.hover.part, 'layer');
  assert.equal(h.hover.layer, at.hit.layer);
  assert.ok(h.hoverFiberCount >= 1 && h.hoverFiberCount <= s.N, `the hover fiber has ${h.hoverFiberCount} points`);
  assert.equal(h.fiber, null, 'a hover pins nothing');
});
