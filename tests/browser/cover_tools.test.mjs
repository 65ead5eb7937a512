// The cover tools (issue 10, direct manipulation) with real mouse input: a docking station
// dragged in the screen's plane, a layer dragged with the "move layers" tool (stacked,
// laplacian, tubes), a tube re-routed by a stroke, handle triangles selected by clicks and a
// lasso and then moved with the Scene panel's slider. Each asserts what changed (by about the
// dragged amount, in the dragged direction), that the scene JSON carries it, and that one
// undo puts it back. Screen positions come from the app (stationScreen, coverFaceScreen,
// partAt); waits are on frames the app reports.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { waitForReady, waitFrames, bridge, bridgeAsync, canvasPixels, launchScenePage } from './harness.mjs';

let env, tab, page, initial;
const W = 1000, H = 760;
const scene = () => page.evaluate(() => window.bcs.sceneState());
const value = async (name, ...args) => {
  const r = await bridge(page, name, ...args);
  assert.equal(r.error, undefined, `${name}: ${r.error}`);
  return r.value;
};
const json = async () => JSON.parse(await value('sceneJson', false));
const tubesPreset = JSON.stringify({ schema: 1, preset: 'sphere-4', realization: { mode: 'tubes' } });

let shared;
before(async () => {
  shared = await launchScenePage({ width: W, height: H });
  ({ env, tab, page, initial } = shared);
});

after(async () => { await shared?.close(); });

async function fresh(text = initial, mode = null) {
  const r = await bridgeAsync(page, 'loadSceneJson', text);
  assert.equal(r.error, undefined, r.error);
  await bridge(page, 'setArrangement', 'cover');
  if (mode) {
    const m = await bridgeAsync(page, 'setRealization', { mode });
    assert.equal(m.error, undefined, m.error);
  }
  await waitFrames(page, 3);
}

// A canvas pixel where one of `faces` shows, with partAt agreeing that `want` is under it
// and that it is that very face (not one in front of or behind it): the faces' centroids on
// screen, tried spread over the list.
async function pixelOf(faces, want, margin = 40) {
  return page.evaluate(([fs, w, m]) => {
    const { cssWidth: width, cssHeight: height } = window.bcs.state().canvas;
    const step = Math.max(1, Math.floor(fs.length / 120));
    for (let k = 0; k < step; k += Math.max(1, Math.floor(step / 3)))
      for (let i = k; i < fs.length; i += step) {
        const s = window.bcs.coverFaceScreen(fs[i]);
        if (s.depth > 1 || s.x < m || s.y < m || s.x > width - m || s.y > height - m) continue;
        const p = window.bcs.partAt(s.x, s.y);
        if (p && p.coverFace === fs[i] && p.part === w.part && (w.layer === undefined || p.layer === w.layer) &&
            (w.component === undefined || p.component === w.component))
          return { x: s.x, y: s.y, face: fs[i], hit: p };
      }
    return null;
  }, [faces, want, margin]);
}

// A real mouse drag from `from` through `path` (canvas CSS pixels), a frame drawn after each move.
async function drag(from, path) {
  const box = await page.locator('#canvas').boundingBox();
  await page.mouse.move(box.x + from.x, box.y + from.y);
  await waitFrames(page, 1);
  await page.mouse.down();
  await waitFrames(page, 1);
  for (const p of path) {
    await page.mouse.move(box.x + p.x, box.y + p.y);
    await waitFrames(page, 1);
  }
  await page.mouse.up();
  await waitFrames(page, 3);
}
const line = (from, d, steps = 8) => Array.from({ length: steps }, (_, i) => ({ x: from.x + d.x * (i + 1) / steps, y: from.y + d.y * (i + 1) / steps }));
const near = (a, b, tol, what) => assert.ok(Math.hypot(a.x - b.x, a.y - b.y) <= tol,
  `${what}: (${a.x.toFixed(1)}, ${a.y.toFixed(1)}) is not within ${tol} px of (${b.x.toFixed(1)}, ${b.y.toFixed(1)})`);
const sameVec = (a, b, tol, what) => a.forEach((x, i) => assert.ok(Math.abs(x - b[i]) <= tol, `${what}: ${a} != ${b}`));

