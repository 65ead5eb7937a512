// Frame time of LIC against plain shading in headless Chromium + SwiftShader (not a test:
// prints figures). Scene: the torus at ~20k faces, once and as 4 layers (a stand-in for a
// 4-fold cover: 80k triangles), 1280x720 page. Each figure is the wall time per frame over
// 20 frames after 5 warm-up frames (requestAnimationFrame paced, so never below ~16.7 ms).
// Usage: node bench/browser/lic_frame_time_bench.mjs [faces] [width] [height]
import { launch, openPage, waitForReady, state, waitFrames, bridge } from '../../tests/browser/harness.mjs';

const faces = Number(process.argv[2] ?? 20000);
const width = Number(process.argv[3] ?? 1280), height = Number(process.argv[4] ?? 720);
const env = await launch();
const tab = await openPage(env, { viewport: { width, height } });
const { page } = tab;
try {
  await waitForReady(page);
  await bridge(page, 'setPanelsVisible', false);
  await bridge(page, 'setMesh', 'torus', faces);
  const time = async () => {
    await waitFrames(page, 5);
    const t0 = await page.evaluate(() => performance.now());
    await waitFrames(page, 20);
    const t1 = await page.evaluate(() => performance.now());
    return (t1 - t0) / 20;
  };
  for (const layerCount of [1, 4]) {
    const layers = layerCount === 1 ? [] : Array.from({ length: layerCount }, (_, i) => ({ translate: [0.25 * i, 0, 0.1 * i] }));
    await bridge(page, 'setLayers', layers);
    const s = await state(page);
    console.log(`scene: ${layerCount} x ${s.F} faces, canvas ${s.canvas.width}x${s.canvas.height}, ${s.gl.renderer}`);
    await bridge(page, 'setLic', { on: false });
    await bridge(page, 'setSurfaceMode', 'opaque');
    const opaque = await time();
    const row = (name, ms) => console.log(`  ${name.padEnd(30)} ${ms.toFixed(1).padStart(7)} ms/frame   ${(ms / opaque).toFixed(2)} x shaded`);
    row('shaded (opaque)', opaque);
    for (const [name, lic] of [['LIC, N = 1 (1 line family)', { field: 'parallels', N: 1 }],
                               ['LIC, N = 4 (2 line families)', { field: 'parallels', N: 4 }]]) {
      await bridge(page, 'setLic', { on: true, animate: true, ...lic });
      row(name, await time());
    }
  }
  await bridge(page, 'setLic', { on: false });
  if (tab.problems.length) console.log('console problems:', tab.problems);
} finally {
  await tab.close();
  await env.close();
}
