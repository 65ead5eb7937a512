// Issue 13, defect 3: a click that shows a fiber keeps the camera where it is (the view used
// to re-centre on the picked point and slide the cover off-screen); re-centring is its own
// explicit action, a double-click on the surface (as in common 3D viewers).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openScenePage, state, waitFrames } from './harness.mjs';

let env, tab, page;

before(async () => {
  env = await launch();
  tab = await openScenePage(env);
  page = tab.page;
  await page.evaluate(() => window.bcs.setPanelsVisible(false));
  await waitFrames(page, 2);
});

after(async () => {
  await tab?.close();
  await env?.close();
});

// Page position of a base face seen away from the canvas centre (where a re-centre would show).
async function offCentreBaseFace() {
  const box = await page.locator('#canvas').boundingBox();
  const hit = await page.evaluate(([w, h]) => {
    const st = window.bcs.sceneState();
    let best = null;
    for (let f = 0; f < st.coverBase.F; f += 7) {
      const q = window.bcs.project(window.bcs.faceWorld(f));
      if (!(q.depth < 1 && q.x > 20 && q.y > 20 && q.x < w - 20 && q.y < h - 20)) continue;
      const off = Math.hypot(q.x - w / 2, q.y - h / 2);
      if (!best || off > best.off) best = { f, x: q.x, y: q.y, off };
    }
    return best;
  }, [box.width, box.height]);
  assert.ok(hit && hit.off > 60, 'a base face well away from the centre of the canvas');
  return { x: box.x + hit.x, y: box.y + hit.y };
}

const camera = async () => (await state(page)).camera;

test('a real click shows the fiber and keeps the camera exactly', async () => {
  await page.evaluate(() => window.bcs.resetCamera());
  await waitFrames(page, 2);
  const at = await offCentreBaseFace();
  const before = await camera();
  await page.mouse.click(at.x, at.y);
  await waitFrames(page, 2);
  const s = await page.evaluate(() => window.bcs.sceneState());
  assert.ok(s.fiber, 'the click showed a fiber');
  assert.equal(s.fiber.points.length, s.N, 'N preimages of a point inside a face');
  assert.deepEqual(await camera(), before, 'the camera did not move');
});

test('a double-click re-centres the view on the point under the pointer', async () => {
  await page.evaluate(() => window.bcs.resetCamera());
  await waitFrames(page, 2);
  const at = await offCentreBaseFace();
  const before = await camera();
  await page.mouse.dblclick(at.x, at.y);
  await waitFrames(page, 2);
  const after = await camera();
  assert.notDeepEqual(after.target, before.target, 'the camera target moved');
  const box = await page.locator('#canvas').boundingBox();
  const q = await page.evaluate((p) => window.bcs.project(p), after.target);
  assert.ok(Math.abs(q.x - box.width / 2) < 2 && Math.abs(q.y - box.height / 2) < 2,
    `the new target is drawn at the centre of the canvas (${q.x}, ${q.y})`);
});
