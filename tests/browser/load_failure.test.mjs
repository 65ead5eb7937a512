// A broken deployment never gives a blank page: without app.wasm (or with a corrupt one)
// the bridge's `ready` rejects with the reason and the page shows it in its message area.
import { test, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { launch, openPage, root } from './harness.mjs';

const dirs = [];
after(() => dirs.forEach((d) => fs.rmSync(d, { recursive: true, force: true })));

function publicCopy(breakWasm) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'bcs-public-'));
  dirs.push(dir);
  fs.cpSync(path.join(root, 'public'), dir, { recursive: true });
  breakWasm(path.join(dir, 'app.wasm'));
  return dir;
}

for (const [name, breakWasm] of [
  ['missing app.wasm', (f) => fs.rmSync(f)],
  ['corrupt app.wasm', (f) => fs.writeFileSync(f, fs.readFileSync(f).subarray(0, 4096))],
]) {
  test(`${name}: ready rejects and the page says why`, async () => {
    const env = await launch({ publicDir: publicCopy(breakWasm) });
    try {
      const tab = await openPage(env);
      await tab.page.waitForFunction(() => window.bcs !== undefined);
      const outcome = await tab.page.evaluate(() => window.bcs.ready.then(() => 'resolved', (e) => `rejected: ${e.message}`));
      assert.match(outcome, /^rejected: the app could not start/);
      await tab.page.locator('#message').waitFor({ state: 'visible' });
      assert.match(await tab.page.locator('#message-text').textContent(), /the app could not start/);
      assert.equal(await tab.page.locator('#status').isVisible(), false, 'the loading notice is gone');
      await tab.close();
    } finally {
      await env.close();
    }
  });
}
