// The example host page (public/embed_example.html): embeds the lesson page with ?embed=1,
// restricts it to this page's origin, logs every event it sends (window.hostEvents keeps
// them for tests) and sends bcs:goto / bcs:set-scene commands.
const params = new URLSearchParams(location.search);
const app = new URL(params.get('app') ?? 'index.html', location.href);
app.searchParams.set('embed', '1');
app.searchParams.set('origin', location.origin);
app.hash = params.get('hash') ?? 'lesson=layers&step=1';

const frame = document.getElementById('lesson-frame');
const log = document.getElementById('events');
window.hostEvents = [];
frame.src = app.href;

window.addEventListener('message', (e) => {
  if (e.origin !== app.origin || e.source !== frame.contentWindow) return;  // only our lesson frame
  const m = e.data;
  if (!m || typeof m.type !== 'string' || !m.type.startsWith('bcs:')) return;
  window.hostEvents.push(m);
  const { type, ...detail } = m;
  const li = document.createElement('li');
  li.textContent = `${type} ${JSON.stringify(detail)}`;
  log.append(li);
});

const send = (message) => frame.contentWindow.postMessage(message, app.origin);
document.getElementById('send-goto').addEventListener('click', () => send({
  type: 'bcs:goto', lesson: document.getElementById('goto-lesson').value, step: Number(document.getElementById('goto-step').value),
}));
document.getElementById('send-scene').addEventListener('click', () => send({
  type: 'bcs:set-scene', scene: { surface: 'icosphere', N: 2, singularities: [[315, 1], [527, 1], [267, 1], [585, 1]] },
}));
window.sendToLesson = send;
