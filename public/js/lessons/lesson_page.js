// The lesson mode of the app page (index.html without ?explore=1): loads the catalogue, puts
// the lesson bridge on window.bcs (web/README.md, "Lessons"), and runs the lesson panel: the
// bar with the lesson, "Step n of m", Back and Next (always in view), the list, the step, the
// scene's description, the tools (Explore freely, glossary, links), the ARIA live region,
// deep links (#lesson=ID&step=N, N from 1), assignments, custom lessons and embedding.
import { el, copyText } from './dom.js';
import { t, setLanguage } from './ui_strings.js';
import { loadCatalogue, lessonEntry } from './lesson_catalogue.js';
import { createProgressStore } from './progress_store.js';
import { createLessonRunner } from './lesson_runner.js';
import { renderStep } from './lesson_view.js';
import { renderList } from './lesson_list.js';
import { renderSummary } from './summary_view.js';
import { describeScene } from './scene_description.js';
import { setupEmbed } from './embed_api.js';
import { createGlossary } from './glossary.js';

function assignmentOf(params) {
  const list = params.get('lessons');
  if (!list) return null;
  const ids = list.split(',').map((s) => s.trim()).filter(Boolean);
  const title = params.get('title') ?? '';
  return ids.length ? { ids, title, key: `${ids.join(',')}|${title}` } : null;
}

function deepLink() {
  const h = new URLSearchParams(location.hash.slice(1));
  const lesson = h.get('lesson');
  if (!lesson) return null;
  const n = Number.parseInt(h.get('step') ?? '1', 10);
  return { lesson, step: Number.isInteger(n) && n >= 1 ? n - 1 : 0 };
}

function panelSkeleton(root) {
  const bar = el('div', { class: 'lesson-bar' },
    el('button', { type: 'button', id: 'lesson-list-toggle', 'aria-expanded': 'false', 'aria-controls': 'lesson-list' }, t('list.open')),
    el('p', { class: 'lesson-where' }, el('span', { id: 'lesson-title' }), el('span', { id: 'lesson-step-of' })),
    el('progress', { id: 'lesson-progress', max: '1', value: '0', 'aria-hidden': 'true' }),
    el('div', { class: 'lesson-nav' },
      el('button', { type: 'button', id: 'lesson-back' }, t('step.back')),
      el('button', { type: 'button', id: 'lesson-next' }, t('step.next'))),
    el('p', { id: 'lesson-blocked', class: 'muted', hidden: true }, t('step.blocked')));
  const list = el('div', { id: 'lesson-list', class: 'lesson-list', hidden: true });
  const summary = el('div', { id: 'lesson-summary', class: 'lesson-summary', hidden: true });
  const step = el('article', { id: 'lesson-step', class: 'lesson-step', 'aria-labelledby': 'step-title' });
  const description = el('p', { id: 'scene-description', class: 'scene-description' });
  const notice = el('p', { id: 'lesson-notice', class: 'notice', role: 'note', hidden: true });
  const explore = el('input', { type: 'checkbox', id: 'explore-freely', role: 'switch' });
  const tools = el('div', { class: 'lesson-tools' },
    el('label', { class: 'switch' }, explore, ' ', t('tools.explore')),
    el('button', { type: 'button', id: 'glossary-open' }, t('glossary.open')),
    el('button', { type: 'button', id: 'copy-step-link' }, t('tools.copyStep')),
    el('button', { type: 'button', id: 'copy-scene-link' }, t('tools.copyScene')),
    el('output', { id: 'link-output', class: 'link-output' }));
  root.replaceChildren(bar, notice, list, summary, step, description, tools);
  return { bar, list, summary, step, description, notice, explore, tools };
}

