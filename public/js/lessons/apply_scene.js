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

// Equal as JSON values; the order of keys does not count (the app writes them sorted).
function sameValue(a, b) {
  if (a === b) return true;
  if (typeof a !== 'object' || typeof b !== 'object' || a === null || b === null || Array.isArray(a) !== Array.isArray(b)) return false;
  const ka = Object.keys(a), kb = Object.keys(b);
  return ka.length === kb.length && ka.every((k) => Object.hasOwn(b, k) && sameValue(a[k], b[k]));
}

function shownParams(bcs) {
  const a = JSON.parse(bcs.sceneJson(false));
  delete a.view;
  return a;
}

// Per app: the scene parameters a step last asked for and the app's own scene JSON right
// after it built them. The app writes a scene in its own normal form (singularities sorted,
// defaults filled in), so a step's parameters rarely equal the JSON shown even when they
// describe it; this pair says "that is the scene shown" without copying the app's rules.
const lastBuilt = new WeakMap();

// Records that the app now shows step scene `s` (the page built it itself, or applyScene did).
export function noteSceneShown(bcs, s) {
  lastBuilt.set(bcs, { wanted: JSON.parse(JSON.stringify(sceneParams(s))), shown: shownParams(bcs) });
}

// Whether step scene `s` is what the app shows, the view aside. Then it is not rebuilt: the
// student's camera stays, and the first step does not build again the scene the app has just
// built for it.
export function isSceneShown(bcs, s) {
  const wanted = JSON.parse(JSON.stringify(sceneParams(s)));
  const shown = shownParams(bcs);
  if (sameValue(shown, wanted)) return true;
  const last = lastBuilt.get(bcs);
  return Boolean(last) && sameValue(last.wanted, wanted) && sameValue(last.shown, shown);
}

export async function applyScene(bcs, s, { reducedMotion = false } = {}) {
  if (!isSceneShown(bcs, s)) {
    await bcs.loadSceneJson(sceneJson(s));
    noteSceneShown(bcs, s);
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
