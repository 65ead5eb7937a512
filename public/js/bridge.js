// The JS bridge: the only way tests, lessons and host pages talk to the app (documented in
// web/README.md). startApp() loads app.js/app.wasm onto a canvas and returns the bridge
// object at once; everything but `ready` needs `await bridge.ready` first.
import { forwardInput } from './input.js';
import { attachTextEntry } from './text_entry.js';
import { sceneMethods } from './scene_bridge.js';
import { moduleRecovery } from './module_recovery.js';

// The wasm compiles while app.js and the page's modules still load: streaming compilation
// (application/wasm) of the bytes as they arrive, instead of after app.js has run. Compiled
// once per page: a restarted module (see startApp) is a new instance of the same module.
function compileEarly(appUrl) {
  const compiled = WebAssembly.compileStreaming(fetch(new URL('app.wasm', appUrl), { credentials: 'same-origin' }));
  compiled.catch(() => {});  // reported through each instance's compileFailure
  // The factory's instantiateWasm hook for one instance, and a promise that rejects if
  // compiling or instantiating fails.
  return () => {
    let failed;
    const compileFailure = new Promise((_, reject) => { failed = reject; });
    const instantiateWasm = (imports, receiveInstance) => {
      compiled.then((module) => WebAssembly.instantiate(module, imports).then((instance) => receiveInstance(instance, module)))
        .catch((e) => failed(e));
      return {};  // asynchronous: receiveInstance gets the exports
    };
    return { instantiateWasm, compileFailure };
  };
}

// Frames drawn as the app reports them: waits for a frame count, per-frame listeners, and
// screenshots read inside the frame that draws them.
function frameTracker(canvas) {
  let frames = 0;
  let base = 0;  // frames drawn by modules lost before this one (a restarted module counts from 0)
  let waiters = [];
  let grabs = [];  // screenshot requests, served right after the next frame is drawn
  let surfaceMarked = false;
  const listeners = new Set();
  return {
    listeners,
    drawn(n, surfaces) {
      frames = base + n;
      // For the first-frame benchmark and test: the first frame with a surface in it.
      if (!surfaceMarked && surfaces > 0) { surfaceMarked = true; performance.mark('bcs-first-surface'); }
      waiters = waiters.filter((w) => (frames >= w.target ? (w.resolve(frames), false) : true));
      listeners.forEach((fn) => fn(frames));
      // The drawing buffer is readable only until the browser presents it (no
      // preserveDrawingBuffer, which would cost every frame): read it now, inside the frame.
      if (grabs.length) {
        const url = canvas.toDataURL('image/png');
        grabs.forEach((resolve) => resolve(url));
        grabs = [];
      }
    },
    // Resolves once `count` more frames have been drawn (the caller asks the app for them).
    after: (count) => new Promise((resolve) => waiters.push({ target: frames + count, resolve })),
    nextImage: () => new Promise((resolve) => grabs.push(resolve)),
    // A restarted module draws on `fresh` and counts its frames from 0: frames go on counting.
    restarted(fresh) { canvas = fresh; base = frames; },
  };
}

// What the page says of a trap (a RuntimeError: "unreachable", "memory access out of bounds").
const trapReason = (e) => `a fault inside the app: ${e?.message ?? e}`;

// Imports app.js and runs its factory on the canvas with the page's hooks; resolves with the
// module once main() has run, or rejects with a one-line reason. Once it runs, an abort
// inside it (std::abort, a failed assertion: Module.onAbort) or an exception out of its
// animation loop (a trap: Emscripten passes it to Module.quit) is onLost(reason).
async function loadApp({ appUrl, instance, canvas, options, onFrameDrawn, showMessage, hideMessage, applyRepair, onLost }) {
  const { instantiateWasm, compileFailure } = instance();
  let factory;
  try {
    factory = (await import(appUrl)).default;
  } catch (e) {
    throw new Error(`cannot load the app (${appUrl}): ${e.message}`);
  }
  let aborted = null;
  let running = false;
  performance.mark('bcs-app-imported');  // for the first-frame benchmark: app.js is here
  const app = await Promise.race([compileFailure, factory({
    instantiateWasm,
    // For the first-frame benchmark: the wasm is instantiated, main() (the App) comes next.
    onRuntimeInitialized: () => performance.mark('bcs-wasm-instantiated'),
    canvas,
    bcsOptions: options,
    onFrameDrawn,
    onAppError: (text, repairLabel) => showMessage(text, repairLabel ? { repair: { label: repairLabel, run: applyRepair } } : {}),
    onAppNote: (text) => showMessage(text, { note: true }),
    onAppEditDone: () => hideMessage(),
    onAbort: (what) => { aborted = String(what ?? '') || 'an abort inside the app'; if (running) onLost(aborted); },
    quit: (status, thrown) => { if (!running) throw thrown; onLost(trapReason(thrown)); },
    print: (text) => console.log(text),
    printErr: (text) => console.error(text),
  })]).catch((e) => {
    throw new Error(`the app could not start: ${aborted || e.message || e}`);
  });
  running = true;
  performance.mark('bcs-app-started');  // the wasm compiled, main() ran (the App exists)
  return app;
}

