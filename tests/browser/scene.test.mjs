// The core's Scene in the app (issue 6): the default scene's topology panel numbers are the
// core's report (checked against `bcs cover --json` on the same surface and singularities),
// cover layers show in their palette colours, clicking a base point lights up its N
// preimages (gcd(k, N) at a singularity), dragging a singularity with the real mouse moves it
// and keeps Poincare-Hopf, undo/redo (buttons of the bridge and Ctrl-Z / Ctrl-Y), a scene
// link round-trips, and a malformed mesh file or link shows one line and keeps the scene.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { execFileSync } from 'node:child_process';
import { launch, openPage, waitForReady, waitFrames, canvasPixels, countPixels, artifactsDir, root } from './harness.mjs';

let env, tab, page, initial;
const W = 900, H = 600;
const PALETTE = [[0.902, 0.624, 0.0], [0.337, 0.706, 0.914], [0.0, 0.62, 0.451], [0.941, 0.894, 0.259]];

const scene = (p = page) => p.evaluate(() => window.bcs.sceneState());
const run = (name, ...args) => page.evaluate(async ([n, a]) => {
  try { return { value: await window.bcs[n](...a) }; } catch (e) { return { error: e.message }; }
}, [name, args]);

async function openScene(pagePath = '?explore=1') {
  const t = await openPage(env, { pagePath, viewport: { width: W, height: H } });
  await waitForReady(t.page);
  await t.page.evaluate(() => window.bcs.sceneReady);
  return t;
}

// Canvas CSS position of a world point and the canvas's page offset.
async function screenOf(world, p = page) {
  const q = await p.evaluate((w) => window.bcs.project(w), world);
  const box = await p.locator('#canvas').boundingBox();
  return { x: box.x + q.x, y: box.y + q.y, cx: q.x, cy: q.y, depth: q.depth };
}

before(async () => {
  env = await launch();
  tab = await openScene();
  page = tab.page;
  initial = await page.evaluate(() => window.bcs.sceneJson(false));
});

// Each test starts from the default scene (a failed test leaves nothing behind).
async function fresh() {
  await page.evaluate((j) => window.bcs.loadSceneJson(j), initial);
  await run('clearFiber');
  await run('setPanelsVisible', false);
  await waitFrames(page, 2);
}

after(async () => {
  await tab?.close();
  await env?.close();
});

test('the default scene: torus, N = 2, a +- pair, a verified genus-2 cover in the topology numbers', async () => {
  const s = await scene();
  assert.equal(s.visible, true);
  assert.equal(s.N, 2);
  assert.equal(s.coverBase.chi, 0);
  assert.equal(s.coverBase.V - s.coverBase.E + s.coverBase.F, s.coverBase.chi);
  assert.deepEqual(s.singularities.map((x) => x.k).sort(), [-1, 1]);
  assert.equal(s.cover.chi, -2);
  assert.equal(s.cover.genus, 2);
  assert.equal(s.cover.components, 1);
  assert.equal(s.cover.V - s.cover.E + s.cover.F, s.cover.chi);
  assert.equal(s.cover.F, s.N * s.coverBase.F, 'N faces over every base face');
  assert.deepEqual(s.cover.riemannHurwitz, { lhs: -2, rhs: -2, holds: true });
  for (const [name, ok] of Object.entries(s.cover.checks)) assert.equal(ok, true, `check ${name}`);
  assert.equal(s.poincareHopf.sumK, s.poincareHopf.Nchi);
  assert.equal(s.canUndo, false);
  const ui = await page.evaluate(() => window.bcs.uiItems());
  assert.ok(ui.Topology && ui.Topology.w > 100, 'the Topology window is drawn');
});

