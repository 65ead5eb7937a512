// Every page under its own Content-Security-Policy <meta> tag (issue 12): the app (lesson page
// and explorer), a lesson step full of math, and the embedding example with the app in its
// frame. Each must load and work with no violation report (securitypolicyviolation events,
// in every frame) and no request to another origin; the policies themselves must be strict
// (no 'unsafe-inline', no 'unsafe-eval' beyond 'wasm-unsafe-eval', no other origin for the app).
// A style attribute set by script must be refused: the check can fail.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, waitForReady } from './harness.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

// Opens `pagePath` with violations recorded from the first script on, in every frame.
async function openRecorded(pagePath) {
  const context = await env.browser.newContext({ viewport: { width: 1100, height: 800 } });
  await context.addInitScript(() => {
    window.cspViolations = [];
    document.addEventListener('securitypolicyviolation', (e) =>
      window.cspViolations.push(`${e.violatedDirective} blocked ${e.blockedURI || 'inline'} at ${e.sourceFile}:${e.lineNumber}`));
  });
  const page = await context.newPage();
  const origin = new URL(env.baseUrl).origin, foreign = [], refused = [];
  page.on('request', (r) => {
    const u = new URL(r.url());
    if (u.protocol !== 'data:' && u.protocol !== 'blob:' && u.origin !== origin) foreign.push(r.url());
  });
  page.on('console', (m) => { if (/Content Security Policy|Refused to/.test(m.text())) refused.push(m.text()); });
  await page.goto(env.baseUrl + pagePath);
  const violations = async () => (await Promise.all(page.frames().map((f) => f.evaluate(() => window.cspViolations ?? [])))).flat();
  return { page, foreign, refused, violations, close: () => context.close() };
}

const policy = (frameOrPage) => frameOrPage.evaluate(() => document.querySelector('meta[http-equiv="Content-Security-Policy"]')?.content ?? '');

function assertStrict(csp, { app }) {
  assert.ok(csp.length > 0, 'the page has a CSP meta tag');
  assert.doesNotMatch(csp, /'unsafe-inline'/);
  assert.doesNotMatch(csp.replace(/'wasm-unsafe-eval'/g, ''), /'unsafe-eval'/);
  assert.match(csp, /default-src 'self'/);
  assert.match(csp, /style-src 'self'(;|$)/, 'no inline styles');
  if (app) assert.doesNotMatch(csp, /https?:\/\//, 'the app names no other origin');
}

async function assertClean(tab, what) {
  assert.deepEqual(await tab.violations(), [], `${what}: no CSP violation`);
  assert.deepEqual(tab.refused, [], `${what}: nothing refused`);
  assert.deepEqual(tab.foreign, [], `${what}: no request to another origin`);
}

test('the lesson page and a step of math run under the policy, KaTeX laid out through the CSSOM', async () => {
  const tab = await openRecorded('#lesson=riemann-hurwitz&step=1');
  try {
    await waitForReady(tab.page);
    await tab.page.evaluate(() => window.bcs.sceneReady);
    await tab.page.waitForFunction(() => document.querySelector('#lesson .katex'));
    assertStrict(await policy(tab.page), { app: true });
    // KaTeX's struts carry their heights as styles: they must be applied, not dropped.
    const struts = await tab.page.evaluate(() => [...document.querySelectorAll('#lesson .katex .strut')].map((s) => s.style.height));
    assert.ok(struts.length > 0 && struts.every((h) => /em$/.test(h)), `math laid out: ${struts.slice(0, 3)}`);
    assert.equal(await tab.page.evaluate(() => document.querySelectorAll('[data-bcs-style]').length), 0, 'every moved style applied');
    await assertClean(tab, 'lesson page');
    // The check can fail: a style attribute set from script is refused and reported.
    await tab.page.evaluate(() => document.body.setAttribute('style', 'outline: 1px solid red'));
    await tab.page.waitForFunction(() => window.cspViolations.length > 0);
    assert.match((await tab.violations())[0], /^style-src/);
  } finally {
    await tab.close();
  }
});

test('the explorer builds, draws and edits a scene under the policy', async () => {
  const tab = await openRecorded('?explore=1');
  try {
    await waitForReady(tab.page);
    await tab.page.evaluate(() => window.bcs.sceneReady);
    assertStrict(await policy(tab.page), { app: true });
    await tab.page.evaluate(async () => {
      await window.bcs.setN(3);
      window.bcs.setLic({ on: true, animate: false });
      await window.bcs.waitFrames(3);
    });
    assert.equal((await tab.page.evaluate(() => window.bcs.sceneState())).N, 3);
    await assertClean(tab, 'explorer');
  } finally {
    await tab.close();
  }
});

test('the embedding example and the app in its frame run under their policies', async () => {
  const tab = await openRecorded('embed_example.html');
  try {
    await tab.page.waitForFunction(() => (window.hostEvents ?? []).some((e) => e.type === 'bcs:step-shown'), null, { timeout: 120_000 });
    assertStrict(await policy(tab.page), { app: false });
    const frame = tab.page.frames().find((f) => f.url().includes('embed=1'));
    assert.ok(frame, 'the lesson frame');
    assertStrict(await policy(frame), { app: true });
    await assertClean(tab, 'embed example');
  } finally {
    await tab.close();
  }
});