test('a docking station dragged on screen moves in the screen plane, its tubes follow live, one undo step', async () => {
  await fresh(tubesPreset);
  const s0 = await scene();
  assert.equal(s0.realization.mode, 'tubes');
  const station0 = (await value('realizationParts')).stations[0];
  let at = await value('stationScreen', 0);
  let hit = await value('partAt', at.x, at.y);
  if (!(hit && hit.part === 'station' && hit.component === 0))
    at = await pixelOf(await value('partFaces', 'station', { component: 0 }), { part: 'station', component: 0 });
  assert.ok(at, 'station 0 shows on the canvas');
  const centre = await value('stationScreen', 0);
  const d = { x: -30, y: 18 };  // a place its tubes can follow as they are: farther, the router may stop it short (docs/realization.md)
  await drag(at, line(at, d));
  const s1 = await scene();
  assert.equal(s1.partDrag.kind, 'station');
  assert.equal(s1.partDrag.active, false);
  assert.ok(s1.partDrag.moves >= 2, `the tubes followed the pointer live (${s1.partDrag.moves} moves)`);
  console.log(`station drag (${s1.realization.coverFaces} cover faces): ${s1.partDrag.moves} moves, mean ${s1.partDrag.meanMoveMs.toFixed(1)} ms, ` +
              `max ${s1.partDrag.maxMoveMs.toFixed(1)} ms per move (re-place + upload)`);
  near(await value('stationScreen', 0), { x: centre.x + d.x, y: centre.y + d.y }, 2, 'the station centre followed the pointer');
  const station1 = (await value('realizationParts')).stations[0];
  assert.ok(Math.hypot(...station1.map((x, i) => x - station0[i])) > 1e-3, 'the station moved in the world');
  sameVec((await json()).realization.tubes.layout.stations[0].t, station1, 1e-9, 'the scene JSON carries the new place');
  await waitFrames(page, 3);
  const measured = await scene();
  assert.equal(measured.realization.measured, true, 'measured once let go');
  assert.equal(measured.realization.genus, s0.realization.genus);
  assert.equal(measured.realization.ok, true);
  await bridge(page, 'undo');
  sameVec((await value('realizationParts')).stations[0], station0, 1e-9, 'one undo puts the station back');
});

// Layer 0's placement as the scene JSON has it: its layer transform, for tubes its place in the tube layout.
async function layerPlacement(mode) {
  const r = (await json()).realization;
  const t = mode === 'tubes' ? r.tubes?.layout?.layers?.[0] : r.transforms?.[0];
  return t ? t.t : [0, 0, 0];
}

for (const mode of ['stacked', 'laplacian', 'tubes']) {
  test(`a layer dragged with the "move layers" tool (${mode}) moves by the dragged amount, one undo step`, async () => {
    await fresh(mode === 'tubes' ? tubesPreset : initial, mode === 'tubes' ? null : mode);
    await value('setTool', 'moveLayers');
    const before = await layerPlacement(mode);
    const at = await pixelOf(await value('partFaces', 'layer', { layer: 0 }), { part: 'layer', layer: 0 });
    assert.ok(at, 'layer 0 shows on the canvas');
    const d = { x: 55, y: 35 };
    await drag(at, line(at, d));
    const s = await scene();
    assert.equal(s.partDrag.kind, 'layer');
    assert.ok(s.partDrag.moves >= 1);
    console.log(`layer drag (${mode}): ${s.partDrag.moves} moves, mean ${s.partDrag.meanMoveMs.toFixed(1)} ms per move`);
    const moved = await value('coverFaceScreen', at.face);
    const shift = { x: moved.x - at.x, y: moved.y - at.y };
    if (mode === 'laplacian') {  // a smoothed face follows its layer only partly
      const along = (shift.x * d.x + shift.y * d.y) / (d.x * d.x + d.y * d.y);
      assert.ok(along > 0.3 && along < 1.1, `the grabbed face moved along the drag (${along.toFixed(2)} of it)`);
    } else {
      near(moved, { x: at.x + d.x, y: at.y + d.y }, 3, 'the grabbed face followed the pointer');
    }
    const placed = await layerPlacement(mode);
    assert.ok(Math.hypot(...placed.map((x, i) => x - before[i])) > 1e-3, 'the layer translate changed (scene JSON)');
    await bridge(page, 'undo');
    sameVec(await layerPlacement(mode), before, 1e-9, 'one undo puts the layer back');
    near(await value('coverFaceScreen', at.face), at, 0.5, 'and the face with it');
    await value('setTool', 'fibers');
  });
}