test('the topology numbers equal what `bcs cover --json` reports for the same scene', { skip: !fs.existsSync(path.join(root, 'build/native/cli/bcs')) && 'build/native/cli/bcs is not built' }, async () => {
  const s = await scene();
  const bcs = path.join(root, 'build/native/cli/bcs');
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'bcs-scene-'));
  execFileSync(bcs, ['primitive', 'torus', '--faces', String(s.mesh.faces), '--out', path.join(dir, 't.obj')]);
  const sing = s.singularities.map((x) => `${x.vertex}:${x.k}`).join(',');
  const out = execFileSync(bcs, ['cover', path.join(dir, 't.obj'), '--n', String(s.N), '--singularities', sing,
    '--json', '--out', path.join(dir, 'c.obj')]).toString();
  const r = JSON.parse(out);
  assert.equal(s.cover.V, r.cover_vertices);
  assert.equal(s.cover.E, r.cover_edges);
  assert.equal(s.cover.F, r.cover_faces);
  assert.equal(s.cover.chi, r.chi_cover);
  assert.equal(s.cover.components, r.components);
  assert.deepEqual(s.cover.componentsGenus, r.components_genus);
  assert.deepEqual(s.cover.riemannHurwitz, r.riemann_hurwitz);
  assert.equal(s.coverBase.chi, r.chi_base);
});

test('stacked cover layers show in N distinct palette colours', async () => {
  await fresh();
  await run('setPanelsVisible', false);
  await run('setN', 3);
  await run('setArrangement', 'cover');
  await run('setRealization', { mode: 'stacked', explode: 0 });
  await waitFrames(page, 3);
  const s = await scene();
  assert.equal(s.N, 3);
  assert.equal(s.cover.checks.riemannHurwitz, true);
  const img = await canvasPixels(page, path.join(artifactsDir, 'scene_stacked.png'));
  // Shading changes brightness, not hue: classify saturated pixels by hue.
  const hue = ([r, g, b]) => {
    const mx = Math.max(r, g, b), mn = Math.min(r, g, b), d = mx - mn;
    if (mx <= 0 || d / mx < 0.35) return null;
    const h = mx === r ? ((g - b) / d) % 6 : mx === g ? (b - r) / d + 2 : (r - g) / d + 4;
    return (h * 60 + 360) % 360;
  };
  const targets = PALETTE.slice(0, 3).map((c) => hue(c));
  const counts = [0, 0, 0];
  for (let y = 0; y < img.height; y += 2) for (let x = 0; x < img.width; x += 2) {
    const h = hue(img.at(x, y).slice(0, 3));
    if (h === null) continue;
    targets.forEach((t, i) => { if (Math.min(Math.abs(h - t), 360 - Math.abs(h - t)) < 10) counts[i] += 1; });
  }
  for (let i = 0; i < 3; ++i) assert.ok(counts[i] > 150, `layer ${i} colour covers pixels: ${counts}`);
});

