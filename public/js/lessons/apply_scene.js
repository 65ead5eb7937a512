// Shows a resolved step scene (step_scene.js) in the app through the bridge: the scene JSON
// when the surface, field or layout differ from what is shown (otherwise the student's
// camera stays), then overlays, LIC, construction step, surface mode, tool, fiber and loop trace. Resolves
// once a frame with the new scene has been drawn.
import { sceneJson, sceneParams } from './step_scene.js';

let stepNames = null;  // construction step names, read from the app once

// A construction step given by number or by (the beginning of) its name, as a number.
export function stepIndex(bcs, step) {
  if (typeof step === 'number') return step;
  if (!stepNames) {
    const n = bcs.sceneState().constructionSteps;
    stepNames = [];
    for (let i = 0; i < n; ++i) stepNames.push(bcs.setConstructionStep(i).constructionStepName);
  }
  const want = step.toLowerCase();
  const i = stepNames.findIndex((s) => s.toLowerCase() === want);
  const j = i >= 0 ? i : stepNames.findIndex((s) => s.toLowerCase().startsWith(want));
  if (j < 0) throw new Error(`there is no construction step called '${step}': the steps are ${[...new Set(stepNames.map((s) => s.replace(/ \(\d+\/\d+\)$/, '')))].join(', ')}`);
  return j;
}

const sameParams = (shown, wanted) => {
  const a = JSON.parse(shown);
  delete a.view;
  return JSON.stringify(a) === JSON.stringify(wanted);
};

export async function applyScene(bcs, s, { reducedMotion = false } = {}) {
  const wanted = sceneParams(s);
  const shown = bcs.sceneJson(false);
  if (!sameParams(shown, wanted)) {
    await bcs.loadSceneJson(sceneJson(s));
  } else {
    if (bcs.sceneState().arrangement !== s.arrangement) bcs.setArrangement(s.arrangement);
    if (s.camera) bcs.setCamera(s.camera);
  }
  bcs.setSceneOverlay(s.overlays);
  bcs.setLic({ on: false, animate: false, ...s.lic, ...(reducedMotion ? { animate: false } : {}) });
  bcs.setConstructionStep(stepIndex(bcs, s.step));
  const { mode, ...options } = s.surfaceMode;
  bcs.setSurfaceMode(mode, options);
  bcs.setTool(s.tool);
  if (s.fiber) bcs.fiberAt(s.fiber);
  else bcs.clearFiber();
  bcs.traceLoop(s.loopTrace);
  await bcs.waitFrames(1);
  return bcs.sceneState();
}
