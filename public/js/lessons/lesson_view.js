// The open step in the lesson panel: its text (sanitised), the expandable precise statement,
// the live facts with their glossary links, and its tasks as HTML forms (predict: a number
// or a choice, Check, hints, the explanation; do: the prompt, its controls, Show me). Every
// action goes through the lesson runner (the bridge's calls).
import { el } from './dom.js';
import { t } from './ui_strings.js';
import { FACTS, formatFact } from './lesson_facts.js';
import { buildControls } from './lesson_controls.js';

function predictForm(task, ctx) {
  const { runner } = ctx;
  const rec = () => runner.lessonState().tasks.find((x) => x.id === task.id);
  const feedback = el('div', { class: 'task-feedback', id: `task-${task.id}-feedback` });
  let input;
  if (task.choices) {
    input = el('fieldset', { class: 'choices' }, el('legend', { class: 'visually-hidden' }, t('task.answer')),
      task.choices.map((c, i) => el('label', { class: 'choice' },
        el('input', { type: 'radio', name: `task-${task.id}`, value: c, id: `task-${task.id}-choice-${i}` }), ' ', c)));
  } else {
    input = el('div', { class: 'control-row' }, el('label', { for: `task-${task.id}-input` }, t('task.answer')),
      el('input', { type: 'text', id: `task-${task.id}-input`, inputmode: 'decimal', autocomplete: 'off', 'aria-describedby': feedback.id }));
  }
  const reveal = el('button', { type: 'button', id: `task-${task.id}-reveal`, hidden: true, onclick: () => {
    const r = runner.revealAnswer(task.id);
    feedback.replaceChildren(el('p', {}, t('task.revealed', { answer: r.answer })), el('div', { html: r.explanation }));
    done();
  } }, t('task.reveal'));
  const submit = el('button', { type: 'submit', id: `task-${task.id}-check` }, t('task.check'));
  const form = el('form', { class: 'task-form', onsubmit: (e) => {
    e.preventDefault();
    const value = task.choices ? form.querySelector('input[type=radio]:checked')?.value : form.querySelector('input[type=text]').value;
    if (value === undefined) { feedback.replaceChildren(el('p', {}, t('task.choose'))); return; }
    const r = runner.answerTask(task.id, value);
    if (r.invalid) { feedback.replaceChildren(el('p', {}, task.choices ? t('task.choose') : t('task.badNumber'))); return; }
    if (r.correct) {
      feedback.replaceChildren(el('p', { class: 'ok' }, t('task.correct')), el('div', { html: r.explanation }));
      done();
    } else {
      feedback.replaceChildren(el('p', { class: 'wrong' }, t('task.wrong')), r.hint ? el('div', { class: 'hint', html: r.hint }) : '');
      if (r.attempts >= 2) reveal.hidden = false;
    }
  } }, input, el('div', { class: 'control-row' }, submit, reveal));
  const done = () => {
    form.querySelectorAll('input, button').forEach((x) => { x.disabled = true; });
    ctx.onTaskDone();
  };
  const r = rec();
  if (r?.done) {
    form.querySelectorAll('input, button').forEach((x) => { x.disabled = true; });
    feedback.replaceChildren(el('p', { class: r.correct ? 'ok' : '' }, r.correct ? t('task.correct') : t('task.done')), el('div', { html: task.explanation }));
  }
  return el('section', { class: 'task task-predict', id: `task-${task.id}`, 'aria-labelledby': `task-${task.id}-title` },
    el('h3', { id: `task-${task.id}-title` }, t('task.predict')), el('div', { html: task.question }), form, feedback);
}

function doForm(task, ctx) {
  const { runner } = ctx;
  const status = el('p', { class: 'task-status', id: `task-${task.id}-status` });
  const explanation = el('div', { class: 'task-feedback' });
  const showMe = el('button', { type: 'button', id: `task-${task.id}-solution`, onclick: () => ctx.act(() => runner.runSolution(task.id)) }, t('task.showMe'));
  // The controls show the scene's current values: built once the step's scene is shown, and
  // again whenever the scene changes (the focused control keeps the focus).
  const controls = el('div', { class: 'task-controls-slot' });
  let builtFor = null;
  const buildFor = (state) => {
    const key = `${state.scene.revision}:${state.scene.constructionStep}:${state.scene.explode}:${state.scene.realization.mode}`;
    if (key === builtFor) return;
    builtFor = key;
    const active = document.activeElement;
    if (active?.type === 'range' && controls.contains(active)) return;  // a slider in use updates itself
    const focused = active?.id;
    controls.replaceChildren(buildControls(task, { ...ctx, state }) ?? '');
    if (focused && controls.querySelector(`#${CSS.escape(focused)}`)) document.getElementById(focused).focus();
  };
  const hints = task.hints.length ? el('details', { class: 'hint' }, el('summary', {}, t('task.hint')), task.hints.map((h) => el('div', { html: h }))) : null;
  const section = el('section', { class: 'task task-do', id: `task-${task.id}`, 'aria-labelledby': `task-${task.id}-title` },
    el('h3', { id: `task-${task.id}-title` }, t('task.do')), el('div', { html: task.prompt }), controls, hints,
    el('div', { class: 'control-row' }, showMe), status, explanation);
  section.refresh = (state) => {
    if (state) buildFor(state);
    const r = runner.lessonState().tasks.find((x) => x.id === task.id);
    status.textContent = r?.done ? t('task.done') : t('task.notYet');
    status.className = `task-status ${r?.done ? 'ok' : ''}`;
    if (r?.done && !explanation.childElementCount && task.explanation) explanation.append(el('div', { html: task.explanation }));
    showMe.disabled = Boolean(r?.done);
  };
  section.refresh();
  return section;
}

function factsList(step, ctx) {
  if (!step.facts.length) return null;
  const rows = step.facts.map((f) => {
    const def = f.key ? FACTS[f.key] : { label: f.label, value: f.value, term: f.term, format: 'number' };
    const label = f.key ? t(def.label) : f.label;
    const term = def.term && ctx.glossary[def.term] ? def.term : null;
    const dd = el('dd', {});
    const dt = el('dt', {}, label, term ? el('button', { type: 'button', class: 'term', 'aria-label': t('glossary.term', { term: ctx.glossary[term].title }),
      onclick: () => ctx.openGlossary(term) }, '?') : '');
    return { dt, dd, update: (state) => {
      const hidden = f.after && !ctx.runner.lessonState().tasks.find((x) => x.id === f.after)?.done;
      dd.textContent = hidden ? t('facts.hidden') : formatFact(def, state, t);
    } };
  });
  const dl = el('dl', { class: 'facts', 'aria-label': t('facts.title') }, rows.flatMap((r) => [r.dt, r.dd]));
  dl.update = (state) => rows.forEach((r) => r.update(state));
  return dl;
}

// Renders step `step` into `container`; returns {update(state)} for live values.
export function renderStep(container, lesson, step, ctx) {
  const facts = factsList(step, ctx);
  const tasks = step.tasks.map((task) => (task.kind === 'predict' ? predictForm(task, ctx) : doForm(task, ctx)));
  container.replaceChildren(
    el('h2', { id: 'step-title', tabindex: '-1' }, step.title),
    el('div', { class: 'step-text', html: step.html.replace(/<h[12][^>]*>.*?<\/h[12]>/, '') }),
    step.precise ? el('details', { class: 'precise' }, el('summary', {}, t('step.precise')), el('div', { html: step.precise })) : '',
    facts ?? '',
    ...tasks,
  );
  return {
    update(state) {
      facts?.update(state);
      tasks.forEach((x) => x.refresh?.(state));
    },
  };
}