// Distance from p to the polyline through `pts`.
function toPolyline(p, pts) {
  let best = Infinity;
  for (let i = 1; i < pts.length; ++i) {
    const a = pts[i - 1], b = pts[i], ab = { x: b.x - a.x, y: b.y - a.y };
    const t = Math.max(0, Math.min(1, ((p.x - a.x) * ab.x + (p.y - a.y) * ab.y) / (ab.x * ab.x + ab.y * ab.y || 1)));
    best = Math.min(best, Math.hypot(a.x + t * ab.x - p.x, a.y + t * ab.y - p.y));
  }
  return best;
}

test('a tube re-routed by a stroke on screen: its via points follow the stroke, the topology holds, one undo step', async () => {
  await fresh(tubesPreset);
  await value('setTool', 'rerouteTube');
  const N = (await scene()).N;
  const at = await pixelOf(await value('partFaces', 'tube', { component: 0, layer: 0 }), { part: 'tube', component: 0, layer: 0 });
  assert.ok(at, 'tube (0, 0) shows on the canvas');
  const index = at.hit.component * N + at.hit.layer;
  const via0 = (await value('realizationParts')).tubes[index].via;
  // An arc away from the tube and back.
  const stroke = Array.from({ length: 16 }, (_, i) => {
    const t = (i + 1) / 16;
    return { x: at.x + 120 * t, y: at.y - 90 * Math.sin(Math.PI * t) };
  });
  await drag(at, stroke);
  const parts = await value('realizationParts');
  const via1 = parts.tubes[index].via;
  assert.ok(via1.length >= 2, `the stroke became via points (${via1.length})`);
  assert.notDeepEqual(via1, via0);
  // Each via point shows on the stroke (filtered: smoothed and resampled, so near it, not on it).
  const drawn = [at, ...stroke];
  for (const v of via1) {
    const s = await value('project', v);
    assert.ok(toPolyline(s, drawn) < 20, `via point (${s.x.toFixed(0)}, ${s.y.toFixed(0)}) lies on the stroke`);
  }
  await waitFrames(page, 3);
  const s = await scene();
  assert.equal(s.realization.measured, true);
  assert.equal(s.realization.ok, true, 'the realized cover passes the topology check');
  assert.equal(s.realization.genus, 1);
  assert.equal(s.realization.chi, s.cover.chi);
  assert.deepEqual((await json()).realization.tubes.layout.tubes[index].via, via1, 'the scene JSON carries the path');
  await bridge(page, 'undo');
  assert.deepEqual((await value('realizationParts')).tubes[index].via, via0, 'one undo puts the tube back');
  await value('setTool', 'fibers');
});

