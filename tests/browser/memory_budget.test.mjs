// Issue 12, memory budgets: the page gives the app its device's budget (public/js/memory_budget.js:
// ?memory=MB, else by the class of device), and a cover whose estimated peak is above it is
// refused before it is built, in one line with the estimate and what fits
// ("X MB needed, Y MB available here: try N <= n or a F-face surface"). The largest N offered
// is built; one more is refused and the scene kept.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, waitForReady, bridgeAsync } from './harness.mjs';
import { memoryBudget } from '../../public/js/memory_budget.js';

const MB = 1 << 20;
const REFUSAL = /^(\d+(?:\.\d)? [MG]B) needed, (\d+ MB) available here: try N <= (\d+) or an? (\d+(?:\.\d)?[kM]?)-face surface$/;

test('the budget by device: the link, iOS, Android, deviceMemory', () => {
  const p = (q = '') => new URLSearchParams(q);
  const iphone = { userAgent: 'Mozilla/5.0 (iPhone; CPU iPhone OS 17_0 like Mac OS X) AppleWebKit/605.1.15 Mobile/15E148 Safari/604.1' };
  const ipadAsMac = { userAgent: 'Mozilla/5.0 (Macintosh; Intel Mac OS X 10_15_7) AppleWebKit/605.1.15 Version/17.0 Safari/605.1.15', maxTouchPoints: 5 };
  const mac = { ...ipadAsMac, maxTouchPoints: 0 };
  const android = { userAgent: 'Mozilla/5.0 (Linux; Android 14; Pixel 7) AppleWebKit/537.36 Chrome/120.0 Mobile Safari/537.36', deviceMemory: 8 };
  assert.deepEqual(memoryBudget(p('memory=300'), iphone), { mb: 300, from: 'link' });
  assert.deepEqual(memoryBudget(p(), iphone), { mb: 500, from: 'iOS' });
  assert.deepEqual(memoryBudget(p(), ipadAsMac), { mb: 500, from: 'iOS' });
  assert.deepEqual(memoryBudget(p(), android), { mb: 256, from: 'Android' });
  assert.deepEqual(memoryBudget(p(), { ...mac, deviceMemory: 4 }), { mb: 1024, from: 'deviceMemory' });
  assert.deepEqual(memoryBudget(p(), { ...mac, deviceMemory: 8 }), { mb: 1536, from: 'deviceMemory' });
  assert.deepEqual(memoryBudget(p(), mac), { mb: 1536, from: 'default' });
  assert.deepEqual(memoryBudget(p('memory=lots'), mac), { mb: 1536, from: 'default' }, 'a value that is no number is ignored');
});

let env, tab;
before(async () => { env = await launch(); });
after(async () => { await tab?.close(); await env?.close(); });

test('under ?memory=48 on a 10k-face torus the largest N offered is built and one more is refused in one line', async () => {
  tab = await openPage(env, { pagePath: '?explore=1&memory=48' });
  const { page } = tab;
  await waitForReady(page);
  await page.evaluate(() => window.bcs.sceneReady);
  assert.equal((await page.evaluate(() => window.bcs.state().memory)).budgetBytes, 48 * MB);
  assert.equal((await bridgeAsync(page, 'setScenePrimitiveStaged', 'torus', 10000)).error, undefined);
  const far = await bridgeAsync(page, 'setNStaged', 400);
  const m = (far.error ?? '').match(REFUSAL);
  assert.ok(m, `the refusal: ${far.error}`);
  assert.equal(m[2], '48 MB');
  assert.equal(await page.locator('#message-text').textContent(), far.error, 'shown on the page');
  assert.equal((await page.evaluate(() => window.bcs.sceneState())).N, 2, 'the scene is kept');
  const n = Number(m[3]);
  assert.ok(n > 2 && n < 400, `N <= ${n}`);
  const built = await bridgeAsync(page, 'setNStaged', n);
  assert.equal(built.error, undefined, `N = ${n} is offered, so it is built`);
  assert.equal(built.value.N, n);
  assert.equal(built.value.cover.checks.coveringMap, true);
  const above = await bridgeAsync(page, 'setNStaged', n + 1);
  const m2 = (above.error ?? '').match(REFUSAL);
  assert.ok(m2, `N = ${n + 1} is refused: ${above.error}`);
  assert.ok(Number(m2[3]) <= n, 'with the N that fits now (the cover shown is kept while a new one is built)');
  const s = await page.evaluate(() => window.bcs.sceneState());
  assert.equal(s.N, n, 'the scene is kept');
  const used = (await page.evaluate(() => window.bcs.state().memory)).usedBytes;
  assert.ok(used <= 48 * MB, `in use ${used} bytes, within the budget`);
  console.log(`memory_budget: 10k-face torus, 48 MB: largest N ${n}; N = ${n + 1}: "${above.error}"; in use at N = ${n}: ${(used / MB).toFixed(1)} MB`);
});

test('under ?memory=48 the smoothest field of a 40k-face torus is estimated before it is factorised and refused in one line', async () => {
  const t = await openPage(env, { pagePath: '?explore=1&memory=48' });
  const { page } = t;
  try {
    await waitForReady(page);
    await page.evaluate(() => window.bcs.sceneReady);
    const before = await page.evaluate(() => window.bcs.sceneJson(false));
    // A primitive's scene has the smoothest field: its surface's factorisation fits 48 MB, the
    // connection Laplacian's does not.
    const r = await bridgeAsync(page, 'setScenePrimitiveStaged', 'torus', 40000);
    const m = (r.error ?? '').match(/^(\d+(?:\.\d)? MB) needed for the smoothest field, 48 MB available here: try an? (\d+(?:\.\d)?k)-face surface$/);
    assert.ok(m, `the refusal: ${r.error}`);
    assert.equal(await page.locator('#message-text').textContent(), r.error, 'shown on the page');
    assert.equal(await page.evaluate(() => window.bcs.sceneJson(false)), before, 'the scene is kept');
    const steps = (await page.evaluate(() => window.bcs.sceneState())).lastJob.stepMs.map(([name]) => name);
    assert.ok(steps.some((n) => n.startsWith('factorising the surface')), `the surface was factorised: ${steps}`);
    assert.ok(!steps.some((n) => n.startsWith('factorising the connection Laplacian')), 'refused before the smoothest field\'s factorisation ran');
    console.log(`memory_budget: smoothest field on a 40k-face torus under 48 MB: "${r.error}"`);
  } finally {
    await t.close();
  }
});
