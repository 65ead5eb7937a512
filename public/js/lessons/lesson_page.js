// The lesson mode of the app page (index.html without ?explore=1): loads the catalogue, puts
// the lesson bridge on window.bcs (web/README.md, "Lessons"), and runs the lesson panel: the
// bar with the lesson, "Step n of m", Back and Next (always in view), the list, the step, the
// scene's description, the tools (Explore freely, glossary, links), the ARIA live region,
// deep links (#lesson=ID&step=N, N from 1), assignments, custom lessons and embedding.
import { el, copyText } from './dom.js';
import { t, setLanguage } from './ui_strings.js';
import { loadCatalogue, lessonEntry, readRestWhenIdle } from './lesson_catalogue.js';
import { createProgressStore } from './progress_store.js';
import { LessonRunner } from './lesson_runner.js';
import { renderStep } from './lesson_view.js';
import { renderList } from './lesson_list.js';
import { renderSummary } from './summary_view.js';
import { describeScene } from './scene_description.js';
import { setupEmbed } from './embed_api.js';
import { sceneJson, quoted } from './step_scene.js';
import { noteSceneShown } from './apply_scene.js';
import { deepLink } from './first_scene.js';
import { createGlossary } from './glossary.js';

function assignmentOf(params) {
  const list = params.get('lessons');
  if (!list) return null;
  const ids = list.split(',').map((s) => s.trim()).filter(Boolean);
  const title = params.get('title') ?? '';
  return ids.length ? { ids, title, key: `${ids.join(',')}|${title}` } : null;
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

const byId = (id) => document.getElementById(id);

// The preview of ?preview=URL (same origin only) as a catalogue entry, or null with a message.
async function previewEntry(preview, showMessage) {
  const url = new URL(preview, location.href);
  if (url.origin !== location.origin) {
    showMessage(t('file.previewBad', { url: url.href }));
    return null;
  }
  try {
    const res = await fetch(url);
    if (!res.ok) throw new Error(`HTTP ${res.status}`);
    return lessonEntry(await res.text(), url.pathname.split('/').pop() || 'preview.md', true);
  } catch (e) {
    showMessage(t('file.error', { error: `${url.pathname}: ${e.message}` }));
    return null;
  }
}

class LessonPage {
  constructor({ bcs, showMessage, params, catalogue, giveFirstScene = () => {} }) {
    this.bcs = bcs;
    this.giveFirstScene = giveFirstScene;
    this.showMessage = showMessage;
    this.params = params;
    this.catalogue = catalogue;
    this.embed = params.get('embed') === '1';
    this.reducedMotion = window.matchMedia?.('(prefers-reduced-motion: reduce)').matches ?? false;
    this.ui = panelSkeleton(byId('lesson'));
    this.store = createProgressStore();
    this.assignment = assignmentOf(params);
    this.runner = new LessonRunner({ bcs, catalogue, store: this.store, assignment: this.assignment, reducedMotion: this.reducedMotion });
    this.glossary = createGlossary(catalogue.glossary);
    this.embedApi = setupEmbed({ runner: this.runner, bcs, params, reducedMotion: this.reducedMotion, showMessage });
    this.view = null;
    this.firstScene = null;  // the first step's scene, which the app builds before the lesson opens
    this.lastUpdate = 0;
    this.pending = false;
  }

  announce(text) {
    const a = byId('lesson-announcer');
    a.textContent = '';
    requestAnimationFrame(() => { a.textContent = text; });
  }

  // Live values, task predicates and the scene's description, from one state().
  update() {
    this.pending = false;
    this.lastUpdate = performance.now();
    if (!this.runner.current() || this.bcs.moduleState().restarting) return;
    const st = this.bcs.state();
    this.runner.checkTasks(st);
    this.view?.update(st);
    this.ui.description.textContent = describeScene(st);
    this.refreshBar();
  }

  // At most one update per 150 ms while frames are drawn (LIC animation draws every frame).
  scheduleUpdate() {
    if (this.pending) return;
    this.pending = true;
    const wait = Math.max(0, 150 - (performance.now() - this.lastUpdate));
    setTimeout(() => requestAnimationFrame(() => this.update()), wait);
  }

  // Runs one edit of the page's controls; a failure is shown (and so announced: the page's
  // messages go to its live region, main.js), never thrown.
  async act(fn) {
    try {
      await fn();
    } catch (e) {
      this.showMessage(t('controls.error', { error: e.message }));
    }
    await this.bcs.waitFrames(1);
    this.update();
  }

  // Says so once the progress can no longer be stored (blocked from the start, or full later).
  refreshNotice() {
    const { store, ui } = this;
    if (!store.problem || !ui.notice.hidden) return;
    ui.notice.textContent = store.problem === 'blocked' ? t('storage.blocked') : t('storage.full');
    ui.notice.hidden = false;
  }

  refreshBar() {
    this.refreshNotice();
    const st = this.runner.lessonState();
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

  showPane(which) {
    const { ui } = this;
    ui.list.hidden = which !== 'list';
    ui.summary.hidden = which !== 'summary';
    ui.step.hidden = which !== 'step';
    byId('lesson-list-toggle').setAttribute('aria-expanded', String(which === 'list'));
    byId('lesson-list-toggle').textContent = which === 'list' ? t('list.close') : t('list.open');
  }

  openList() {
    renderList(this.ui.list, this.runner, {
      open: (id) => this.openLesson(id, this.store.lesson(id)?.step ?? 0),
      openFile: (file) => this.openFile(file).catch(() => {}),  // openLesson has shown why
      isCustom: (id) => this.catalogue.entries.some((e) => e.id === id && e.custom),
      embed: this.embed,
      openSummary: () => this.openSummary(),
    });
    this.showPane('list');
    byId('lesson-list-title').focus();
  }

  openSummary() {
    renderSummary(this.ui.summary, this.runner.summary(), { announce: (text) => this.announce(text) });
    this.showPane('summary');
    byId('summary-title').focus();
  }

  async openLesson(id, step) {
    try {
      this.showPane('step');
      return await this.runner.openLesson(id, step);
    } catch (e) {
      this.showMessage(e.message);
      throw e;
    }
  }

  async openFile(file) {
    return this.addCustom(lessonEntry(await file.text(), file.name, true));
  }

  addCustom(entry) {
    this.catalogue.entries = [...this.catalogue.entries.filter((e) => !(e.custom && e.id === entry.id)), entry];
    if (entry.lesson) return this.openLesson(entry.id, 0);
    this.showMessage(t('file.error', { error: entry.error }));
    this.openList();
    return null;
  }

  onStep({ lesson, step }) {
    const c = this.runner.current();
    this.ui.step.setAttribute('aria-busy', 'true');
    this.view = renderStep(this.ui.step, c.lesson, c.step, {
      runner: this.runner, bcs: this.bcs, act: (fn) => this.act(fn), reducedMotion: this.reducedMotion,
      glossary: this.catalogue.glossary, openGlossary: (term) => this.glossary.open(term), onTaskDone: () => this.update(),
    });
    this.refreshBar();
    const hash = `#lesson=${encodeURIComponent(lesson)}&step=${step + 1}`;
    if (location.hash !== hash) history.replaceState(null, '', location.pathname + location.search + hash);
    this.announce(t('step.announce', { lesson: c.lesson.title, n: step + 1, total: c.lesson.steps.length, title: c.step.title }));
  }

  onAnnounce({ kind, task, hint }) {
    const plain = (h) => String(h ?? '').replace(/<[^>]*>/g, '').trim();
    if (kind === 'correct') this.announce(t('task.announceCorrect', { explanation: plain(task.explanation) }));
    else if (kind === 'wrong') this.announce(t('task.announceWrong', { hint: hint || t('task.wrong') }));
    else if (kind === 'done') this.announce(t('task.announceDone', { prompt: plain(task.prompt) }));
  }

  wireRunner() {
    const r = this.runner;
    r.on('step', (d) => this.onStep(d));
    r.on('shown', () => {
      this.ui.step.removeAttribute('aria-busy');
      this.update();
      // For bench/browser/lessons_bench.mjs: when the first step's scene was drawn.
      if (!performance.getEntriesByName('bcs-first-step-shown').length) performance.mark('bcs-first-step-shown');
    });
    r.on('task', () => this.refreshBar());
    r.on('announce', (d) => this.onAnnounce(d));
    r.on('finished', () => { if (this.assignment || !this.embed) this.openSummary(); });
  }

  async showLink(url) {
    const out = byId('link-output');
    out.textContent = (await copyText(url)) ? t('tools.copied', { url }) : t('tools.copyFailed', { url });
    this.announce(out.textContent);
  }

  wireControls() {
    const { ui, runner, bcs } = this;
    byId('lesson-back').addEventListener('click', () => this.act(() => runner.prevStep()));
    byId('lesson-next').addEventListener('click', () => this.act(() => runner.nextStep()));
    byId('lesson-list-toggle').addEventListener('click', () => (ui.list.hidden ? this.openList() : (this.showPane('step'), byId('step-title')?.focus())));
    ui.explore.addEventListener('change', () => this.act(() => bcs.setPanelsVisible(ui.explore.checked)));
    byId('glossary-open').addEventListener('click', () => this.glossary.open());
    byId('copy-step-link').addEventListener('click', () => this.showLink(location.href));
    byId('copy-scene-link').addEventListener('click', () => this.act(() => {
      const base = new URL(location.pathname, location.origin);
      base.searchParams.set('explore', '1');
      return this.showLink(bcs.sceneUrl(base.href));
    }));
    window.addEventListener('hashchange', () => {
      const d = deepLink();
      const c = runner.current();
      if (d && (!c || c.lesson.id !== d.lesson || c.index !== d.step)) this.openLesson(d.lesson, d.step).catch(() => {});
    });
    bcs.onFrame(() => this.scheduleUpdate());
  }

  publishBridge() {
    const r = this.runner;
    Object.assign(this.bcs, {
      lessons: () => r.lessons(),
      openLesson: (id, step = 0) => this.openLesson(id, step),
      lessonState: () => r.lessonState(),
      answerTask: (id, value) => r.answerTask(id, value),
      revealAnswer: (id) => r.revealAnswer(id),
      runSolution: (id) => r.runSolution(id),
      nextStep: () => r.nextStep(),
      prevStep: () => r.prevStep(),
      lessonSummary: () => r.summary(),
      lessonSettled: () => r.whenShown().catch(() => {}).then(() => r.lessonState()),
      addLessonText: (text, name = 'custom.md') => this.addCustom(lessonEntry(text, name, true)),
    });
  }

  // Where the page opens: a preview, a deep link, the assignment's open lesson, the step last
  // open, or the first lesson.
  // The scene JSON the first step shows, for the app to build first (main.js), or null.
  firstSceneJson({ lesson, step }) {
    try {
      const entry = this.runner.find(lesson);
      this.firstScene = this.runner.sceneOf(entry.lesson, step);
      return sceneJson(this.firstScene);
    } catch {
      return null;  // openLesson will say what is wrong
    }
  }

  async firstLesson() {
    const preview = this.params.get('preview');
    if (preview) {
      const entry = await previewEntry(preview, this.showMessage);
      if (entry) {
        this.catalogue.entries = [...this.catalogue.entries, entry];
        if (entry.lesson) return { lesson: entry.id, step: 0 };
        this.showMessage(t('file.error', { error: entry.error }));
        return null;
      }
    }
    const link = deepLink();
    const entry = (id) => this.catalogue.entries.find((e) => e.id === id);
    if (link && entry(link.lesson)?.lesson && this.runner.inScope(entry(link.lesson))) return link;
    const last = this.store.last;
    if (!this.assignment && !link && last && entry(last.lesson)?.lesson) return last;
    if (!this.assignment && !link && entry(this.catalogue.entries[0]?.id)?.lesson) return { lesson: this.catalogue.entries[0].id, step: 0 };
    const ok = this.runner.lessons();
    if (link) this.showMessage(`there is no lesson ${quoted(link.lesson)} here: showing ${ok[0]?.title ?? 'the list'}`);
    if (this.assignment) {
      const open = ok.find((l) => !l.completed) ?? ok[0];
      return open ? { lesson: open.id, step: last?.lesson === open.id ? last.step : (this.store.lesson(open.id)?.step ?? 0) } : null;
    }
    if (last && ok.some((l) => l.id === last.lesson)) return last;
    return ok[0] ? { lesson: ok[0].id, step: 0 } : null;
  }

  async start() {
    this.wireRunner();
    this.wireControls();
    this.publishBridge();
    let first = null;
    try {
      first = await this.firstLesson();  // read while the app may still be starting
    } finally {
      this.giveFirstScene(first ? this.firstSceneJson(first) : null);
    }
    await this.bcs.sceneReady;
    const json = this.firstScene ? sceneJson(this.firstScene) : null;
    if (json && this.bcs.firstSceneOpened === json) noteSceneShown(this.bcs, this.firstScene);
    this.bcs.setPanelsVisible(false);  // a lesson shows only what it needs; "Explore freely" brings them back
    // A module lost to a trap or an abort is restarted by the bridge (bridge.js): the step's
    // scene is shown again; the progress is the page's and was never lost.
    this.bcs.onRestart(async () => {
      this.bcs.setPanelsVisible(false);
      if (this.runner.current()) await this.runner.show();
    });
    this.refreshNotice();
    if (first) await this.openLesson(first.lesson, first.step).catch(() => this.openList());
    else this.openList();
    readRestWhenIdle(this.catalogue.entries);
    this.embedApi.ready({ lessons: this.runner.entries().map((e) => e.id) });
  }
}

// Starts fetching the lesson files at once (before the app exists); start(bcs, showMessage)
// then runs the lesson page on the app and resolves once the first step is shown.
// `giveFirstScene(json | null)` is called once the first step is known (scene_page.js builds
// that scene first).
export function loadLessons(params) {
  setLanguage(params.get('lang') ?? 'en');
  const catalogue = loadCatalogue({ lang: params.get('lang') ?? 'en' });
  return {
    async start(bcs, showMessage, giveFirstScene) {
      let page;
      try {
        page = new LessonPage({ bcs, showMessage, params, catalogue: await catalogue, giveFirstScene });
      } catch (e) {
        giveFirstScene?.(null);
        throw e;
      }
      await page.start();
    },
  };
}
