// The realizations and the animation in the app (issue 10): each mode draws the cover
// somewhere else (pixels differ between modes; tubes show a preset's stations and tubes and
// report its measured genus and no self-intersections), a ramification-point inflation
// driven through the bridge and played as one undo step, a target chosen by a real click on
// the cover, and refusals as one line with the scene kept.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { waitFrames, canvasPixels, differingFraction, bridge, bridgeAsync, launchScenePage } from './harness.mjs';

let env, tab, page, initial;
const W = 900, H = 600;
const scene = () => page.evaluate(() => window.bcs.sceneState());

let shared;
before(async () => {
  shared = await launchScenePage({ width: W, height: H });
  ({ env, tab, page, initial } = shared);
});

after(async () => { await shared?.close(); });

async function fresh(json = initial) {
  const r = await bridgeAsync(page, 'loadSceneJson', json);
  assert.equal(r.error, undefined, r.error);
  await bridge(page, 'setArrangement', 'cover');
  await waitFrames(page, 3);
}

// Pixels that differ from the background (the corner's colour).
function drawn(img) {
  const bg = img.at(2, 2);
  let n = 0;
  for (let y = 0; y < img.height; y += 2)
    for (let x = 0; x < img.width; x += 2) {
      const p = img.at(x, y);
      if (Math.max(Math.abs(p[0] - bg[0]), Math.abs(p[1] - bg[1]), Math.abs(p[2] - bg[2])) > 24) ++n;
    }
  return n;
}

test('every realization mode draws the cover, and each differently', async () => {
  await fresh();
  const shots = {};
  for (const mode of ['colocated', 'stacked', 'laplacian']) {
    const r = await bridgeAsync(page, 'setRealization', { mode });
    assert.equal(r.error, undefined, r.error);
    await waitFrames(page, 3);
    const s = await scene();
    assert.equal(s.realization.mode, mode);
    shots[mode] = await canvasPixels(page);
    assert.ok(drawn(shots[mode]) > 2000, `${mode}: the cover is drawn`);
  }
  const s = await scene();
  assert.equal(s.realization.measured, true, 'the laplacian realization is measured on its own mesh');
  assert.equal(s.realization.genus, s.cover.genus);
  assert.equal(s.realization.chi, s.cover.chi);
  assert.ok(differingFraction(shots.colocated, shots.stacked) > 0.02, 'stacked moves the layers apart');
  assert.ok(differingFraction(shots.stacked, shots.laplacian) > 0.005, 'laplacian joins them differently');
  // Tubes: a preset scene (figure 10) with its docking stations and tubes, measured.
  await fresh(JSON.stringify({ schema: 1, preset: 'sphere-4', realization: { mode: 'colocated' } }));
  const colocated = await canvasPixels(page);
  const t = await bridgeAsync(page, 'setRealization', { mode: 'tubes' });
  assert.equal(t.error, undefined, t.error);
  await waitFrames(page, 3);
  const ts = await scene();
  assert.equal(ts.realization.mode, 'tubes');
  assert.equal(ts.realization.stations, 2);
  assert.equal(ts.realization.tubes, 4);
  assert.equal(ts.realization.genus, 1);
  assert.equal(ts.realization.selfIntersections, 0);
  assert.ok(ts.realization.coverFaces > ts.cover.F, 'the tube realization is the cover on the refined base');
  const tubes = await canvasPixels(page);
  assert.ok(drawn(tubes) > 2000);
  assert.ok(differingFraction(colocated, tubes) > 0.02, 'tubes and stations are drawn where colocated layers are not');
  // Undo goes back to colocated.
  await bridge(page, 'undo');
  assert.equal((await scene()).realization.mode, 'colocated');
});

test('a ramification point inflated through the bridge, played as one undo step', async () => {
  await fresh();
  const s0 = await scene();
  const r = await bridgeAsync(page, 'setAnimation', { kind: 'ramification', t: 0 });
  assert.equal(r.error, undefined, r.error);
  const a0 = (await scene()).realization.animation;
  assert.equal(a0.kind, 'ramification');
  const points = s0.ramification.flatMap((x) => (x.e > 1 ? x.coverVertices : []));
  assert.ok(points.includes(a0.vertex), 'the first ramification point is the target');
  assert.equal(a0.e, 2);
  await waitFrames(page, 3);
  const rest = await canvasPixels(page);
  const played = await bridgeAsync(page, 'playAnimation', { to: 1, seconds: 0.2 });
  assert.equal(played.error, undefined, played.error);
  await waitFrames(page, 3);
  let s = await scene();
  assert.equal(s.realization.animation.t, 1);
  if (!s.realization.measured) s = (await bridgeAsync(page, 'measureRealization')).value;
  assert.equal(s.realization.genus, s.cover.genus, 'the inflated cover is the same surface');
  assert.equal(s.realization.ok, true);
  const inflated = await canvasPixels(page);
  assert.ok(differingFraction(rest, inflated) > 0.002, 'the hemisphere is drawn');
  await bridge(page, 'undo');
  assert.equal((await scene()).realization.animation.t, 0, 'the whole play is one undo step');
  await bridge(page, 'undo');
  assert.equal((await scene()).realization.animation.kind, 'none');
  // Refusals: one line, the scene kept.
  const bad = await bridgeAsync(page, 'setAnimation', { kind: 'ramification', vertex: 0, t: 1 });
  assert.match(bad.error ?? '', /is not a ramification point|does not exist/);
  const late = await bridgeAsync(page, 'setAnimation', { kind: 'ramification', t: 2 });
  assert.match(late.error ?? '', /from 0 to 1/);
  assert.equal((await scene()).realization.animation.kind, 'none');
});