test('clicking a base point lights up exactly N preimages, a singular vertex gcd(k, N)', async () => {
  await fresh();
  await run('setPanelsVisible', false);
  await run('setN', 4);
  await run('resetCamera');
  await waitFrames(page, 2);
  let s = await scene();
  // A base face away from the singularities: its centroid, clicked with the real mouse.
  const far = await page.evaluate(() => {
    const st = window.bcs.sceneState();
    const glyphs = st.singularities.map((x) => window.bcs.project(window.bcs.baseVertexWorld(x.vertex)));
    for (let f = 0; f < st.coverBase.F; f += 37) {
      const w = window.bcs.faceWorld(f);
      const q = window.bcs.project(w);
      const clear = glyphs.every((g) => Math.hypot(g.x - q.x, g.y - q.y) > 30);
      if (clear && q.depth < 1 && q.x > 40 && q.y > 40 && q.x < 600 && q.y < 560) {
        const r = window.bcs.pick(q.x, q.y);
        if (r && r.layer === 0 && r.face === f) return { f, w };
      }
    }
    return null;
  });
  assert.ok(far, 'a visible base face');
  const at = await screenOf(far.w);
  await page.mouse.click(at.x, at.y);
  await waitFrames(page, 2);
  s = await scene();
  assert.equal(s.fiber.from, 'base');
  assert.equal(s.fiber.baseVertex, -1, 'the click was inside the face, away from its corners');
  {
    assert.equal(s.fiber.points.length, 4, 'N = 4 preimages');
    assert.deepEqual(s.fiber.points.map((p) => p.layer).sort(), [0, 1, 2, 3], 'one on every layer');
    assert.deepEqual(s.fiber.points.map((p) => p.direction).sort(), [0, 1, 2, 3], 'each carries another direction');
  }
  // At the +1 singularity (k = 4/4... after setN the pair is k = +-1 of N = 4): gcd(1, 4) = 1.
  await run('resetCamera');
  await waitFrames(page, 2);
  let checked = 0;
  for (const sing of s.singularities) {
    const w = await page.evaluate((v) => window.bcs.baseVertexWorld(v), sing.vertex);
    const q = await screenOf(w);
    if (q.depth >= 1) continue;
    const fiber = await page.evaluate(([x, y]) => window.bcs.pickFiber(x, y), [q.cx, q.cy]);
    if (!fiber || fiber.baseVertex !== sing.vertex) continue;  // hidden behind the surface
    const g = (a, b) => (b ? g(b, a % b) : Math.abs(a));
    assert.equal(fiber.points.length, g(sing.k, 4), `gcd(${sing.k}, 4) preimages at vertex ${sing.vertex}`);
    assert.equal(new Set(fiber.points.map((p) => p.coverVertex)).size, fiber.points.length);
    checked += 1;
  }
  assert.ok(checked >= 1, 'a singular vertex was clicked');
  // A cover point: its base point lights up.
  const cw = await page.evaluate((f) => window.bcs.faceWorld(f, 2), far.f);
  const cq = await screenOf(cw);
  const cf = await page.evaluate(([x, y]) => window.bcs.pickFiber(x, y), [cq.cx, cq.cy]);
  assert.equal(cf?.from, 'cover', 'a cover point was picked');
  assert.equal(cf.points.filter((p) => p.layer === -1).length, 1, 'its one base point');
  assert.equal(cf.points.find((p) => p.layer === -1).face, far.f, 'over the same base face');
});

test('dragging a singularity with the real mouse moves it live, keeps Poincare-Hopf, undoes in one step', async () => {
  await fresh();
  await run('setPanelsVisible', false);
  await run('resetCamera');
  await waitFrames(page, 2);
  const s0 = await scene();
  let start = null;
  for (const sing of s0.singularities) {
    const w = await page.evaluate((v) => window.bcs.baseVertexWorld(v), sing.vertex);
    const q = await screenOf(w);
    const f = await page.evaluate(([x, y]) => window.bcs.pickFiber(x, y), [q.cx, q.cy]);
    if (q.depth < 1 && f && f.baseVertex === sing.vertex) { start = { ...q, sing }; break; }
  }
  assert.ok(start, 'a singularity glyph in view');
  await run('clearFiber');
  const cam0 = (await page.evaluate(() => window.bcs.state())).camera;
  await page.mouse.move(start.x, start.y);
  await page.mouse.down();
  for (let i = 1; i <= 6; ++i) await page.mouse.move(start.x + 5 * i, start.y + 3 * i);
  await waitFrames(page, 2);
  const during = await scene();
  assert.notDeepEqual(during.singularities, s0.singularities, 'the singularity follows the pointer while the button is down');
  assert.equal(during.poincareHopf.sumK, during.poincareHopf.Nchi);
  assert.equal(during.cover.checks.liftedIndices, true, 'the cover shown during the drag is verified');
  await page.mouse.up();
  await waitFrames(page, 2);
  const s1 = await scene();
  const st = await page.evaluate(() => window.bcs.state());
  assert.deepEqual(st.camera.yaw, cam0.yaw, 'the drag moved the singularity, not the camera');
  assert.notDeepEqual(s1.singularities, s0.singularities, 'the singularity moved');
  assert.equal(s1.singularities.length, s0.singularities.length);
  assert.ok(!s1.singularities.some((x) => x.vertex === start.sing.vertex), 'it left its vertex');
  assert.equal(s1.poincareHopf.sumK, s1.poincareHopf.Nchi, 'Poincare-Hopf still holds');
  assert.equal(s1.cover.genus, 2, 'the same topology: still a genus-2 cover');
  assert.equal(s1.canUndo, true);
  await run('undo');
  assert.deepEqual((await scene()).singularities, s0.singularities, 'the whole drag was one undo step');
});

