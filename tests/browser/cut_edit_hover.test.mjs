// Cut-graph editing by clicking and what hovering shows (issue 6): a real click beside an
// essential edge replaces it by the face's other two edges, the cover's topology stays
// (paper property 7), Ctrl-Z undoes it, a saved scene reopens with the edited cut graph, a
// click where no edit fits says why and changes nothing; hovering an essential edge reports
// its gap, hovering a singularity glyph its index (drawn as a tooltip), hovering a base point
// lights up its N preimages.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { launch, openScenePage, bridgeAsync, waitFrames, canvasPixels, countPixels, artifactsDir } from './harness.mjs';

let env, tab, page, initial;
const W = 900, H = 600;

const scene = () => page.evaluate(() => window.bcs.sceneState());
const run = (name, ...args) => bridgeAsync(page, name, ...args);

before(async () => {
  env = await launch();
  tab = await openScenePage(env, { width: W, height: H });
  page = tab.page;
  initial = await page.evaluate(() => window.bcs.sceneJson(false));
});

after(async () => {
  await tab?.close();
  await env?.close();
});

async function fresh() {
  await page.evaluate((j) => window.bcs.loadSceneJson(j), initial);
  await run('clearFiber');
  await run('setTool', 'fibers');
  await run('setPanelsVisible', false);
  await run('resetCamera');
  await waitFrames(page, 2);
}

// Page position of a world point, and whether the base face `face` is what is seen there.
async function visibleOn(world, face) {
  return page.evaluate(([w, f]) => {
    const q = window.bcs.project(w);
    if (!(q.depth < 1) || q.x < 20 || q.y < 20 || q.x > 880 || q.y > 580) return null;
    const r = window.bcs.hitTest(q.x, q.y);
    return r && r.layer === 0 && r.face === f ? q : null;
  }, [world, face]);
}

// An essential edge with a face beside it where a click replaces it (no singular vertex of
// that face loses its last essential edge), and the page point of such a click: a quarter of
// the way from the edge's midpoint to the face's centroid.
async function clickableEssentialEdge() {
  const cut = await run('cutGraph');
  const N = (await scene()).N;
  for (const e of cut.value.essential) {
    const [a, b] = await page.evaluate((vs) => vs.map((v) => window.bcs.baseVertexWorld(v)), e.vertices);
    const mid = a.map((x, i) => 0.5 * (x + b[i]));
    for (const [side, face] of e.faces.entries()) {
      const c = await page.evaluate((f) => window.bcs.faceWorld(f), face);
      const p = mid.map((x, i) => x + 0.25 * (c[i] - x));
      const q = await visibleOn(p, face);
      if (!q) continue;
      const box = await page.locator('#canvas').boundingBox();
      await page.mouse.move(box.x + q.x, box.y + q.y);
      await waitFrames(page, 3);
      const h = (await scene()).hover;
      if (h?.kind === 'edge' && h.edge === e.edge && h.click.startsWith('click:'))
        return { e, face, gapOut: side === 0 ? e.gap : (N - e.gap) % N, x: box.x + q.x, y: box.y + q.y, hover: h };
    }
  }
  return null;
}

