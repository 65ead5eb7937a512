// The app page: start the app on the canvas, publish the bridge as window.bcs, and show the
// app's messages (errors from the core, a failed start) in the message area. The page opens
// in lesson mode (public/js/lessons/lesson_page.js); ?explore=1 (and an explorer link:
// ?scene=, ?shell=1, ?floatTargets=0) opens the explorer with its scene controls instead.
import { startApp } from './bridge.js';
import { setupScenePage } from './scene_page.js';

const status = document.getElementById('status');
const box = document.getElementById('message');
const text = document.getElementById('message-text');

function showMessage(message) {
  text.textContent = message;
  box.hidden = false;
}
document.getElementById('message-close').addEventListener('click', () => { box.hidden = true; });

// ?floatTargets=0 shows the app as a browser without float render targets sees it.
const params = new URLSearchParams(location.search);
const options = params.get('floatTargets') === '0' ? { floatTargets: false } : {};
const explorer = ['explore', 'scene', 'shell', 'floatTargets'].some((k) => params.has(k));
// In lesson mode the lesson code runs first, so that the lesson files are fetched and the
// first one read while the wasm is fetched and compiled (index.html preloads app.js), not
// after the app's start has held the page for a while.
const lessonPage = explorer ? null : await import('./lessons/lesson_page.js').then((m) => m.loadLessons(params), (e) => e);
const bcs = startApp({ canvas: document.getElementById('canvas'), showMessage, options });
window.bcs = bcs;
document.body.classList.toggle('explorer-mode', explorer);
setupScenePage(bcs, showMessage, params, { controls: explorer });
if (lessonPage) {
  bcs.lessonsReady = (lessonPage instanceof Error ? Promise.reject(lessonPage) : lessonPage.start(bcs, showMessage))
    .catch((e) => { showMessage(`the lessons could not start: ${e.message}`); throw e; });
}
bcs.ready.then(() => { status.hidden = true; }, () => { status.hidden = true; });