test('handle triangles selected by clicks and a lasso, made a handle and moved with the Scene slider', async () => {
  await fresh(initial, 'laplacian');
  await value('setTool', 'selectHandles');
  const faces = await value('partFaces', 'layer', { layer: 0 });
  const a = await pixelOf(faces, { part: 'layer', layer: 0 });
  const b = await pixelOf(faces.slice(Math.floor(faces.length / 2)), { part: 'layer', layer: 0 });
  assert.ok(a && b && a.hit.coverFace !== b.hit.coverFace, 'two faces of layer 0 show');
  const box = await page.locator('#canvas').boundingBox();
  const click = async (p) => { await page.mouse.click(box.x + p.x, box.y + p.y); await waitFrames(page, 2); };
  await click(a);
  await click(b);
  const clicked = [a.hit.coverFace, b.hit.coverFace].sort((x, y) => x - y);
  assert.deepEqual((await scene()).handleSelection, clicked, 'a click adds the face under it');
  await click(a);
  assert.deepEqual((await scene()).handleSelection, [b.hit.coverFace], 'a second click removes it');
  await value('clearHandleSelection');
  // A lasso: a square round point a.
  const r = 30;
  const corners = [[-1, -1], [1, -1], [1, 1], [-1, 1], [-1, -1]].map(([u, v]) => ({ x: a.x + u * r, y: a.y + v * r }));
  const lasso = corners.slice(1).flatMap((p, i) => line(corners[i], { x: p.x - corners[i].x, y: p.y - corners[i].y }, 4));
  await drag(corners[0], lasso);
  const selected = (await scene()).handleSelection;
  const expected = await page.evaluate(([cx, cy, rr]) => {
    const out = [];
    const n = window.bcs.sceneState().realization.coverFaces;
    for (let f = 0; f < n; ++f) {
      const s = window.bcs.coverFaceScreen(f);
      if (s.depth <= 1 && Math.abs(s.x - cx) < rr && Math.abs(s.y - cy) < rr) out.push(f);
    }
    return out;
  }, [a.x, a.y, r]);
  assert.ok(expected.length >= 2, `the lasso holds faces (${expected.length})`);
  // Centroids within a pixel of the lasso's sides may fall either way (the stroke is sampled).
  const borderline = await page.evaluate(([fs, cx, cy, rr]) => fs.filter((f) => {
    const s = window.bcs.coverFaceScreen(f);
    return Math.abs(Math.abs(s.x - cx) - rr) < 1.5 || Math.abs(Math.abs(s.y - cy) - rr) < 1.5;
  }), [[...new Set([...selected, ...expected])], a.x, a.y, r]);
  const strip = (xs) => xs.filter((f) => !borderline.includes(f));
  assert.deepEqual(strip(selected), strip(expected), 'the lasso selects the faces whose centroids project inside it');
  // The selection becomes a handle; the Scene panel's slider moves it (one undo step).
  const made = await bridgeAsync(page, 'makeHandle');
  assert.equal(made.error, undefined, made.error);
  let s = await scene();
  assert.deepEqual(s.deformation.handles, [selected]);
  assert.deepEqual(s.handleSelection, []);
  const face = selected[Math.floor(selected.length / 2)];
  await bridge(page, 'setPanelsVisible', true);
  await waitFrames(page, 3);
  let items = await value('uiItems');
  assert.ok(items['Cover tools'], 'the Scene panel has the cover tools');
  // The Scene window sits at the bottom and grows downwards as sections open: drag it up by
  // its title bar first, as a user would.
  const win = items['window:Scene'];
  await page.mouse.move(box.x + win.x + 120, box.y + win.y + 8);
  await waitFrames(page, 2);
  await page.mouse.down();
  await waitFrames(page, 2);
  await page.mouse.move(box.x + win.x + 120, box.y + 40, { steps: 4 });
  await waitFrames(page, 2);
  await page.mouse.up();
  await waitFrames(page, 3);
  items = await value('uiItems');
  await page.mouse.click(box.x + items['Cover tools'].x + 20, box.y + items['Cover tools'].y + items['Cover tools'].h / 2);
  await waitFrames(page, 3);
  items = await value('uiItems');
  // Where the handle is drawn now, with the windows open (the picture is framed beside them).
  const rest = await value('coverFaceScreen', face);
  const slider = items['handle move'];
  assert.ok(slider && slider.y + slider.h < H, `the handle slider is drawn on the canvas (${JSON.stringify(slider)})`);
  const x0 = box.x + slider.x + slider.w / 6, y0 = box.y + slider.y + slider.h / 2;  // the x component, at 0
  await page.mouse.move(x0, y0);
  await waitFrames(page, 2);
  await page.mouse.down();
  await waitFrames(page, 2);
  for (let i = 1; i <= 5; ++i) {
    await page.mouse.move(x0 + 6 * i, y0);
    await waitFrames(page, 2);
  }
  await page.mouse.up();
  await waitFrames(page, 3);
  s = await scene();
  const tx = s.deformation.motions[0].translate[0];
  assert.ok(tx > 0, `the slider moved the handle along +x (${tx})`);
  const moved = await value('coverFaceScreen', face);
  assert.ok(Math.hypot(moved.x - rest.x, moved.y - rest.y) > 2, 'the handle triangles moved on screen');
  await bridge(page, 'undo');
  s = await scene();
  assert.deepEqual(s.deformation.motions[0].translate, [0, 0, 0], 'one undo puts the handle back');
  near(await value('coverFaceScreen', face), rest, 0.5, 'and its triangles');
  await bridge(page, 'setPanelsVisible', false);
  await value('setTool', 'fibers');
});

