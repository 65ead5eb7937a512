// Recovery from a lost module (issue 12; web/README.md, "Robustness"): the bookkeeping
// behind the bridge's moduleState(), whenRunning() and onRestart(). A trap or an abort inside
// the wasm (a RuntimeError out of a call, Module.onAbort, an exception out of its animation
// loop) leaves its memory and C++ state unusable, so the page must not call it again.
// startApp (bridge.js) then starts a new instance of the module on a fresh canvas (the lost
// one's GL context and listeners go with the old canvas), runs the page's restart hooks (the
// explorer reopens its autosaved scene, the lesson page its step) and shows the one line
// restarted() gives: what happened and what to do. Meanwhile calls throw `notice`.
// (Running out of memory is no loss: malloc fails, operator new throws std::bad_alloc, and
// the app refuses the edit and keeps its scene like any other failed edit.)
export function moduleRecovery() {
  const why = (reason) => String(reason ?? '').split('\n')[0].slice(0, 80) || 'an internal error';
  let waiters = [];
  const hooks = new Set();
  return {
    hooks,
    restarting: false,
    restarts: 0,
    lastLoss: null,
    notice: '',
    lose(reason) {
      this.restarting = true;
      this.lastLoss = why(reason);
      this.notice = `The 3D view crashed (${this.lastLoss}): restarting it with your last saved scene\u2026`;
    },
    // The line shown once the new module runs (or could not start); `bare`: it was lost
    // again while reopening the saved scene, so it shows its default scene.
    restarted(error, bare = false) {
      this.restarting = false;
      if (!error) ++this.restarts;
      waiters.forEach((resolve) => resolve());
      waiters = [];
      return error
        ? `The 3D view crashed (${this.lastLoss}) and could not restart (${why(error.message)}): reload the page.`
        : bare ? `The 3D view crashed (${this.lastLoss}) again while reopening your saved scene, so it was restarted on its default scene: open a smaller scene, or reload the page.`
          : `The 3D view crashed (${this.lastLoss}) and was restarted with your last saved scene: if it happens again, try a smaller N or surface, or reload the page.`;
    },
    state() { return { restarting: this.restarting, restarts: this.restarts, lastLoss: this.lastLoss }; },
    whenRunning() { return this.restarting ? new Promise((resolve) => waiters.push(resolve)) : Promise.resolve(); },
  };
}

