// Autosave of the explorer's scene (issue 12): whenever the scene or its view changes (an
// edit, an orbit), its JSON is saved (with a file mesh's bytes, which a link cannot carry), a
// moment after the frames that showed the change; the next visit (a reload, a crash, the
// browser closed) opens it again, unless its link names a scene (?scene=). Where storage is
// blocked or full the scene is kept for this visit and `notice` says so in one line.
// Lesson progress is saved by public/js/lessons/progress_store.js; "Reset" forgets both.
import { SAVED_KEYS, savedValue } from './saved_state.js';

const NOTICE = {
  blocked: 'Your scene is kept for this visit only: this browser does not let the page store it.',
  full: 'Your scene is kept for this visit only: the browser\u2019s storage is full.',
};
const DELAY_MS = 300;  // after the frames of a change: one save per burst of edits or orbit

export function createAutosave(bcs, { notice = null } = {}) {
  const saved = savedValue(SAVED_KEYS.scene);
  let shown = null;  // the scene JSON (no mesh bytes) last saved
  let last = null;   // and in full (a file mesh's bytes too): what a restarted module reopens
  let timer = null;
  const showProblem = () => {
    if (!notice) return;
    notice.textContent = saved.problem ? NOTICE[saved.problem] : '';
    notice.hidden = !saved.problem;
  };
  const full = (text) => (JSON.parse(text).mesh.kind === 'file' ? bcs.sceneJson(true) : text);
  const save = () => {
    timer = null;
    // A staged edit: save its result. A module restarting: its scene is not the user's yet.
    if (bcs.moduleState().restarting || bcs.sceneState().job) { timer = setTimeout(save, DELAY_MS); return; }
    const text = bcs.sceneJson(false);
    if (text === shown) return;
    shown = text;
    last = full(text);
    saved.write({ scene: last, savedAt: Date.now() });
    showProblem();
  };
  return {
    // The scene JSON saved by an earlier visit, or null.
    savedScene: () => saved.read()?.scene ?? null,
    // The last scene of this visit, saved or (before the first change) opened: what the page
    // reopens when the module is lost and restarted (bridge.js); null before start().
    lastScene: () => last,
    // From now on the scene shown is saved as it changes (after the first scene is open).
    start() {
      shown = bcs.sceneJson(false);
      last = full(shown);
      bcs.onFrame(() => { timer ??= setTimeout(save, DELAY_MS); });
      save();
      showProblem();
    },
    get problem() { return saved.problem; },
  };
}
