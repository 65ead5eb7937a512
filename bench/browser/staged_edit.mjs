// One staged edit timed in the page, shared by the browser benches: runs the bridge's
// staged method `name(...args)` and returns its wall time, the frames drawn meanwhile, the
// input mesh's face count, the cover's face count and the job's figures (lastJob: steps,
// longestStepMs, totalMs, stepMs as [step name, ms] pairs).
export function timeStagedEdit(page, name, ...args) {
  return page.evaluate(async ([n, a]) => {
    const b = window.bcs;
    const f0 = b.state().frames, t0 = performance.now();
    await b[n](...a);
    const s = b.state();
    return { ms: performance.now() - t0, frames: s.frames - f0, F: s.scene.inputMesh.F, coverF: s.scene.cover.F, job: s.scene.lastJob };
  }, [name, args]);
}
