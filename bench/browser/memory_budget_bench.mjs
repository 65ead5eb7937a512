// Issue 12's figure: the largest N a 300 MB budget (?memory=300, a phone's) allows on a
// 10k-face torus, and the message shown just above it. Asks for an N far too large, builds
// the largest N the refusal offers, then asks for one more. Prints the load average first.
// Usage: node bench/browser/memory_budget_bench.mjs [MB]
import os from 'node:os';
import { launch, openPage, waitForReady } from '../../tests/browser/harness.mjs';

const mb = Number(process.argv[2] ?? 300);
console.log(`load average ${os.loadavg().map((x) => x.toFixed(1)).join(' ')}; budget ${mb} MB`);
const env = await launch();
const tab = await openPage(env, { pagePath: `?explore=1&memory=${mb}` });
try {
  await waitForReady(tab.page, 600_000);
  const r = await tab.page.evaluate(async () => {
    const b = window.bcs;
    await b.sceneReady;
    await b.setScenePrimitiveStaged('torus', 10000);
    const tryN = async (N) => {
      const t0 = performance.now();
      try { const s = await b.setNStaged(N); return { N, built: s.cover.F, ms: Math.round(performance.now() - t0), memory: b.state().memory }; }
      catch (e) { return { N, refused: e.message }; }
    };
    const far = await tryN(1000);
    const n = Number(far.refused?.match(/try N <= (\d+)/)?.[1]);
    return { faces: b.sceneState().fieldMesh.F, far, largest: n ? await tryN(n) : null, above: n ? await tryN(n + 1) : null };
  });
  console.log(JSON.stringify(r, null, 1));
} finally {
  await tab.close();
  await env.close();
}