test('a click beside an essential edge moves it across the face; topology, undo and the scene file', async () => {
  await fresh();
  await run('setTool', 'editCut');
  const s0 = await scene();
  assert.equal(s0.tool, 'editCut');
  const before = (await run('cutGraph')).value;
  const target = await clickableEssentialEdge();
  assert.ok(target, 'an essential edge in view with a face where the edit is allowed');
  assert.equal(target.hover.gap, target.gapOut, 'hovering the edge reports its gap out of the face');
  assert.match(target.hover.text, new RegExp(`essential edge \\d+-\\d+: gap ${target.gapOut}`));

  await page.mouse.click(target.x, target.y);
  await waitFrames(page, 2);
  const s1 = await scene();
  assert.equal(s1.error, '', 'the edit was accepted');
  assert.equal(s1.cutEdits, 1);
  const after1 = (await run('cutGraph')).value;
  assert.ok(!after1.essential.some((x) => x.edge === target.e.edge), 'the clicked edge left the essential cut graph');
  assert.equal(after1.essential.length, before.essential.length + 1, 'replaced by the face\'s other two edges');
  // Paper property 7: the cover is the same surface.
  assert.equal(s1.cover.chi, s0.cover.chi);
  assert.equal(s1.cover.components, s0.cover.components);
  assert.deepEqual(s1.cover.componentsGenus, s0.cover.componentsGenus);
  for (const [name, ok] of Object.entries(s1.cover.checks)) assert.equal(ok, true, `check ${name}`);
  assert.equal(s1.canUndo, true);

  // The scene file keeps the edit: reopening it gives the same essential cut graph.
  const saved = await page.evaluate(() => window.bcs.sceneJson(false));
  assert.match(saved, /"cut_edits":\[\["edge_by_two",\d+,\d+\]\]/);

  // Ctrl-Z with the canvas focused undoes it.
  await page.locator('#canvas').focus();
  await page.keyboard.press('Control+z');
  await waitFrames(page, 2);
  const s2 = await scene();
  assert.equal(s2.cutEdits, 0);
  assert.deepEqual((await run('cutGraph')).value.essential, before.essential, 'undo restores the cut graph');

  await page.evaluate((j) => window.bcs.loadSceneJson(j), saved);
  assert.deepEqual((await run('cutGraph')).value.essential, after1.essential, 'the saved scene reopens with the edit');
});

test('a click where no edit fits says why and keeps the cut graph', async () => {
  await fresh();
  await run('setTool', 'editCut');
  const before = (await run('cutGraph')).value;
  const s0 = await scene();
  // A face none of whose edges is essential, seen on screen.
  const essentialEdges = new Set(before.essential.map((e) => e.edge));
  const spot = await page.evaluate((F) => {
    for (let f = 0; f < F; f += 7) {
      const q = window.bcs.project(window.bcs.faceWorld(f));
      if (!(q.depth < 1) || q.x < 40 || q.y < 40 || q.x > 860 || q.y > 560) continue;
      const r = window.bcs.hitTest(q.x, q.y);
      if (r && r.layer === 0 && r.face === f) return { f, q };
    }
    return null;
  }, s0.coverBase.F);
  assert.ok(spot);
  const box = await page.locator('#canvas').boundingBox();
  // Only faces away from the essential cut graph: the refusal is the core's message.
  const result = await run('editCutGraph', spot.f, -1);
  assert.ok(result.error, 'a wrong edge id is refused');
  let clicked = false;
  for (let f = spot.f; f < s0.coverBase.F && !clicked; f += 11) {
    const q = await page.evaluate((ff) => {
      const p = window.bcs.project(window.bcs.faceWorld(ff));
      const r = p.depth < 1 ? window.bcs.hitTest(p.x, p.y) : null;
      return r && r.layer === 0 && r.face === ff && p.x > 40 && p.y > 40 && p.x < 860 && p.y < 560 ? p : null;
    }, f);
    if (!q) continue;
    await page.mouse.move(box.x + q.x, box.y + q.y);
    await waitFrames(page, 3);
    const h = (await scene()).hover;
    if (!h || h.click.startsWith('click:') || h.kind === 'edge' && essentialEdges.has(h.edge)) continue;
    await page.mouse.click(box.x + q.x, box.y + q.y);
    await waitFrames(page, 2);
    clicked = true;
  }
  assert.ok(clicked, 'a face where no edit fits was clicked');
  const s1 = await scene();
  assert.match(s1.error, /nothing to edit here|would leave singular vertex/);
  assert.equal(s1.cutEdits, 0);
  assert.equal(s1.revision, s0.revision, 'the scene did not change');
  assert.deepEqual((await run('cutGraph')).value.essential, before.essential);
});