test('undo and redo through the bridge and with Ctrl-Z / Ctrl-Y', async () => {
  await fresh();
  const s0 = await scene();
  const [a, b] = [5, 400];
  const r = await run('addPair', a, b);
  assert.equal(r.error, undefined);
  assert.equal(r.value.singularities.length, s0.singularities.length + 2);
  assert.equal(r.value.cover.genus, 3, 'two more first-order singularities: genus 3');
  await run('undo');
  assert.deepEqual((await scene()).singularities, s0.singularities);
  await run('redo');
  assert.equal((await scene()).singularities.length, s0.singularities.length + 2);
  await page.locator('#canvas').focus();
  await page.keyboard.press('Control+z');
  await waitFrames(page, 1);
  assert.deepEqual((await scene()).singularities, s0.singularities, 'Ctrl-Z undid the pair');
  await page.keyboard.press('Control+y');
  await waitFrames(page, 1);
  assert.equal((await scene()).singularities.length, s0.singularities.length + 2, 'Ctrl-Y redid it');
  await run('undo');
  // An impossible edit: the core's one line, the scene kept.
  const before = await scene();
  const bad = await run('removePair', before.singularities[0].vertex, 7);
  assert.match(bad.error, /./);
  assert.equal(bad.error.includes('\n'), false, 'one line');
  assert.equal((await scene()).revision, before.revision);
  assert.equal(await page.locator('#message-text').textContent(), bad.error);
});

test('a malformed mesh file shows the core message and keeps the previous scene', async () => {
  await fresh();
  const before = await scene();
  const r = await page.evaluate(async () => {
    try { await window.bcs.loadMeshFile('broken.obj', new TextEncoder().encode('v 0 0 0\nv 1 0 0\nf 1 2 9\n')); return null; } catch (e) { return e.message; }
  });
  assert.ok(r && r.length > 0, 'loading failed with a message');
  assert.equal(await page.locator('#message-text').textContent(), r);
  const after = await scene();
  assert.equal(after.revision, before.revision);
  assert.deepEqual(after.mesh, before.mesh);
  // A sample the site ships opens as kind "sample".
  const ok = await run('loadSample', 'genus1_torus.obj');
  assert.equal(ok.error, undefined);
  const s = await scene();
  assert.equal(s.mesh.kind, 'sample');
  assert.equal(s.inputMesh.F, 1152);
  assert.equal(s.cover.checks.coveringMap, true);
  await run('undo');
});

test('a scene link reopens exactly that scene (layers and camera too); a broken link says so', async () => {
  await fresh();
  await run('setN', 3);
  await run('setLayerTransform', 1, { translate: [0.5, 0, 0.25], rotate: [0, 0, 30], scale: 0.8 });
  await run('setCamera', { yaw: 20, pitch: 35, distance: 9 });
  const url = (await run('sceneUrl')).value;
  const json = (await run('sceneJson', false)).value;
  const other = await openScene(url.slice(url.indexOf('?')));
  const json2 = await other.page.evaluate(() => window.bcs.sceneJson(false));
  assert.deepEqual(JSON.parse(json2), JSON.parse(json));
  const s2 = await scene(other.page);
  assert.equal(s2.N, 3);
  const cam = (await other.page.evaluate(() => window.bcs.state())).camera;
  assert.ok(Math.abs(cam.yaw - 20) < 1e-3 && Math.abs(cam.distance - 9) < 1e-3, `camera restored: ${JSON.stringify(cam)}`);
  await other.close();
  const broken = await openScene('?scene=not-a-scene!');
  const msg = await broken.page.locator('#message-text').textContent();
  assert.match(msg, /^the scene in this link is broken/);
  assert.equal((await scene(broken.page)).N, 2, 'the default scene is shown');
  await broken.close();
});

