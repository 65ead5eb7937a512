// Long steps of a staged heavy edit in headless Chromium (not a test: prints figures).
// The app runs a staged edit's steps between frames and never splits one, so the longest
// step is how long the page stops answering (issue 12: under about 100 ms). Opens the
// explorer, runs setScenePrimitiveStaged('torus', FACES) (a torus with its smoothest
// field) and prints the step count, the longest step and every step over THRESHOLD ms,
// from state().scene.lastJob.stepMs. Wall times: quote them with the load average.
// Usage: node bench/browser/long_steps_bench.mjs [faces=200000] [thresholdMs=50]
import { loadavg } from 'node:os';
import { launch, openScenePage } from '../../tests/browser/harness.mjs';
import { timeStagedEdit } from './staged_edit.mjs';

const faces = Number(process.argv[2] ?? 200000);
const threshold = Number(process.argv[3] ?? 50);
const env = await launch();
const tab = await openScenePage(env, { width: 1280, height: 720 });
const { page } = tab;
try {
  const load = loadavg()[0];
  const r = await timeStagedEdit(page, 'setScenePrimitiveStaged', 'torus', faces);
  const { job } = r;
  console.log(`staged torus, smoothest field: ${r.F} faces, ${job.steps} steps, longest ${job.longestStepMs.toFixed(1)} ms, ` +
              `compute ${job.totalMs.toFixed(0)} ms, wall ${r.ms.toFixed(0)} ms, ${r.frames} frames drawn meanwhile ` +
              `(load average ${load.toFixed(1)} at the start)`);
  const long = job.stepMs.filter(([, ms]) => ms > threshold);
  console.log(`${long.length} steps over ${threshold} ms:`);
  for (const [stage, ms] of long) console.log(`  ${ms.toFixed(0).padStart(6)} ms  ${stage}`);
  if (tab.problems.length) console.log('console problems:', tab.problems);
} finally {
  await tab.close();
  await env.close();
}