test("hovering shows a singularity's index, a ramification point's lifted index, a base point's N preimages", async () => {
  await fresh();
  await run('setN', 4);
  await run('resetCamera');
  await waitFrames(page, 2);
  const s = await scene();
  const box = await page.locator('#canvas').boundingBox();
  let glyph = null;
  for (const sing of s.singularities) {
    const q = await page.evaluate((v) => window.bcs.project(window.bcs.baseVertexWorld(v)), sing.vertex);
    if (q.depth >= 1) continue;
    await page.mouse.move(box.x + q.x, box.y + q.y);
    await waitFrames(page, 3);
    const h = (await scene()).hover;
    if (h?.kind === 'singularity' && h.vertex === sing.vertex) { glyph = { sing, q, h }; break; }
  }
  assert.ok(glyph, 'a singularity glyph under the mouse');
  assert.equal(glyph.h.k, glyph.sing.k);
  const g = (a, b) => (b ? g(b, a % b) : Math.abs(a));
  assert.match(glyph.h.text, new RegExp(`index ${glyph.sing.k > 0 ? '\\+' : '-'}${Math.abs(glyph.sing.k)}/4( \\([^)]*\\))?; over it ${g(glyph.sing.k, 4)} cover point`));

  // The tooltip is drawn next to the pointer (with or without the panels).
  await page.mouse.move(box.x + 5, box.y + H - 5);
  await waitFrames(page, 3);
  const plain = await canvasPixels(page);
  await page.mouse.move(box.x + glyph.q.x, box.y + glyph.q.y);
  await waitFrames(page, 3);
  const tipped = await canvasPixels(page, path.join(artifactsDir, 'hover_tooltip.png'));
  const hoverNow = (await scene()).hover;
  assert.equal(hoverNow?.kind, 'singularity', 'still hovering the glyph');
  // Its text: dark pixels just below the pointer that were not there before.
  const rect = { x: Math.max(0, Math.round(glyph.q.x) - 10), y: Math.round(glyph.q.y) + 12, w: 200, h: 40 };
  rect.w = Math.min(rect.w, plain.width - rect.x);
  rect.h = Math.min(rect.h, plain.height - rect.y);
  const dark = (img) => countPixels(img, rect, ([r, g2, b]) => r + g2 + b < 300);
  assert.ok(dark(tipped) - dark(plain) > 40, `a tooltip appeared beside the pointer (${dark(plain)} -> ${dark(tipped)} dark pixels)`);

  // A ramification point on the cover: its measured lifted index and how many sheets meet.
  let lift = null;
  for (const sing of s.singularities) {
    // Its lifts sit at the singular vertex on the cover layers: project it there.
    const q = await page.evaluate((v) => {
      const b = window.bcs, w = b.baseVertexWorld(v), c0 = b.faceWorld(0, 0), c1 = b.faceWorld(0, 1);
      return b.project(w.map((x, i) => x + c1[i] - c0[i]));  // the base-to-cover offset of layer 0
    }, sing.vertex);
    if (q.depth >= 1) continue;
    await page.mouse.move(box.x + q.x, box.y + q.y);
    await waitFrames(page, 3);
    const h = (await scene()).hover;
    if (h?.kind === 'ramification' && h.vertex === sing.vertex) { lift = { sing, h }; break; }
  }
  assert.ok(lift, 'a ramification glyph under the mouse');
  const gk = g(lift.sing.k, 4);
  assert.equal(lift.h.e, 4 / gk, 'N / gcd(k, N) sheets meet there');
  assert.equal(lift.h.lifted, (lift.sing.k - 4) / gk + 1, 'the lifted index the verification measured');
  assert.match(lift.h.text, new RegExp(`${4 / gk} sheets meet, cone angle ${4 / gk} x 2pi; lifted index ${lift.h.lifted}`));

  // A base point away from the glyphs: N = 4 preimages light up while hovering, none pinned.
  const far = await page.evaluate(() => {
    const st = window.bcs.sceneState();
    const glyphs = st.singularities.map((x) => window.bcs.project(window.bcs.baseVertexWorld(x.vertex)));
    for (let f = 0; f < st.coverBase.F; f += 37) {
      const q = window.bcs.project(window.bcs.faceWorld(f));
      if (glyphs.every((p) => Math.hypot(p.x - q.x, p.y - q.y) > 30) && q.depth < 1 && q.x > 40 && q.y > 40 && q.x < 600 && q.y < 560) {
        const r = window.bcs.hitTest(q.x, q.y);
        if (r && r.layer === 0 && r.face === f) return q;
      }
    }
    return null;
  });
  assert.ok(far);
  await page.mouse.move(box.x + far.x, box.y + far.y);
  await waitFrames(page, 3);
  const s2 = await scene();
  assert.equal(s2.hover?.kind, 'point');
  assert.equal(s2.fiber, null, 'hovering pins nothing');
  assert.equal(s2.hoverFiberCount, 4, 'N = 4 preimages light up');
});