test('a sphere with the smoothest 2-field (four +1/2 singularities) has a torus as its cover', async () => {
  await fresh();
  const r = await run('setScenePrimitive', 'icosphere', 320);
  assert.equal(r.error, undefined);
  const s = await scene();
  assert.equal(s.coverBase.chi, 2);
  assert.equal(s.poincareHopf.sumK, 4);
  const expected = 2 * 2 - s.singularities.reduce((acc, x) => acc + (2 - (Math.abs(x.k) % 2 ? 1 : 2)), 0);
  assert.equal(s.cover.chi, expected, 'Riemann-Hurwitz from the singularities');
  if (s.singularities.length === 4 && s.singularities.every((x) => x.k === 1)) assert.equal(s.cover.genus, 1);
  await run('undo');
});

test('the cover downloads: .obj with every cover face, .glb with its magic and layer colours', async () => {
  await fresh();
  const s = await scene();
  const obj = (await run('coverObj')).value;
  assert.equal(obj.split('\n').filter((l) => l.startsWith('f ')).length, s.cover.F);
  assert.equal(obj.split('\n').filter((l) => l.startsWith('v ')).length, s.cover.V);
  const glb = await page.evaluate(() => Array.from(window.bcs.coverGlb().slice(0, 4)));
  assert.equal(String.fromCharCode(...glb), 'glTF');
});

test('construction steps run forwards and backwards and end on the cover', async () => {
  await fresh();
  const s = await scene();
  const names = [];
  for (let i = 0; i < s.constructionSteps; ++i) names.push((await run('setConstructionStep', i)).value.constructionStepName);
  assert.equal(names[0], 'seed face');
  assert.ok(names.includes('essential cut graph') && names.includes('replicate N layers'));
  await waitFrames(page, 1);
  assert.equal((await run('setConstructionStep', 3)).value.constructionStep, 3);
  assert.equal((await run('setConstructionStep', -1)).value.constructionStepName, 'the verified cover');
  assert.match((await run('setConstructionStep', s.constructionSteps)).error, /does not exist/);
});

// Visible base faces whose centres are clear of every singularity glyph: [{f, x, y}] (page px).
async function clearBaseFaces(count) {
  const found = await page.evaluate((n) => {
    const b = window.bcs, st = b.sceneState();
    const glyphs = st.singularities.map((x) => b.project(b.baseVertexWorld(x.vertex)));
    const out = [];
    for (let f = 0; f < st.coverBase.F && out.length < n; f += 53) {
      const q = b.project(b.faceWorld(f));
      if (q.depth >= 1 || q.x < 40 || q.y < 40 || q.x > 600 || q.y > 560) continue;
      if (!glyphs.every((g) => Math.hypot(g.x - q.x, g.y - q.y) > 30)) continue;
      if (out.some((o) => Math.hypot(o.x - q.x, o.y - q.y) < 60)) continue;
      const r = b.pick(q.x, q.y);
      if (r && r.layer === 0 && r.face === f) out.push({ f, x: q.x, y: q.y });
    }
    b.clearFiber();
    return out;
  }, count);
  const box = await page.locator('#canvas').boundingBox();
  return found.map((o) => ({ ...o, x: box.x + o.x, y: box.y + o.y }));
}

test('placing a +- pair by clicking two base points (real clicks) adds two singularities', async () => {
  await fresh();
  const s0 = await scene();
  const [a, b] = await clearBaseFaces(2);  // before the tool: its picks would place vertices
  assert.ok(a && b, 'two clear base faces');
  await run('setTool', 'placePair');
  const cam0 = (await page.evaluate(() => window.bcs.state())).camera;
  await page.mouse.click(a.x, a.y);
  await waitFrames(page, 1);
  assert.notEqual((await scene()).pending, null, 'the first click is remembered');
  await page.mouse.click(b.x, b.y);
  await waitFrames(page, 1);
  const s1 = await scene();
  await run('setTool', 'fibers');
  assert.equal(s1.singularities.length, s0.singularities.length + 2);
  assert.equal(s1.poincareHopf.sumK, s1.poincareHopf.Nchi);
  assert.equal(s1.cover.genus, 3, 'four first-order singularities of a 2-field on a torus: genus 3');
  assert.deepEqual((await page.evaluate(() => window.bcs.state())).camera.target, cam0.target, 'placing does not move the camera');
});

