// First frame and scene after navigation (issue 13, defect 14; goal: a surface drawn within
// 1.5 s, the scene within 2 s, headless, localhost). Not a test: prints figures. Over several
// fresh loads of the explorer (a new browser context each, so nothing is cached), from the
// navigation's start (performance.now() = 0):
//   - response of app.wasm (fetched), the wasm instantiated (`bcs-wasm-instantiated`), the app started (mark `bcs-app-started`: the wasm
//     compiled and main() ran, so the App exists), the first frame the app drew with a surface in it (the
//     page's mark `bcs-first-surface`, or, on a page that sets none, the first frame drawn:
//     the app's first frame always has its surface), `ready`, and `sceneReady` (the page's
//     mark `bcs-scene-shown`);
// then the median and range of each. Several public folders (builds to compare) take turns
// load by load, so a change in the machine's load hits them alike. Usage:
//   node bench/browser/first_frame_bench.mjs [loads] [publicDir ...]
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { launch, root } from '../../tests/browser/harness.mjs';

const loads = Number(process.argv[2] ?? 7);
const publicDirs = (process.argv.length > 3 ? process.argv.slice(3) : [path.join(root, 'public')]).map((d) => path.resolve(d));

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

async function load(env) {
  const context = await env.browser.newContext({ viewport: { width: 1280, height: 800 } });
  await context.addInitScript(firstFrameProbe);
  const page = await context.newPage();
  await page.goto(env.baseUrl + '?explore=1');
  await page.waitForFunction(() => window.bcs !== undefined);
  const row = await page.evaluate(async () => {
    await window.bcs.sceneReady;
    const mark = (name) => performance.getEntriesByName(name, 'mark')[0]?.startTime ?? null;
    const wasm = performance.getEntriesByType('resource').find((e) => e.name.endsWith('/app.wasm'));
    return {
      wasm: wasm ? wasm.responseEnd : null,
      instantiated: mark('bcs-wasm-instantiated'),
      started: mark('bcs-app-started'),
      surface: mark('bcs-first-surface') ?? window.__firstFrameMs ?? null,
      ready: window.__readyMs ?? null,
      scene: mark('bcs-scene-shown'),
    };
  });
  await context.close();
  return row;
}

const envs = [];
const rows = publicDirs.map(() => []);
try {
  for (const publicDir of publicDirs) envs.push(await launch({ publicDir }));
  for (let i = 0; i < loads; ++i)
    for (let d = 0; d < envs.length; ++d) rows[d].push(await load(envs[d]));
} finally {
  for (const env of envs) await env.close();
}

console.log(`load average ${os.loadavg().map((x) => x.toFixed(2)).join(' ')} on ${os.cpus().length} cores (figures under load are unreliable)`);
const columns = [['wasm', 'app.wasm fetched'], ['instantiated', 'wasm instantiated'], ['started', 'app started'], ['surface', 'first surface'], ['ready', 'ready'], ['scene', 'sceneReady']];
const line = (cells) => console.log(cells.map((t) => t.padStart(22)).join(''));
const ms = (x) => (x === null ? '-' : `${x.toFixed(0)} ms`);
publicDirs.forEach((dir, d) => {
  const size = (f) => fs.statSync(path.join(dir, f)).size;
  console.log(`\n${dir}: app.wasm ${(size('app.wasm') / 1e6).toFixed(2)} MB, app.js ${(size('app.js') / 1e3).toFixed(0)} kB`);
  line(['load', ...columns.map(([, t]) => t)]);
  rows[d].forEach((r, i) => line([String(i + 1), ...columns.map(([k]) => ms(r[k]))]));
  const stats = (k) => {
    const v = rows[d].map((r) => r[k]).filter((x) => x !== null).sort((a, b) => a - b);
    return v.length ? `${v[Math.floor(v.length / 2)].toFixed(0)} (${v[0].toFixed(0)}-${v[v.length - 1].toFixed(0)})` : '-';
  };
  line(['median (range) ms', ...columns.map(([k]) => stats(k))]);
});
console.log('goal: first surface <= 1500 ms, sceneReady <= 2000 ms after navigation');
