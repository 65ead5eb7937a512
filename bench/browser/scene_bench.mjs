// Scene figures in headless Chromium + SwiftShader (not a test: prints figures).
//  1. Singularity drag -> updated cover buffers uploaded: the bridge's moveSingularity on a
//     ~10k-face torus with N = 4 (core re-solve + cover rebuild + verification + GPU upload,
//     glFinish included; no frame is drawn, so SwiftShader's raster is excluded). Median of 9.
//  2. Frame time of the 4-fold cover of a ~20k-face torus (80k triangles), shaded and dual
//     depth peeled with 4 passes, and the ratio (20 frames after 5 warm-up, 1280x720).
//  3. Staged heavy edits (what the panel's surface and N choices run): a 40k-face torus with
//     its smoothest field, then N = 12 on it: steps, longest step (the longest the page
//     stops answering), total time, frames drawn meanwhile.
// Usage: node bench/browser/scene_bench.mjs [dragFaces] [frameFaces] [stagedFaces]
import { launch, openScenePage, waitFrames } from '../../tests/browser/harness.mjs';
import { timeStagedEdit } from './staged_edit.mjs';

const dragFaces = Number(process.argv[2] ?? 10000);
const frameFaces = Number(process.argv[3] ?? 20000);
const stagedFaces = Number(process.argv[4] ?? 40000);
const env = await launch();
const tab = await openScenePage(env, { width: 1280, height: 720 });
const { page } = tab;
try {
  const drag = await page.evaluate((faces) => {
    const b = window.bcs;
    b.setScenePrimitive('torus', faces);
    b.setN(4);
    let s = b.addPair(0, Math.floor(b.sceneState().inputMesh.V / 2));
    const times = [], parts = [];
    let v = s.singularities[0].vertex;
    for (let i = 1; i <= 9; ++i) {
      const to = v + 1;
      const t0 = performance.now();
      b.moveSingularity(v, to);
      times.push(performance.now() - t0);
      parts.push(b.timings());
      v = to;
    }
    s = b.sceneState();
    const med = (a) => [...a].sort((x, y) => x - y)[a.length >> 1];
    return { F: s.inputMesh.F, coverF: s.cover.F, total: med(times), edit: med(parts.map((p) => p.editMs)),
             upload: med(parts.map((p) => p.uploadMs)), build: med(parts.map((p) => p.buildMs)), verify: med(parts.map((p) => p.verifyMs)) };
  }, dragFaces);
  console.log(`drag -> uploaded cover: ${drag.F}-face torus, N = 4 (${drag.coverF} cover faces): ${drag.total.toFixed(1)} ms median ` +
              `(core edit ${drag.edit.toFixed(1)} ms of which cover build ${drag.build.toFixed(1)} + verify ${drag.verify.toFixed(1)}; upload ${drag.upload.toFixed(1)} ms)`);
  await page.evaluate((faces) => {
    const b = window.bcs;
    b.setScenePrimitive('torus', faces);
    b.setN(4);
    b.setArrangement('cover');
    b.setPanelsVisible(false);
  }, frameFaces);
  const s = await page.evaluate(() => window.bcs.state());
  const time = async (mode, options = {}) => {
    await page.evaluate(([m, o]) => window.bcs.setSurfaceMode(m, o), [mode, options]);
    await waitFrames(page, 5);
    const t0 = await page.evaluate(() => performance.now());
    await waitFrames(page, 20);
    return ((await page.evaluate(() => performance.now())) - t0) / 20;
  };
  const shaded = await time('opaque');
  const peeled = await time('peeling', { peels: 4, opacity: 0.5 });
  console.log(`frame: 4-fold cover of a ${s.scene.inputMesh.F}-face torus (${s.scene.cover.F} triangles), ${s.canvas.width}x${s.canvas.height}, ${s.gl.renderer}`);
  console.log(`  shaded ${shaded.toFixed(1)} ms/frame, peeled (4 passes) ${peeled.toFixed(1)} ms/frame, ratio ${(peeled / shaded).toFixed(2)}`);
  for (const [what, edit] of [[`${stagedFaces}-face torus, smoothest field`, ['setScenePrimitiveStaged', 'torus', stagedFaces]],
                              ['N = 12 on it', ['setNStaged', 12]]]) {
    const r = await timeStagedEdit(page, ...edit);
    console.log(`staged: ${what} (${r.coverF} cover faces): ${r.job.steps} steps, longest ${r.job.longestStepMs.toFixed(1)} ms, ` +
                `compute ${r.job.totalMs.toFixed(0)} ms, wall ${r.ms.toFixed(0)} ms, ${r.frames} frames drawn meanwhile`);
    console.log('  ' + r.job.stepMs.map(([stage, ms]) => `${stage}: ${ms.toFixed(0)}`).join('; '));
  }
  if (tab.problems.length) console.log('console problems:', tab.problems);
} finally {
  await tab.close();
  await env.close();
}
