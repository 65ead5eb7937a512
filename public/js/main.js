// The app page: start the app on the canvas, publish the bridge as window.bcs, and show the
// app's messages (errors from the core, a failed start) in the message area. The page opens
// in lesson mode (public/js/lessons/lesson_page.js); ?explore=1 (and an explorer link:
// ?scene=, ?shell=1, ?floatTargets=0) opens the explorer with its scene controls instead.
import { startApp } from './bridge.js';
import { setupScenePage } from './scene_page.js';
import { LESSON_MODULES, LESSON_INDEX } from './lessons/lesson_modules.js';
import { guessFirstScene } from './lessons/first_scene.js';
import { createAutosave } from './autosave.js';
import { forgetSaved } from './saved_state.js';
import { memoryBudget } from './memory_budget.js';

const status = document.getElementById('status');
const box = document.getElementById('message');
const text = document.getElementById('message-text');
const actions = document.getElementById('message-actions');
const live = document.getElementById('message-live');

// One message at a time, until the next successful edit (the app calls hideMessage) or until
// dismissed. `repair` ({label, run}) adds a button that runs the repair the message names;
// `note` shows it as information rather than an error. The same text again (a caller
// repeating the app's own refusal) keeps the button the app offered. The text also goes to
// the live region #message-live, which screen readers announce.
function showMessage(message, { repair = null, note = false } = {}) {
  if (!box.hidden && text.textContent === message && !repair) return;
  text.textContent = message;
  live.textContent = message;
  box.classList.toggle('note', note);
  actions.replaceChildren();
  if (repair) {
    const b = Object.assign(document.createElement('button'), { type: 'button', className: 'repair', textContent: repair.label });
    b.addEventListener('click', async () => {
      b.disabled = true;
      try { await repair.run(); } catch (e) { showMessage(e.message); }
    });
    actions.append(b);
  }
  box.hidden = false;
}
function hideMessage() {
  box.hidden = true;
  live.textContent = '';
  actions.replaceChildren();
}
document.getElementById('message-close').addEventListener('click', hideMessage);

// ?floatTargets=0 shows the app as a browser without float render targets sees it.
const params = new URLSearchParams(location.search);
// The device's memory budget for covers (?memory=MB, or by the class of device).
const budget = memoryBudget(params);
const options = { memoryMB: budget.mb, ...(params.get('floatTargets') === '0' ? { floatTargets: false } : {}) };
const explorer = ['explore', 'scene', 'shell', 'floatTargets'].some((k) => params.has(k));
// In lesson mode the lesson code (its libraries are most of the page's JavaScript) loads
// beside the app, not before it: the wasm is fetched and compiled, and the lesson files
// fetched and read, at the same time; awaiting the lesson modules first held the app's start
// back by about a second.
if (!explorer) {
  const site = new URL('../', import.meta.url);
  for (const m of LESSON_MODULES) document.head.append(Object.assign(document.createElement('link'), { rel: 'modulepreload', href: new URL(m, site).href }));
  document.head.append(Object.assign(document.createElement('link'), { rel: 'preload', as: 'fetch', crossOrigin: 'anonymous', href: new URL(LESSON_INDEX, site).href }));
}
// The page's layout classes first: the lesson mode's wider side panel and the embed layout
// set later would resize the canvas, and its render targets, while the first scene is built.
document.body.classList.toggle('explorer-mode', explorer);
document.body.classList.toggle('lesson-mode', !explorer);
document.body.classList.toggle('embed', !explorer && params.get('embed') === '1');
const lessonLoad = explorer ? null : import('./lessons/lesson_page.js').then((m) => m.loadLessons(params), (e) => e);
const bcs = startApp({ canvas: document.getElementById('canvas'), showMessage, hideMessage, options });
window.bcs = bcs;
bcs.memoryBudget = budget;
// The lesson page names its first step's scene as soon as it has read it, and the app builds
// that scene first, not the default one the lesson would replace at once (two builds, and the
// frames of the first, before the step shows).
// The build's copy of that scene (first_scene.js) comes sooner still, when the lesson file is
// unchanged since the build: then the app need not wait for the lesson code at all.
// The explorer's scene is saved as it changes and opened again on the next visit, unless
// the link names one (public/js/autosave.js); a lesson's scene is its step's.
let giveFirstScene = () => {};
const autosave = explorer && params.get('shell') !== '1' ? createAutosave(bcs, { notice: document.getElementById('storage-notice') }) : null;
const firstScene = lessonLoad ? new Promise((resolve) => {
  giveFirstScene = resolve;
  guessFirstScene(params).then((json) => { if (json) resolve(json); });
}) : autosave && !params.has('scene') ? Promise.resolve(autosave.savedScene()) : null;
setupScenePage(bcs, showMessage, params, { controls: explorer, firstScene });
if (autosave) bcs.sceneReady.then(() => autosave.start(), () => {});
// A module lost to a trap or an abort is restarted by the bridge: the explorer then reopens its
// last scene (the lesson page reopens its step, lesson_page.js).
if (autosave) {
  bcs.onRestart(async () => {
    const last = autosave.lastScene();
    if (last) await bcs.loadSceneJson(last);
    else bcs.showScene(true);
  });
}
// "Reset saved work": forget the saved scene and lesson progress, and open the page afresh.
document.getElementById('reset-saved').addEventListener('click', () => {
  forgetSaved();
  const url = new URL(location.pathname, location.href);
  if (explorer) url.searchParams.set('explore', '1');
  location.assign(url.href);
});
if (lessonLoad) {
  bcs.lessonsReady = lessonLoad.then((lessonPage) => (lessonPage instanceof Error ? Promise.reject(lessonPage) : lessonPage.start(bcs, showMessage, giveFirstScene)))
    .catch((e) => { giveFirstScene(null); showMessage(`the lessons could not start: ${e.message}`); throw e; });
}
bcs.ready.then(() => { status.hidden = true; }, () => { status.hidden = true; });
// Offline use (a student on a train): once the page is up, the service worker (public/sw.js,
// written by scripts/build_web.mjs) caches the site's files; it answers only when the
// network cannot. Registered after the first scene, so its downloads do not delay it.
if ('serviceWorker' in navigator) {
  (bcs.lessonsReady ?? bcs.sceneReady).catch(() => {})
    .then(() => navigator.serviceWorker.register(new URL('../sw.js', import.meta.url)))
    .catch(() => {});  // no worker (a host that refuses it): the page works online as before
}
