// The postMessage API of an embedded page (?embed=1), documented in web/README.md:
// events to the host (bcs:ready, bcs:step-shown, bcs:step-completed, bcs:lesson-completed,
// bcs:error) and commands from it (bcs:goto {lesson, step}, bcs:set-scene {scene}). With
// ?origin=ORIGIN only that origin may command, and events go only to it. Every command is
// checked before it acts; a refused one is answered with bcs:error and shown on the page
// (showMessage: the message area and its live region), so the student sees why too.
import { checkStepScene, resolveScene, DEFAULT_SCENE, oneLine, quoted } from './step_scene.js';
import { applyScene } from './apply_scene.js';

function originParam(params) {
  const o = params.get('origin');
  if (!o) return null;
  try {
    const u = new URL(o);
    return u.origin === 'null' ? null : u.origin;
  } catch {
    return null;
  }
}

export function setupEmbed({ runner, bcs, params, reducedMotion, showMessage = () => {} }) {
  const parent = window.parent !== window ? window.parent : null;
  const origin = originParam(params);
  const post = (type, detail = {}) => parent?.postMessage({ type, ...detail }, origin ?? '*');
  const refuse = (command, message) => {
    const text = oneLine(message);
    post('bcs:error', { command, message: text });
    showMessage(text);
  };

  runner.on('step-completed', (d) => post('bcs:step-completed', d));
  runner.on('lesson-completed', (d) => post('bcs:lesson-completed', d));
  runner.on('shown', (d) => post('bcs:step-shown', d));

  const commands = {
    'bcs:goto': async (m) => {
      if (typeof m.lesson !== 'string') throw new Error('bcs:goto needs lesson: a lesson id');
      const step = m.step ?? 0;
      if (!Number.isInteger(step)) throw new Error('bcs:goto step must be a whole number (0 is the first step)');
      await runner.openLesson(m.lesson, step);
    },
    'bcs:set-scene': async (m) => {
      if (!m.scene || typeof m.scene !== 'object' || Array.isArray(m.scene)) throw new Error('bcs:set-scene needs scene: a map of scene keys (lessons/README.md)');
      const block = checkStepScene(m.scene);
      const base = runner.current()?.step.scene ?? DEFAULT_SCENE;
      await applyScene(bcs, resolveScene(base, block), { reducedMotion });
    },
  };

  window.addEventListener('message', async (e) => {
    if (!parent || e.source !== parent) return;
    if (origin && e.origin !== origin) return;  // not the host this page was embedded for
    const m = e.data;
    if (!m || typeof m !== 'object' || typeof m.type !== 'string' || !m.type.startsWith('bcs:')) return;
    const run = commands[m.type];
    if (!run) { refuse(m.type, `unknown command ${quoted(m.type)}: use ${Object.keys(commands).join(', ')}`); return; }
    try {
      await run(m);
    } catch (err) {
      refuse(m.type, err?.message ?? err);
    }
  });
  return { ready: (detail) => post('bcs:ready', detail) };
}