test('the loop round an inflated ramification point: drawn on the cover and the base, its shadow winds e times', async () => {
  await fresh();
  await bridge(page, 'setArrangement', 'side-by-side');
  const none = await bridgeAsync(page, 'traceLoop', 0.5);
  assert.match(none.error ?? '', /set the animation to one first/, 'no loop without a ramification inflation');
  const r = await bridgeAsync(page, 'setAnimation', { kind: 'ramification', t: 1 });
  assert.equal(r.error, undefined, r.error);
  await waitFrames(page, 3);
  const plain = await canvasPixels(page);
  let tr = (await bridgeAsync(page, 'traceLoop', 0)).value.loopTrace;
  const e = (await scene()).realization.animation.e;
  assert.ok(e > 1);
  assert.deepEqual([tr.at, tr.e, tr.turns, tr.turnsSoFar, tr.layersPassed], [0, e, e, 0, 1], 'measured: the whole shadow winds e times');
  const played = await bridgeAsync(page, 'playLoopTrace', { seconds: 0.3 });
  assert.equal(played.error, undefined, played.error);
  tr = played.value.loopTrace;
  assert.equal(tr.at, 1);
  assert.equal(tr.turnsSoFar, e, 'once round on the cover is e times round below');
  assert.ok(tr.layersPassed >= e, 'through every sheet meeting at the point');
  await waitFrames(page, 3);
  const traced = await canvasPixels(page);
  assert.ok(differingFraction(plain, traced) > 0.001, 'the loop and its shadow are drawn');
  // Half way: about half the turns; reduced motion plays in steps to the same end.
  tr = (await bridgeAsync(page, 'traceLoop', 0.5)).value.loopTrace;
  assert.ok(Math.abs(tr.turnsSoFar - e / 2) < 0.3, `half way round: ${tr.turnsSoFar} turns`);
  tr = (await bridgeAsync(page, 'playLoopTrace', { reducedMotion: true })).value.loopTrace;
  assert.equal(tr.turnsSoFar, e);
  const bad = await bridgeAsync(page, 'traceLoop', 2);
  assert.match(bad.error ?? '', /from 0 \(start\) to 1/);
  assert.equal((await scene()).loopTrace.at, 1, 'a refused value keeps the trace');
  assert.equal((await bridgeAsync(page, 'traceLoop', null)).value.loopTrace, null);
  await page.locator('#message-close').click();  // the refusal's message, shown over the canvas
  await waitFrames(page, 3);
  const cleared = differingFraction(plain, await canvasPixels(page));
  assert.ok(cleared < 0.0005, `no loop: the picture as before (${cleared} differs)`);
  await bridge(page, 'undo');
  assert.equal((await scene()).realization.animation.kind, 'none');
  assert.equal((await scene()).loopTrace, null, 'no inflation, no loop');
});

test('a click on the cover chooses the ramification point to inflate', async () => {
  await fresh();
  await bridgeAsync(page, 'setAnimation', { kind: 'ramification', t: 1 });
  await waitFrames(page, 3);
  const before = await scene();
  const img = await canvasPixels(page);
  const bg = img.at(2, 2);
  let at = null;  // a pixel of the cover near the middle of the canvas
  for (let r = 0; r < 250 && !at; r += 4)
    for (let k = 0; k < 16 && !at; ++k) {
      const x = Math.round(W / 2 + r * Math.cos(k * Math.PI / 8)), y = Math.round(H / 2 + r * Math.sin(k * Math.PI / 8));
      const p = img.at(x, y);
      if (Math.max(Math.abs(p[0] - bg[0]), Math.abs(p[1] - bg[1]), Math.abs(p[2] - bg[2])) > 40) at = { x, y };
    }
  assert.ok(at, 'the cover is on the canvas');
  const box = await page.locator('#canvas').boundingBox();
  await page.mouse.click(box.x + at.x, box.y + at.y);
  await waitFrames(page, 3);
  const after = await scene();
  assert.equal(after.lastJob.ok, true, after.error);
  assert.ok(after.revision > before.revision, 'the click made an edit');
  assert.equal(after.realization.animation.kind, 'ramification');
  const points = after.ramification.flatMap((x) => (x.e > 1 ? x.coverVertices : []));
  assert.ok(points.includes(after.realization.animation.vertex));
  assert.equal(after.canUndo, true);
});
