// Issue 13, defect 14: nothing that can wait runs before the first frame. The page marks the
// first frame the app drew with a surface in it (`bcs-first-surface`, from the app's own
// count of surfaces drawn) and the app marks when it computed the explorer's default scene
// (`bcs-scene-computed`): the surface comes first, then the scene, then `sceneReady`
// (`bcs-scene-shown`). How fast: bench/browser/first_frame_bench.mjs (a benchmark, not a test).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, waitForReady } from './harness.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

const marks = (page) => page.evaluate(() => Object.fromEntries(
  ['bcs-first-surface', 'bcs-scene-computed', 'bcs-scene-shown'].map((n) => [n, performance.getEntriesByName(n, 'mark')[0]?.startTime ?? null])));

test('the explorer draws a surface before it computes the default scene (defect 14)', async () => {
  const tab = await openPage(env, { viewport: { width: 1000, height: 700 } });
  try {
    await waitForReady(tab.page);
    await tab.page.evaluate(() => window.bcs.sceneReady);
    const m = await marks(tab.page);
    assert.notEqual(m['bcs-first-surface'], null, `the page marks its first frame with a surface: ${JSON.stringify(m)}`);
    assert.notEqual(m['bcs-scene-computed'], null, 'the app marks when the scene was computed');
    assert.ok(m['bcs-first-surface'] < m['bcs-scene-computed'], `first a surface, then the scene: ${JSON.stringify(m)}`);
    assert.ok(m['bcs-scene-computed'] <= m['bcs-scene-shown'], 'sceneReady comes after the scene');
    const s = await tab.page.evaluate(() => window.bcs.sceneState());
    assert.equal(s.visible, true);
    assert.equal(s.cover.checks.riemannHurwitz, true, 'the scene shown is the verified default scene');
    assert.deepEqual(tab.problems, []);
  } finally {
    await tab.close();
  }
});

test('the lesson page draws its surface first too', async () => {
  const tab = await openPage(env, { pagePath: '', viewport: { width: 1000, height: 700 } });
  try {
    await waitForReady(tab.page);
    await tab.page.evaluate(() => window.bcs.lessonsReady);
    const m = await marks(tab.page);
    assert.notEqual(m['bcs-first-surface'], null, JSON.stringify(m));
    if (m['bcs-scene-computed'] !== null) assert.ok(m['bcs-first-surface'] < m['bcs-scene-computed'], JSON.stringify(m));
  } finally {
    await tab.close();
  }
});