export async function setupLessonPage(bcs, showMessage, params) {
  const lang = params.get('lang') ?? 'en';
  setLanguage(lang);
  const embed = params.get('embed') === '1';
  if (embed) document.body.classList.add('embed');
  document.body.classList.add('lesson-mode');
  const reducedMotion = window.matchMedia?.('(prefers-reduced-motion: reduce)').matches ?? false;
  const root = document.getElementById('lesson');
  const ui = panelSkeleton(root);
  const announcer = document.getElementById('lesson-announcer');
  const announce = (text) => { announcer.textContent = ''; requestAnimationFrame(() => { announcer.textContent = text; }); };
  const byId = (id) => document.getElementById(id);

  const store = createProgressStore();
  const assignment = assignmentOf(params);
  const catalogue = await loadCatalogue({ lang });
  const runner = createLessonRunner({ bcs, catalogue, store, assignment, reducedMotion });
  const glossary = createGlossary(catalogue.glossary);
  const embedApi = setupEmbed({ runner, bcs, params, reducedMotion });

  let view = null;
  let lastUpdate = 0, pending = false;
  const update = () => {
    pending = false;
    lastUpdate = performance.now();
    if (!runner.current()) return;
    const st = bcs.state();
    runner.checkTasks(st);
    view?.update(st);
    ui.description.textContent = describeScene(st);
    refreshBar();
  };
  // At most one update per 150 ms while frames are drawn (LIC animation draws every frame).
  const scheduleUpdate = () => {
    if (pending) return;
    pending = true;
    const wait = Math.max(0, 150 - (performance.now() - lastUpdate));
    setTimeout(() => requestAnimationFrame(update), wait);
  };

  const act = async (fn) => {
    try {
      await fn();
    } catch (e) {
      showMessage(t('controls.error', { error: e.message }));
      announce(t('controls.error', { error: e.message }));
    }
    await bcs.waitFrames(1);
    update();
  };

  // Says so once the progress can no longer be stored (blocked from the start, or full later).
  function refreshNotice() {
    if (!store.problem || !ui.notice.hidden) return;
    ui.notice.textContent = store.problem === 'blocked' ? t('storage.blocked') : t('storage.full');
    ui.notice.hidden = false;
  }

  function refreshBar() {
    refreshNotice();
    const st = runner.lessonState();
    if (!st.lesson) return;
    byId('lesson-title').textContent = `${st.title} \u00b7 `;
    byId('lesson-step-of').textContent = t('step.of', { n: st.step + 1, total: st.steps });
    const p = byId('lesson-progress');
    p.max = st.steps;
    p.value = st.completedSteps.length;
    byId('lesson-back').disabled = st.step === 0;
    const next = byId('lesson-next');
    next.textContent = st.step + 1 === st.steps ? t('step.finish') : t('step.next');
    next.disabled = !st.canNext;
    byId('lesson-blocked').hidden = st.canNext;
  }

  const showPane = (which) => {
    ui.list.hidden = which !== 'list';
    ui.summary.hidden = which !== 'summary';
    ui.step.hidden = which !== 'step';
    byId('lesson-list-toggle').setAttribute('aria-expanded', String(which === 'list'));
    byId('lesson-list-toggle').textContent = which === 'list' ? t('list.close') : t('list.open');
  };
  const openList = () => {
    renderList(ui.list, runner, { open: (id) => openLesson(id, store.lesson(id)?.step ?? 0), openFile, isCustom: (id) => catalogue.entries.some((e) => e.id === id && e.custom), embed, openSummary });
    showPane('list');
    byId('lesson-list-title').focus();
  };
  function openSummary() {
    renderSummary(ui.summary, runner.summary(), { announce });
    showPane('summary');
    byId('summary-title').focus();
  }

  async function openLesson(id, step) {
    try {
      showPane('step');
      return await runner.openLesson(id, step);
    } catch (e) {
      showMessage(e.message);
      throw e;
    }
  }

  async function openFile(file) {
    const entry = lessonEntry(await file.text(), file.name, true);
    addCustom(entry);
  }
  function addCustom(entry) {
    catalogue.entries = [...catalogue.entries.filter((e) => !(e.custom && e.id === entry.id)), entry];
    if (entry.lesson) return openLesson(entry.id, 0);
    showMessage(t('file.error', { error: entry.error }));
    openList();
    return null;
  }

  runner.on('step', ({ lesson, step }) => {
    const c = runner.current();
    ui.step.setAttribute('aria-busy', 'true');
    view = renderStep(ui.step, c.lesson, c.step, { runner, bcs, act, reducedMotion, glossary: catalogue.glossary, openGlossary: glossary.open, onTaskDone: () => update() });
    refreshBar();
    const hash = `#lesson=${encodeURIComponent(lesson)}&step=${step + 1}`;
    if (location.hash !== hash) history.replaceState(null, '', location.pathname + location.search + hash);
    announce(t('step.announce', { lesson: c.lesson.title, n: step + 1, total: c.lesson.steps.length, title: c.step.title }));
  });
  runner.on('shown', () => {
    ui.step.removeAttribute('aria-busy');
    update();
    // For tests/browser/lessons_bench.mjs: when the first step's scene was drawn.
    if (!performance.getEntriesByName('bcs-first-step-shown').length) performance.mark('bcs-first-step-shown');
  });
  runner.on('task', () => refreshBar());
  runner.on('announce', ({ kind, task, hint }) => {
    const plain = (h) => String(h ?? '').replace(/<[^>]*>/g, '').trim();
    if (kind === 'correct') announce(t('task.announceCorrect', { explanation: plain(task.explanation) }));
    else if (kind === 'wrong') announce(t('task.announceWrong', { hint: hint || t('task.wrong') }));
    else if (kind === 'done') announce(t('task.announceDone', { prompt: plain(task.prompt) }));
  });
  runner.on('finished', () => {
    if (assignment || !embed) openSummary();
  });

  byId('lesson-back').addEventListener('click', () => act(() => runner.prevStep()));
  byId('lesson-next').addEventListener('click', () => act(() => runner.nextStep()));
  byId('lesson-list-toggle').addEventListener('click', () => (ui.list.hidden ? openList() : (showPane('step'), byId('step-title')?.focus())));
  ui.explore.addEventListener('change', () => act(() => bcs.setPanelsVisible(ui.explore.checked)));
  byId('glossary-open').addEventListener('click', () => glossary.open());
  const showLink = async (url) => {
    const out = byId('link-output');
    out.textContent = (await copyText(url)) ? t('tools.copied', { url }) : t('tools.copyFailed', { url });
    announce(out.textContent);
  };
  byId('copy-step-link').addEventListener('click', () => showLink(location.href));
  byId('copy-scene-link').addEventListener('click', () => act(() => {
    const base = new URL(location.pathname, location.origin);
    base.searchParams.set('explore', '1');
    return showLink(bcs.sceneUrl(base.href));
  }));
  window.addEventListener('hashchange', () => {
    const d = deepLink();
    const c = runner.current();
    if (d && (!c || c.lesson.id !== d.lesson || c.index !== d.step)) openLesson(d.lesson, d.step).catch(() => {});
  });
  bcs.onFrame(scheduleUpdate);

  Object.assign(bcs, {
    lessons: () => runner.lessons(),
    openLesson: (id, step = 0) => openLesson(id, step),
    lessonState: () => runner.lessonState(),
    answerTask: (id, value) => runner.answerTask(id, value),
    revealAnswer: (id) => runner.revealAnswer(id),
    runSolution: (id) => runner.runSolution(id),
    nextStep: () => runner.nextStep(),
    prevStep: () => runner.prevStep(),
    lessonSummary: () => runner.summary(),
    lessonSettled: () => runner.whenShown().catch(() => {}).then(() => runner.lessonState()),
    addLessonText: (text, name = 'custom.md') => addCustom(lessonEntry(text, name, true)),
  });

  await bcs.sceneReady;
  bcs.setPanelsVisible(false);  // a lesson shows only what it needs; "Explore freely" brings them back
  refreshNotice();
  const first = await firstLesson();
  if (first) await openLesson(first.lesson, first.step).catch(() => openList());
  else openList();
  embedApi.ready({ lessons: runner.lessons().map((l) => l.id) });

  async function firstLesson() {
    const preview = params.get('preview');
    if (preview) {
      const url = new URL(preview, location.href);
      if (url.origin !== location.origin) { showMessage(t('file.previewBad', { url: url.href })); }
      else {
        try {
          const res = await fetch(url);
          if (!res.ok) throw new Error(`HTTP ${res.status}`);
          const entry = lessonEntry(await res.text(), url.pathname.split('/').pop() || 'preview.md', true);
          catalogue.entries = [...catalogue.entries, entry];
          if (entry.lesson) return { lesson: entry.id, step: 0 };
          showMessage(t('file.error', { error: entry.error }));
          return null;
        } catch (e) {
          showMessage(t('file.error', { error: `${url.pathname}: ${e.message}` }));
        }
      }
    }
    const ok = runner.lessons();
    const link = deepLink();
    if (link && ok.some((l) => l.id === link.lesson)) return link;
    if (link) showMessage(`there is no lesson '${link.lesson}' here: showing ${ok[0]?.title ?? 'the list'}`);
    const last = store.last;
    if (assignment) {
      const open = ok.find((l) => !l.completed) ?? ok[0];
      return open ? { lesson: open.id, step: last?.lesson === open.id ? last.step : (store.lesson(open.id)?.step ?? 0) } : null;
    }
    if (last && ok.some((l) => l.id === last.lesson)) return last;
    return ok[0] ? { lesson: ok[0].id, step: 0 } : null;
  }
}