// Hue angle of an sRGB pixel (degrees), and its chroma (max - min channel).
const chroma = ([r, g, b]) => Math.max(r, g, b) - Math.min(r, g, b);
const hue = ([r, g, b]) => (Math.atan2(Math.sqrt(3) * (g - b), 2 * r - g - b) * 180 / Math.PI + 360) % 360;
const hueGap = (a, b) => Math.min(Math.abs(a - b), 360 - Math.abs(a - b));

test('tubes take their layer\'s colour, docking stations a neutral one', async () => {
  await fresh(tubesPreset);
  const N = (await scene()).N;
  const img = await canvasPixels(page);
  const px = (p) => img.at(Math.round(p.x), Math.round(p.y));
  const station = await pixelOf(await value('partFaces', 'station', { component: 0 }), { part: 'station', component: 0 });
  assert.ok(station, 'a station shows');
  assert.ok(chroma(px(station)) < 30, `the station is grey (${px(station)})`);
  const layerHue = [];
  for (let l = 0; l < N; ++l) {
    const at = await pixelOf(await value('partFaces', 'layer', { layer: l }), { part: 'layer', layer: l });
    assert.ok(at && chroma(px(at)) > 30, `layer ${l} shows in colour`);
    layerHue.push(hue(px(at)));
  }
  for (let l = 0; l < N; ++l) {
    const tube = await pixelOf(await value('partFaces', 'tube', { layer: l }), { part: 'tube', layer: l });
    assert.ok(tube, `a tube of layer ${l} shows`);
    const h = hue(px(tube));
    const nearest = layerHue.reduce((best, x, i) => (hueGap(h, x) < hueGap(h, layerHue[best]) ? i : best), 0);
    assert.equal(nearest, l, `tube of layer ${l} has its layer's colour (hue ${h.toFixed(0)} vs ${layerHue.map((x) => x.toFixed(0))})`);
  }
});

// A Laplacian-connected cover with one handle, a face of layer 0 seen on screen (`a`), and
// its gizmo (`g`) with the select handles tool.
async function oneHandle() {
  await fresh(initial, 'laplacian');
  await value('setTool', 'selectHandles');
  const faces = await value('partFaces', 'layer', { layer: 0 });
  const a = await pixelOf(faces, { part: 'layer', layer: 0 }, 150);
  assert.ok(a, 'a face of layer 0 shows');
  await value('selectHandleFaces', [a.face]);
  const made = await bridgeAsync(page, 'makeHandle');
  assert.equal(made.error, undefined, made.error);
  await waitFrames(page, 3);
  const g = await value('gizmoScreen');
  assert.ok(g, 'the gizmo shows with the select handles tool');
  return { a, g };
}

test('the handle gizmo: dragging an arrow translates the handle along its axis by the dragged amount, one undo step', async () => {
  const { a, g } = await oneHandle();
  // The arrow with the longest screen extent (x, y or z), pressed near its tip.
  const ext = g.tips.map((t) => Math.hypot(t.x - g.centre.x, t.y - g.centre.y));
  const axis = ext.indexOf(Math.max(...ext));
  const tip = g.tips[axis], dir = { x: (tip.x - g.centre.x) / ext[axis], y: (tip.y - g.centre.y) / ext[axis] };
  const from = { x: g.centre.x + 0.8 * (tip.x - g.centre.x), y: g.centre.y + 0.8 * (tip.y - g.centre.y) };
  const pixels = 40;
  await drag(from, line(from, { x: pixels * dir.x, y: pixels * dir.y }));
  const s = await scene();
  assert.equal(s.partDrag.kind, 'handle');
  const t = s.deformation.motions[0].translate;
  const expected = pixels / ext[axis] * g.length;
  assert.ok(Math.abs(t[axis] - expected) < 0.05 * expected, `moved ${t[axis].toFixed(4)} along axis ${axis}, dragged ${expected.toFixed(4)}`);
  t.forEach((x, i) => { if (i !== axis) assert.equal(x, 0, 'only along the arrow'); });
  console.log(`handle gizmo drag: ${s.partDrag.moves} moves, mean ${s.partDrag.meanMoveMs.toFixed(1)} ms per move`);
  const moved = await value('coverFaceScreen', a.face);
  assert.ok(Math.hypot(moved.x - a.x, moved.y - a.y) > 10, 'the handle triangle moved on screen');
  await bridge(page, 'undo');
  assert.deepEqual((await scene()).deformation.motions[0].translate, [0, 0, 0], 'one undo puts the handle back');
  await value('setTool', 'fibers');
});