test('per-face direction glyphs on the base and on the cover layers', async () => {
  await fresh();
  await run('setN', 3);
  await run('resetCamera');
  await waitFrames(page, 2);
  const st = await page.evaluate(() => window.bcs.state());
  const ink = (img, half) => countPixels(img, { x: half ? Math.floor(img.width / 2) : 0, y: 0, w: Math.floor(img.width / 2), h: img.height },
                                         ([r, g, b]) => r < 60 && g < 60 && b < 70);
  const plain = await canvasPixels(page);
  const s1 = (await run('setSceneOverlay', { directions: true })).value;
  assert.equal(s1.overlay.directions, true);
  await waitFrames(page, 2);
  const glyphs = await canvasPixels(page, path.join(artifactsDir, 'scene_directions.png'));
  assert.ok(ink(glyphs, false) > ink(plain, false) + 300, `strokes on the base (${ink(plain, false)} -> ${ink(glyphs, false)} dark pixels)`);
  assert.ok(ink(glyphs, true) > ink(plain, true) + 200, `strokes on the cover (${ink(plain, true)} -> ${ink(glyphs, true)} dark pixels)`);
  assert.equal(st.scene.overlay.directionStride, Math.ceil(st.scene.coverBase.F / 600), 'glyphs on every face up to 600 of them');
  const bad = await run('setSceneOverlay', { arrows: true });
  assert.match(bad.error, /overlay 'arrows' is unknown/);
  await run('setSceneOverlay', { directions: false });
});

test('a layer transform moves that layer only and rebuilds nothing', async () => {
  await fresh();
  const [a] = await clearBaseFaces(1);
  const box = await page.locator('#canvas').boundingBox();
  const f0 = await page.evaluate(([x, y]) => window.bcs.pickFiber(x, y), [a.x - box.x, a.y - box.y]);
  assert.equal(f0.points.length, 2);
  const r0 = await scene();
  await run('setLayerTransform', 1, { translate: [1, 0, 0] });
  const s1 = await scene();
  assert.equal(s1.fiber?.points.length, 2, 'the fiber is kept: the cover was not rebuilt');
  const w0 = f0.points.map((p) => p.world), w1 = s1.fiber.points.map((p) => p.world);
  assert.deepEqual(w1[0].map((v) => v.toFixed(4)), w0[0].map((v) => v.toFixed(4)), 'layer 0 stays');
  assert.deepEqual(w1[1].map((v, i) => (v - w0[1][i]).toFixed(4)), ['1.0000', '0.0000', '0.0000'], 'layer 1 moved by (1, 0, 0)');
  assert.equal(s1.uploadMs, r0.uploadMs, 'no buffers were uploaded');
  assert.equal(s1.canUndo, true);
});

test('LIC on the scene draws the base N-RoSy and each cover layer\'s lifted field', async () => {
  await fresh();
  const plain = await canvasPixels(page);
  const on = await run('setLic', { on: true, animate: false });
  assert.equal(on.error, undefined, on.error);
  await waitFrames(page, 2);
  const { lic } = await page.evaluate(() => window.bcs.state());
  const s = await scene();
  // One field for the base and one per cover layer (N = 2: three).
  assert.equal(lic.shownFields, s.N + 1);
  const withLic = await canvasPixels(page);
  let differ = 0;
  for (let i = 0; i < plain.data.length; i += 4)
    if (Math.abs(plain.data[i] - withLic.data[i]) + Math.abs(plain.data[i + 1] - withLic.data[i + 1]) > 30) ++differ;
  assert.ok(differ / (plain.data.length / 4) > 0.05, `LIC changed only ${differ} pixels`);
  await run('setLic', { on: false });
});
