// The scene's bridge methods (spread into the bridge object by bridge.js; web/README.md,
// "Scene"). Commands go through the same call() channel; bytes (sample and user meshes,
// exports) through the app's own embind functions. Every edit returns state().scene.
const samplesUrl = new URL('../samples/', import.meta.url);

function base64url(text) {
  const bytes = new TextEncoder().encode(text);
  let bin = '';
  for (const b of bytes) bin += String.fromCharCode(b);
  return btoa(bin).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

function fromBase64url(s) {
  if (!/^[A-Za-z0-9_-]*$/.test(s)) throw new Error('it is not base64url text');
  const bin = atob(s.replace(/-/g, '+').replace(/_/g, '/') + '==='.slice((s.length + 3) % 4));
  return new TextDecoder('utf-8', { fatal: true }).decode(Uint8Array.from(bin, (c) => c.charCodeAt(0)));
}

const prefersReducedMotion = () => typeof matchMedia !== 'undefined' && matchMedia('(prefers-reduced-motion: reduce)').matches;

export function sceneMethods(call, getApp, waitFrames) {
  // Sets `set` from `from` to `to`: smoothly, one value a frame over `seconds`, or in `steps`
  // steps each shown for a few frames (reduced motion).
  const play = async (set, from, to, steps, seconds) => {
    const frames = steps || Math.max(2, Math.round(60 * seconds));
    for (let i = 1; i <= frames; ++i) {
      set(from + (to - from) * (i / frames));
      await waitFrames(steps ? 20 : 1);
    }
  };

  const result = (text) => {
    const r = JSON.parse(text);
    if (!r.ok) throw new Error(r.error);
    return r.value;
  };
  const fetchSample = async (name) => {
    const res = await fetch(new URL(name, samplesUrl));
    if (!res.ok) throw new Error(`cannot fetch the sample mesh ${name} (HTTP ${res.status})`);
    return new Uint8Array(await res.arrayBuffer());
  };
  // A heavy edit: say so, let the page draw that, then run it.
  const working = async (what, fn) => {
    const status = typeof document !== 'undefined' && document.getElementById('status');
    if (status) { status.textContent = `working: ${what}...`; status.hidden = false; }
    await new Promise((resolve) => requestAnimationFrame(() => resolve()));
    try { return await fn(); } finally { if (status) status.hidden = true; }
  };
  // A realization that places the vertices itself, measured now when small (the app measures
  // it on its next frame too): its chi, genus and self-intersections are then in the state.
  const measuredIfSmall = (s) => {
    const r = s.realization;
    const placed = r && (r.mode === 'laplacian' || r.mode === 'tubes' || r.handles > 0 || r.animation.kind !== 'none');
    return placed && !r.measured && r.coverFaces <= 80000 ? call('measureRealization') : s;
  };
  // Waits, a frame at a time, for a staged edit (state().scene.job) to end, showing its stage
  // on the page; resolves with state().scene, or rejects with the edit's one-line error.
  const untilJobDone = async () => {
    const status = typeof document !== 'undefined' && document.getElementById('status');
    for (;;) {
      const s = call('sceneState');
      if (!s.job) {
        if (status) status.hidden = true;
        if (!s.lastJob.ok) throw new Error(s.lastJob.error);
        return measuredIfSmall(s);
      }
      if (status) { status.textContent = `working: ${s.job.stepName} (${Math.round(100 * s.job.progress)}%)`; status.hidden = false; }
      await waitFrames(1);
    }
  };
  const staged = (name, args = {}) => { call(name, { ...args, staged: true }); return untilJobDone(); };
  const loadSceneJson = async (text) => {
    let parsed = null;
    try { parsed = JSON.parse(text); } catch { /* the core says what is wrong */ }
    if (parsed?.mesh?.kind === 'sample') {
      const bytes = await fetchSample(String(parsed.mesh.name));
      return result(getApp().sceneApplyJson(text, bytes));
    }
    return call('loadSceneJson', { json: text });
  };
  const scene = {
    showScene: (on = true) => call('showScene', { on }),
    sceneState: () => call('sceneState'),
    setN: (N) => call('setN', { N }),
    smoothest: () => call('smoothest'),
    prescribed: () => call('prescribed'),
    addPair: (plus, minus) => call('addPair', { plus, minus }),
    moveSingularity: (from, to) => call('moveSingularity', { from, to }),
    removePair: (a, b) => call('removePair', { a, b }),
    mergeSingularities: (a, b) => call('mergeSingularities', { a, b }),
    splitSingularity: (v, part, to) => call('splitSingularity', { v, part, to }),
    setHolonomy: (i, k) => call('setHolonomy', { i, k: k ?? null }),
    setSeedFace: (face) => call('setSeedFace', { face }),
    undo: () => call('undo'),
    redo: () => call('redo'),
    setScenePrimitive: (name, faces) => call('setScenePrimitive', faces === undefined ? { name } : { name, faces }),
    setArrangement: (arrangement) => call('setArrangement', { arrangement }),
    setRealization: (options) => call('setRealization', options),
    setLayerTransform: (layer, t) => call('setLayerTransform', { layer, ...t }),
    resetLayerTransforms: () => call('resetLayerTransforms'),
    // The realization (web/README.md, "Realization"): each resolves with state().scene once
    // built (heavy ones run as a job over the next frames) and measured.
    setConnectionThreshold: (radii) => staged('setConnectionThreshold', { radii }),
    moveStation: (component, position) => call('moveStation', { component, position }),
    rerouteTube: (component, layer, stroke) => call('rerouteTube', { component, layer, stroke }),
    resetTubeLayout: () => call('resetTubeLayout'),
    realizationParts: () => call('realizationParts'),
    useDefaultHandles: () => staged('useDefaultHandles'),
    setDeformationHandles: (handles) => staged('setDeformationHandles', { handles }),
    setHandleMotion: (handle, motion) => call('setHandleMotion', { handle, ...motion }),
    measureRealization: () => staged('measureRealization'),
    // The cover tools (web/README.md, "Cover tools"): where parts show on screen, the part
    // under a pixel, the handle selection and making it a handle.
    stationScreen: (component) => call('stationScreen', { component }),
    coverFaceScreen: (face) => call('coverFaceScreen', { face }),
    partAt: (x, y) => call('partAt', { x, y }),
    partFaces: (part, { layer = -1, component = -1 } = {}) => call('partFaces', { part, layer, component }),
    gizmoScreen: () => call('gizmoScreen'),
    selectHandleFaces: (faces, add = false) => call('selectHandleFaces', { faces, add }),
    clearHandleSelection: () => call('clearHandleSelection'),
    makeHandle: () => staged('makeHandle'),
    realizationState: () => call('sceneState').realization,
    // The animation: {kind: 'ramification' | 'handle' | 'none', t, vertex | loop, sizes...}.
    setAnimation: (params) => staged('setAnimation', params),
    setAnimationT: (t) => call('setAnimationT', { t }),
    // What to inflate by cover face (of the realized cover): the nearest ramification point or loop.
    animateAt: (face) => staged('animateAt', { face }),
    // Plays t from where it is to `to` over `seconds` (one undo step); with reduced motion in
    // four steps, each shown for a few frames, not smooth play. Resolves with state().scene.
    playAnimation: async ({ to = 1, seconds = 1.5, reducedMotion = prefersReducedMotion() } = {}) => {
      const from = call('sceneState').realization.animation.t;
      call('beginGesture');
      try {
        await play((t) => call('setAnimationT', { t }), from, to, reducedMotion ? 4 : 0, seconds);
      } finally { call('endGesture'); }
      return call('sceneState');
    },
    // The loop round the inflated ramification point (state().scene.loopTrace): a marker `at`
    // (0 .. 1) of the way round it, its shadow drawn on the base; null: no loop.
    traceLoop: (at) => call('traceLoop', { at }),
    // Moves the marker from where it is (0 without a loop) to `to` over `seconds`; with
    // reduced motion in quarter turns of the shadow round the base point. View state: no undo step.
    playLoopTrace: async ({ to = 1, seconds = 4, reducedMotion = prefersReducedMotion() } = {}) => {
      const trace = call('sceneState').loopTrace;
      const from = trace && trace.at < to ? trace.at : 0;
      const e = trace ? trace.e : call('traceLoop', { at: from }).loopTrace?.e ?? 1;
      await play((at) => call('traceLoop', { at }), from, to, reducedMotion ? 4 * e : 0, seconds);
      return call('sceneState');
    },
    setConstructionStep: (step) => call('setConstructionStep', { step }),
    setTool: (tool) => call('setTool', { tool }),
    // Cut-graph edits: the click form (face + the edge beside the click) or an explicit kind.
    editCutGraph: (face, edge, kind) => call('editCutGraph', kind === undefined ? { face, edge } : { face, edge, kind }),
    clearCutEdits: () => call('clearCutEdits'),
    cutGraph: () => call('cutGraph'),
    clearFiber: () => call('clearFiber'),
    // Pins the fiber over a base vertex or a base face's centre with no screen point:
    // fiberAt({vertex}) or fiberAt({face}); returns state().scene.
    fiberAt: (where) => call('fiberAt', where),
    // Overlay toggles: {cutGraph, essential, loops, glyphs, directions} (any of them).
    setSceneOverlay: (flags) => call('setSceneOverlay', flags),
    // What a click at canvas CSS pixel (x, y) highlights: state().scene.fiber.
    pickFiber: (x, y) => { call('pick', { x, y }); return call('sceneState').fiber; },
    baseVertexWorld: (vertex) => call('baseVertexWorld', { vertex }),
    faceWorld: (face, layer = 0) => call('baseFaceWorld', { face, layer }),
    timings: () => call('timings'),
    sceneJson: (includeMesh = true) => call('sceneJson', { includeMesh }),
    loadSceneJson,
    // Heavy edits in steps over the next frames (the page stays live, state().scene.job shows
    // the progress); each resolves with state().scene or rejects with the one-line error.
    setNStaged: (N) => staged('setN', { N }),
    smoothestStaged: () => staged('smoothest'),
    setScenePrimitiveStaged: (name, faces) => staged('setScenePrimitive', faces === undefined ? { name } : { name, faces }),
    cancelJob: () => call('cancelJob'),
    loadSample: (name) => working(`opening ${name}`, async () => {
      result(getApp().sceneLoadMesh('sample', name, await fetchSample(name), true));
      return untilJobDone();
    }),
    loadMeshFile: (name, bytes) => working(`opening ${name}`, async () => {
      result(getApp().sceneLoadMesh('file', name, bytes, true));
      return untilJobDone();
    }),
    // The page's address with ?scene= (base64url of the scene JSON; meshes by reference).
    sceneUrl: (base = (typeof location !== 'undefined' ? location.href : 'http://localhost/')) => {
      const text = call('sceneJson', { includeMesh: false });
      if (JSON.parse(text).mesh.kind === 'file')
        throw new Error('a scene on a mesh file you opened cannot be put in a link: download the scene file instead');
      const url = new URL(base);
      url.searchParams.set('scene', base64url(text));
      return url.href;
    },
    // Opens the scene of a ?scene= value; a broken one throws one line (the scene is kept).
    openSceneParam: async (value) => {
      let text;
      try { text = fromBase64url(value); } catch (e) { throw new Error(`the scene in this link is broken (${e.message}): keeping the scene shown`); }
      try { return await loadSceneJson(text); } catch (e) { throw new Error(`the scene in this link is broken (${e.message}): keeping the scene shown`); }
    },
    coverGlb: () => new Uint8Array(getApp().sceneCoverGlb()),
    // 'as-shown' (default: the positions on screen, the realization's) or 'exact' (colocated).
    coverObj: (positions = 'as-shown') => call('coverObj', { positions }),
    // Runs the repair the last refused mesh offers (the message's button), staged like a load.
    applyRepair: () => working('repairing the mesh', () => { call('applyRepair'); return untilJobDone(); }),
    // Cover layers coloured by 'layer' (each its own) or by 'component' (one colour per component).
    setColourBy: (by) => call('setColourBy', { by }),
  };
  return scene;
}