// R = Rz Ry Rx of a rotation in degrees about x, y, z (core/realize/layer_transform.h).
function rotationOf([x, y, z]) {
  const r = (d) => d * Math.PI / 180;
  const [cx, sx, cy, sy, cz, sz] = [Math.cos(r(x)), Math.sin(r(x)), Math.cos(r(y)), Math.sin(r(y)), Math.cos(r(z)), Math.sin(r(z))];
  const mul = (a, b) => a.map((row) => [0, 1, 2].map((j) => row.reduce((acc, v, k) => acc + v * b[k][j], 0)));
  return mul(mul([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]], [[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]]), [[1, 0, 0], [0, cx, -sx], [0, sx, cx]]);
}

test('the handle gizmo: dragging a ring a quarter round turns the handle a quarter turn about its axis, one undo step', async () => {
  const { g } = await oneHandle();
  assert.equal(g.rings.length, 3, 'three rings');
  // The ring seen most face-on (the largest area on screen).
  const area = (ring) => Math.abs(ring.reduce((acc, p, i) => { const q = ring[(i + 1) % ring.length]; return acc + (p.x - g.centre.x) * (q.y - g.centre.y) - (q.x - g.centre.x) * (p.y - g.centre.y); }, 0) / 2);
  const areas = g.rings.map(area);
  const axis = areas.indexOf(Math.max(...areas));
  const ring = g.rings[axis];
  // From 45 to 135 degrees round the ring (16 points a turn), in small steps along its chords;
  // the ring at 0 degrees crosses the next axis's arrow, which a press there would take.
  const path = [];
  for (let i = 2; i < 6; ++i) path.push(...line(ring[i], { x: ring[i + 1].x - ring[i].x, y: ring[i + 1].y - ring[i].y }, 4));
  await drag(ring[2], path);
  const s = await scene();
  assert.equal(s.partDrag.kind, 'handle');
  const m = s.deformation.motions[0];
  sameVec(m.translate, [0, 0, 0], 1e-9, 'a turn does not move the handle\'s centre');
  const R = rotationOf(m.rotate);
  const c = Math.cos(Math.PI / 2), sn = Math.sin(Math.PI / 2);
  const want = [[[1, 0, 0], [0, c, -sn], [0, sn, c]], [[c, 0, sn], [0, 1, 0], [-sn, 0, c]], [[c, -sn, 0], [sn, c, 0], [0, 0, 1]]][axis];
  const err = Math.max(...R.flatMap((row, i) => row.map((v, j) => Math.abs(v - want[i][j]))));
  assert.ok(err < 0.07, `a quarter turn about axis ${axis}: rotate ${m.rotate.map((x) => x.toFixed(1))}, largest entry error ${err.toFixed(3)}`);
  await bridge(page, 'undo');
  sameVec((await scene()).deformation.motions[0].rotate, [0, 0, 0], 1e-9, 'one undo turns the handle back');
  await value('setTool', 'fibers');
});

