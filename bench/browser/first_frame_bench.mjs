// First frame and scene after navigation (issue 13, defect 14; goal: a surface drawn within
// 1.5 s, the scene within 2 s, headless, localhost). Not a test: prints figures. Over several
// fresh loads of the explorer (a new browser context each, so nothing is cached), from the
// navigation's start (performance.now() = 0):
//   - response of app.wasm (fetched), the first frame the app drew with a surface in it (the
//     page's mark `bcs-first-surface`, or, on a page that sets none, the first frame drawn:
//     the app's first frame always has its surface), `ready`, and `sceneReady` (the page's
//     mark `bcs-scene-shown`);
// then the median and range of each. Usage:
//   node bench/browser/first_frame_bench.mjs [loads] [publicDir]
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { launch, root } from '../../tests/browser/harness.mjs';

const loads = Number(process.argv[2] ?? 7);
const publicDir = path.resolve(process.argv[3] ?? path.join(root, 'public'));
const env = await launch({ publicDir });

// Runs before the page's scripts: notes when `ready` resolves and the first frame the bridge
// reports (for pages that set no `bcs-first-surface` mark themselves), as they happen.
const firstFrameProbe = () => {
  const watch = () => {
    if (!window.bcs) { requestAnimationFrame(watch); return; }
    const off = window.bcs.onFrame(() => { window.__firstFrameMs ??= performance.now(); off(); });
    window.bcs.ready.then(() => { window.__readyMs = performance.now(); }, () => {});
  };
  requestAnimationFrame(watch);
};

const rows = [];
try {
  for (let i = 0; i < loads; ++i) {
    const context = await env.browser.newContext({ viewport: { width: 1280, height: 800 } });
    await context.addInitScript(firstFrameProbe);
    const page = await context.newPage();
    await page.goto(env.baseUrl + '?explore=1');
    await page.waitForFunction(() => window.bcs !== undefined);
    rows.push(await page.evaluate(async () => {
      await window.bcs.sceneReady;
      const mark = (name) => performance.getEntriesByName(name, 'mark')[0]?.startTime ?? null;
      const wasm = performance.getEntriesByType('resource').find((e) => e.name.endsWith('/app.wasm'));
      return {
        wasm: wasm ? wasm.responseEnd : null,
        surface: mark('bcs-first-surface') ?? window.__firstFrameMs ?? null,
        ready: window.__readyMs ?? null,
        scene: mark('bcs-scene-shown'),
      };
    }));
    await context.close();
  }
} finally {
  await env.close();
}

const wasmBytes = fs.statSync(path.join(publicDir, 'app.wasm')).size;
console.log(`${publicDir}: app.wasm ${(wasmBytes / 1e6).toFixed(2)} MB, app.js ${(fs.statSync(path.join(publicDir, 'app.js')).size / 1e3).toFixed(0)} kB`);
console.log(`load average ${os.loadavg().map((x) => x.toFixed(2)).join(' ')} on ${os.cpus().length} cores (figures under load are unreliable)`);
const columns = [['wasm', 'app.wasm fetched'], ['surface', 'first surface'], ['ready', 'ready'], ['scene', 'sceneReady']];
console.log(['load', ...columns.map(([, t]) => t)].map((t) => t.padStart(22)).join(''));
rows.forEach((r, i) => console.log([String(i + 1), ...columns.map(([k]) => (r[k] === null ? '-' : `${r[k].toFixed(0)} ms`))].map((t) => t.padStart(22)).join('')));
const stats = (k) => {
  const v = rows.map((r) => r[k]).filter((x) => x !== null).sort((a, b) => a - b);
  return v.length ? `${v[Math.floor(v.length / 2)].toFixed(0)} ms (${v[0].toFixed(0)}-${v[v.length - 1].toFixed(0)})` : '-';
};
console.log(['median', ...columns.map(([k]) => stats(k))].map((t) => t.padStart(22)).join(''));
console.log(`goal: first surface <= 1500 ms, sceneReady <= 2000 ms after navigation`);
