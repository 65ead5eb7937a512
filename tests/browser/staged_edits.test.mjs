// Heavy edits run in steps over many frames (issue 6: "long operations show progress and
// never freeze the page"): while a 40k-face surface is read, factorised and given its
// smoothest field, frames keep being drawn, the progress rises, the camera still answers the
// keyboard, and the result is the verified cover; a cancelled job leaves the scene as it
// was; a job whose step fails rejects with the core's line and keeps the scene.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openScenePage, bridgeAsync, waitFrames } from './harness.mjs';

let env, tab, page;

const scene = () => page.evaluate(() => window.bcs.sceneState());
const run = (name, ...args) => bridgeAsync(page, name, ...args);

before(async () => {
  env = await launch();
  tab = await openScenePage(env);
  page = tab.page;
});

after(async () => {
  await tab?.close();
  await env?.close();
});

test('a 40k-face surface with its smoothest field is built over many frames, with progress', async () => {
  const s0 = await scene();
  // Start the job, then watch it from the page, one animation frame at a time.
  const watch = await page.evaluate(async () => {
    const b = window.bcs;
    const done = b.setScenePrimitiveStaged('torus', 40000);
    const seen = [];
    const frames0 = b.state().frames;
    let yaw0 = null, yaw1 = null, keyed = false;
    for (;;) {
      const s = b.sceneState();
      if (!s.job) break;
      seen.push({ progress: s.job.progress, stepName: s.job.stepName });
      if (keyed && yaw1 === null) yaw1 = b.state().camera.yaw;  // the frame after the key, job still running
      if (!keyed && seen.length >= 2) {
        yaw0 = b.state().camera.yaw;
        document.getElementById('canvas').dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowLeft', bubbles: true }));
        keyed = true;
      }
      await new Promise((r) => requestAnimationFrame(r));
    }
    const final = await done;
    return { seen, frames: b.state().frames - frames0, yaw0, yaw1, final };
  });
  assert.ok(watch.seen.length >= 5, `the job was seen running on ${watch.seen.length} frames`);
  for (let i = 1; i < watch.seen.length; ++i)
    assert.ok(watch.seen[i].progress >= watch.seen[i - 1].progress, 'progress never goes back');
  assert.ok(watch.seen.some((x) => /smoothest field: iteration/.test(x.stepName)), 'the smoothest iterations are steps of their own');
  assert.ok(watch.frames >= 5, `frames were drawn while it ran (${watch.frames})`);
  assert.ok(watch.yaw1 !== null, 'the job still ran on the frame after the key');
  assert.notEqual(watch.yaw1, watch.yaw0, 'the camera answered a key while the job ran');
  const s1 = watch.final;
  assert.equal(s1.mesh.faces, 40000);
  assert.ok(s1.coverBase.F >= 39000, `the 40k-face torus (${s1.coverBase.F} faces)`);
  assert.equal(s1.fieldMode, 'smoothest');
  for (const [name, ok] of Object.entries(s1.cover.checks)) assert.equal(ok, true, `check ${name}`);
  assert.equal(s1.lastJob.ok, true);
  assert.ok(s1.lastJob.steps >= 8, `read, factorise, field, iterations, four cover steps (${s1.lastJob.steps})`);
  assert.equal(s1.canUndo, true);
  // Undo brings back the default scene (staged undo goes through the same path).
  await run('undo');
  const s2 = await scene();
  assert.equal(s2.mesh.faces, s0.mesh.faces);
  assert.equal(s2.cover.chi, s0.cover.chi);
});

test('a cancelled job leaves the scene; a failing one rejects with the core line and keeps it', async () => {
  const s0 = await scene();
  await page.evaluate(() => { window.bcs.setNStaged(7).catch(() => {}); window.bcs.cancelJob(); });
  await waitFrames(page, 3);
  const s1 = await scene();
  assert.equal(s1.job, null);
  assert.equal(s1.N, s0.N, 'cancelled: N unchanged');
  assert.equal(s1.revision, s0.revision);

  const r = await run('setScenePrimitiveStaged', 'klein-bottle', 2000);
  assert.ok(r.error, 'the staged edit rejected');
  assert.match(r.error, /klein-bottle/, r.error);
  const s2 = await scene();
  assert.equal(s2.lastJob.ok, false);
  assert.equal(s2.revision, s0.revision, 'the scene is kept');
  assert.equal(s2.mesh.name, s0.mesh.name);
});
