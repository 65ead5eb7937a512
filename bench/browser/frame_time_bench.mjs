// Frame time per surface mode in headless Chromium + SwiftShader (not a test: prints figures).
// Scene: the torus at ~20k faces drawn as 4 layers (a stand-in for a 4-fold cover of a
// 20k-face mesh: 80k triangles), 1280x720 page. Each figure is the wall time per frame over
// 20 frames after 5 warm-up frames, as the page draws them (requestAnimationFrame paced, so
// never below ~16.7 ms). Usage: node bench/browser/frame_time_bench.mjs [faces] [layers]
import { launch, openScenePage, state, waitFrames, bridge } from '../../tests/browser/harness.mjs';

const faces = Number(process.argv[2] ?? 20000);
const layerCount = Number(process.argv[3] ?? 4);
const env = await launch();
const tab = await openScenePage(env, { width: 1280, height: 720 });
const { page } = tab;
try {
  await bridge(page, 'setMesh', 'torus', faces);
  const layers = Array.from({ length: layerCount }, (_, i) => ({ translate: [0.25 * i, 0, 0.1 * i] }));
  await bridge(page, 'setLayers', layers);
  const s = await state(page);
  console.log(`scene: ${layerCount} x ${s.F} faces = ${layerCount * s.F} triangles, canvas ${s.canvas.width}x${s.canvas.height}, ${s.gl.renderer} / ${s.gl.version}`);
  const time = async (mode, options = {}) => {
    await bridge(page, 'setSurfaceMode', mode, options);
    await waitFrames(page, 5);
    const t0 = await page.evaluate(() => performance.now());
    await waitFrames(page, 20);
    const t1 = await page.evaluate(() => performance.now());
    return (t1 - t0) / 20;
  };
  const opaque = await time('opaque');
  const peeled = await time('peeling', { peels: 4, opacity: 0.5 });
  const blended = await time('blending', { opacity: 0.5 });
  const row = (name, ms) => console.log(`${name.padEnd(22)} ${ms.toFixed(1).padStart(7)} ms/frame   ${(ms / opaque).toFixed(2)} x opaque`);
  row('opaque (shaded)', opaque);
  row('depth peeling, 4 peels', peeled);
  row('plain blending', blended);
  if (tab.problems.length) console.log('console problems:', tab.problems);
} finally {
  await tab.close();
  await env.close();
}