test('hovering a realized cover names the part under the mouse and what a press there does', async () => {
  await fresh(tubesPreset);
  // The station holds ramification points, whose glyphs a hover would find first: hide them.
  await value('setSceneOverlay', { glyphs: false });
  const box = await page.locator('#canvas').boundingBox();
  const at = await pixelOf(await value('partFaces', 'station', { component: 0 }), { part: 'station', component: 0 });
  assert.ok(at, 'station 0 shows');
  await page.mouse.move(box.x + at.x + 1, box.y + at.y);
  await page.mouse.move(box.x + at.x, box.y + at.y);
  await waitFrames(page, 3);
  let h = (await scene()).hover;
  assert.equal(h?.kind, 'part');
  assert.equal(h.part, 'station');
  assert.equal(h.component, 0);
  assert.match(h.text, /docking station 0/);
  assert.match(h.text, /drag to move this station/);
  await value('setTool', 'rerouteTube');
  const tube = await pixelOf(await value('partFaces', 'tube', { layer: 1 }), { part: 'tube', layer: 1 });
  assert.ok(tube, 'a tube of layer 1 shows');
  await page.mouse.move(box.x + tube.x, box.y + tube.y);
  await waitFrames(page, 3);
  h = (await scene()).hover;
  assert.equal(h?.part, 'tube');
  assert.match(h.text, new RegExp(`tube from layer 1 to docking station ${tube.hit.component}`));
  assert.match(h.text, /press and draw/);
  await page.mouse.move(box.x + 2, box.y + 2);
  await value('setTool', 'fibers');
  await value('setSceneOverlay', { glyphs: true });
});

test('touch: a finger drags a docking station (one undo step); a cancelled touch leaves none', async () => {
  const ctx = await env.browser.newContext({ viewport: { width: W, height: H }, hasTouch: true });
  const mousePage = page;
  try {
    page = await ctx.newPage();  // the helpers above act on `page`: this touch page for this test
    await page.goto(`${env.baseUrl}?explore=1`);
    await waitForReady(page);
    await page.evaluate(() => window.bcs.sceneReady);
    await bridge(page, 'setPanelsVisible', false);
    await fresh(tubesPreset);
    const station0 = (await value('realizationParts')).stations[0];
    const at = await pixelOf(await value('partFaces', 'station', { component: 0 }), { part: 'station', component: 0 });
    assert.ok(at, 'station 0 shows');
    const centre = await value('stationScreen', 0);
    const cdp = await ctx.newCDPSession(page);
    const box = await page.locator('#canvas').boundingBox();
    const touch = (type, x, y) => cdp.send('Input.dispatchTouchEvent', { type, touchPoints: type === 'touchEnd' ? [] : [{ x: box.x + x, y: box.y + y, id: 1 }] });
    const d = { x: -25, y: 20 };  // as above: a place its tubes can follow
    await touch('touchStart', at.x, at.y);
    await waitFrames(page, 1);
    for (const p of line(at, d, 6)) {
      await touch('touchMove', p.x, p.y);
      await waitFrames(page, 1);
    }
    await touch('touchEnd');
    await waitFrames(page, 3);
    const s = await scene();
    assert.equal(s.partDrag.kind, 'station');
    assert.ok(s.partDrag.moves >= 2, `moved live (${s.partDrag.moves} moves)`);
    near(await value('stationScreen', 0), { x: centre.x + d.x, y: centre.y + d.y }, 2, 'the station followed the finger');
    await bridge(page, 'undo');
    sameVec((await value('realizationParts')).stations[0], station0, 1e-9, 'one undo puts it back');
    // A touch the browser cancels mid-drag (a system gesture, an incoming call) puts the station
    // back and leaves no undo step that would change nothing.
    const undoBefore = (await scene()).canUndo;
    await touch('touchStart', at.x, at.y);
    await waitFrames(page, 1);
    for (const p of line(at, d, 4)) {
      await touch('touchMove', p.x, p.y);
      await waitFrames(page, 1);
    }
    assert.ok((await value('stationScreen', 0)).x < centre.x - 10, 'the station moved before the cancel');
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchCancel', touchPoints: [] });
    await waitFrames(page, 3);
    sameVec((await value('realizationParts')).stations[0], station0, 1e-9, 'a cancelled drag puts the station back');
    assert.equal((await scene()).canUndo, undoBefore, 'and makes no undo step');
  } finally {
    page = mousePage;
    await ctx.close();
  }
});