// A lost WebGL context (a GPU reset, too many contexts) is restored by the browser when it
// can (preventDefault asks for that); the app then makes its GPU resources again from the
// scene it kept, so the student loses nothing (state().gl.lost, .restores). The note shown
// meanwhile goes once restored, unless another message has replaced it (`lastMessage()`).
// `current()` is the canvas the running module draws on: a canvas left by a lost module
// (startApp) says nothing to the new one.
function keepThroughContextLoss(canvas, call, { showMessage, hideMessage, lastMessage, current }) {
  const lostNote = 'The 3D view lost its graphics context (the GPU was reset or is busy): it comes back by itself when the browser restores it.';
  canvas.addEventListener('webglcontextlost', (e) => {
    if (current() !== canvas) return;
    e.preventDefault();
    call('graphicsLost');
    showMessage(lostNote, { note: true });
  });
  canvas.addEventListener('webglcontextrestored', () => {
    if (current() !== canvas) return;
    call('graphicsRestored');
    if (lastMessage() === lostNote) hideMessage();
  });
}

// The bridge's view methods (the scene's are in scene_bridge.js).
function viewMethods(call, frames, waitFrames) {
  return {
    state: () => call('state'),
    waitFrames,
    // fn(frames) after every frame drawn (the app draws on demand); returns the unsubscribe.
    onFrame: (fn) => { frames.listeners.add(fn); return () => frames.listeners.delete(fn); },
    meshes: () => call('meshes'),
    uiItems: () => call('uiItems'),
    uiControls: () => call('uiControls'),
    setMesh: (name, faces) => call('setMesh', faces === undefined ? { name } : { name, faces }),
    setWireframe: (on) => call('setWireframe', { on: Boolean(on) }),
    setPanelsVisible: (on) => call('setPanelsVisible', { on: Boolean(on) }),
    setSilhouette: (on) => call('setSilhouette', { on: Boolean(on) }),
    setSurfaceMode: (mode, options = {}) => call('setSurfaceMode', { mode, ...options }),
    setLayers: (layers) => call('setLayers', { layers }),
    pick: (x, y, focus = false) => call('pick', { x, y, focus }),
    // What is under (x, y), like pick but with no effect (no fiber, no tool, no camera).
    hitTest: (x, y) => call('hitTest', { x, y }),
    setBackground: (rgb) => call('setBackground', { color: rgb }),
    setSurfaceColor: (rgb) => call('setSurfaceColor', { color: rgb }),
    setCamera: (camera) => call('setCamera', camera),
    resetCamera: () => call('resetCamera'),
    project: (point) => call('project', { point }),
    // PNG data URL of the 3D view (ImGui panels included) as the next frame draws it.
    screenshot: () => {
      const image = frames.nextImage();
      call('requestFrames', { n: 1 });
      return image;
    },
    setLic: (options) => call('setLic', options),
  };
}

// Calls into the running module (`getApp()`; none: notRunning()). call(name, args) runs a C++
// bridge command; a C++ exception arrives as {ok:false,error} (and the app has already shown
// it on the page): it is thrown here as an Error with that message. `guardedApp` is the
// module's own entry points (bytes in and out, scene_bridge.js), guarded the same way. A
// RuntimeError (trap, abort) out of the module loses it (`lose(reason)`); the caller gets
// notRunning()'s notice.
function moduleCalls(getApp, notRunning, lose) {
  const lostOr = (e) => {
    if (!(e instanceof WebAssembly.RuntimeError)) return e;
    lose(trapReason(e));
    return notRunning();
  };
  const running = () => {
    const app = getApp();
    if (!app) throw notRunning();
    return app;
  };
  const call = (name, args = {}) => {
    const app = running();
    let text;
    try { text = app.call(name, JSON.stringify(args)); } catch (e) { throw lostOr(e); }
    const result = JSON.parse(text);
    if (!result.ok) throw new Error(result.error);
    return result.value;
  };
  const guardedApp = new Proxy({}, {
    get: (_, name) => (...args) => {
      const app = running();
      try { return app[name](...args); } catch (e) { throw lostOr(e); }
    },
  });
  return { call, guardedApp };
}

