// The app page: start the app on the canvas, publish the bridge as window.bcs, and show the
// app's messages (errors from the core, a failed start) in the message area.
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
const bcs = startApp({ canvas: document.getElementById('canvas'), showMessage, options });
window.bcs = bcs;
setupScenePage(bcs, showMessage, params);
bcs.ready.then(() => { status.hidden = true; }, () => { status.hidden = true; });