// `options` (optional): { floatTargets: false } runs the app as if the browser lacked float
// render targets (to see the translucency fallback). showMessage(text, {repair, note}) shows
// the app's messages: an error, with `repair` ({label, run}) when a repair fixes it, or a
// `note` saying what an edit did; hideMessage() is called when an edit succeeds (a message
// lives until then or until dismissed). Steps: track frames, load the app, wire the canvas
// (context loss, text entry, input), and return the bridge at once; a lost module is
// restarted (module_recovery.js says how).
export function startApp({ canvas, showMessage: show = (text) => console.error(text), hideMessage = () => {},
                           appUrl = new URL('../app.js', import.meta.url).href, options = {} }) {
  let lastMessage = null;  // the last one the app showed (the context-loss note goes when restored)
  const showMessage = (text, how) => { lastMessage = text; show(text, how); };
  let app = null;
  let wired = null;  // what the running module has on the page: its text entry
  const frames = frameTracker(canvas);
  const instance = compileEarly(appUrl);
  const recovery = moduleRecovery();

  const notRunning = () => new Error(recovery.restarting ? recovery.notice : 'the 3D view is not ready yet: await bcs.ready first');
  const { call, guardedApp } = moduleCalls(() => app, notRunning, (reason) => moduleLost(reason));

  const waitFrames = (n = 1) => {
    const count = Math.max(1, Math.floor(n));
    const done = frames.after(count);
    call('requestFrames', { n: count });
    return done;
  };

  const load = () => loadApp({ appUrl, instance, canvas, options, onFrameDrawn: frames.drawn, showMessage, hideMessage,
                               applyRepair: () => bridge.applyRepair(), onLost: moduleLost });
  // The running module's page side: context loss, the soft keyboard, input on its canvas.
  const wire = () => {
    call('meshes');  // throws when the app could not create its WebGL2 view (state() would make the scene)
    keepThroughContextLoss(canvas, call, { showMessage, hideMessage, lastMessage: () => lastMessage, current: () => canvas });
    const textEntry = attachTextEntry(canvas, app, call);
    frames.listeners.add(textEntry.sync);
    forwardInput(canvas, app, textEntry.tapped);
    wired = { textEntry };
  };

  // `bare`: a module lost while its restart reopened the page's scene (that scene may be what
  // kills it) starts on its default scene, without the hooks, so a crash cannot loop.
  let generation = 0;  // a restart overtaken by another loss stops where it is
  async function restart(bare) {
    const mine = ++generation;
    const old = canvas;
    const focused = document.activeElement === old;
    canvas = old.cloneNode(false);
    old.replaceWith(canvas);
    frames.restarted(canvas);
    if (wired) { wired.textEntry.remove(); frames.listeners.delete(wired.textEntry.sync); }
    old.getContext('webgl2')?.getExtension('WEBGL_lose_context')?.loseContext();  // its GPU memory, now
    let failure = null;
    try {
      app = await load();
      wire();
      if (focused) canvas.focus();
      await waitFrames(1);
      if (bare) call('showScene', { on: true });  // what a page shows when it has no scene to open
      for (const hook of bare ? [] : recovery.hooks) {
        if (mine !== generation) return;
        try { await hook(); } catch (e) { console.error(`restart hook: ${e.message}`); }
      }
    } catch (e) {
      if (mine !== generation) return;
      app = null;
      failure = e;
    }
    if (mine !== generation) return;
    showMessage(recovery.restarted(failure, bare));
  }
  function moduleLost(reason) {
    if (!app) return;  // lost already: an abort reports through onAbort and again as its RuntimeError
    const lost = app;
    app = null;
    try { lost.pauseMainLoop(); } catch { /* it stopped by itself */ }
    const again = recovery.restarting;
    recovery.lose(reason);
    showMessage(recovery.notice, { note: true });
    restart(again);
  }
  // A trap in an input handler (input.js calls the module directly) reaches the window.
  if (typeof window !== 'undefined') {
    window.addEventListener('error', (e) => {
      if (e.error instanceof WebAssembly.RuntimeError && app) { e.preventDefault(); moduleLost(trapReason(e.error)); }
    });
  }

  // `started`: the app exists (calls work) but has not drawn its first frames yet.
  let appStarted, appFailed;
  const started = new Promise((resolve, reject) => { appStarted = resolve; appFailed = reject; });
  started.catch(() => {});  // `ready` reports it
  const ready = (async () => {
    app = await load();
    wire();
    appStarted();
    await waitFrames(3);  // Dear ImGui shows its windows from the second frame on
  })();
  ready.catch((e) => { appFailed(e); showMessage(e.message); });

  const bridge = {
    ready, started, ...viewMethods(call, frames, waitFrames), ...sceneMethods(call, () => guardedApp, waitFrames), call,
    // Recovery: {restarting, restarts, lastLoss}; a promise that the module runs (again);
    // fn() (may be async) run after a restarted module's first frame; returns the unsubscribe.
    moduleState: () => recovery.state(),
    whenRunning: () => recovery.whenRunning(),
    onRestart: (fn) => { recovery.hooks.add(fn); return () => recovery.hooks.delete(fn); },
  };
  return bridge;
}
