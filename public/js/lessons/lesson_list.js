// The lesson list: every lesson with its progress (or the error that keeps it from opening),
// opening a lesson file from disk, and the teachers' assignment form that builds a link
// `?lessons=a,b&title=...`.
import { el, copyText } from './dom.js';
import { t } from './ui_strings.js';

function lessonItem(entry, info, ctx) {
  if (!entry.lesson) {
    return el('li', { class: 'lesson-item broken' }, el('p', { class: 'error', role: 'note' }, t('list.broken', { error: entry.error })));
  }
  const l = entry.lesson;
  const progress = info.completed ? t('list.completed') : t('list.progress', { done: info.completedSteps, total: info.steps });
  const pre = l.prerequisites.length ? el('p', { class: 'muted' }, t('list.prerequisites', { list: l.prerequisites.join(', ') })) : '';
  return el('li', { class: `lesson-item${info.completed ? ' done' : ''}` },
    el('button', { type: 'button', class: 'lesson-open', id: `open-${l.id}`, onclick: () => ctx.open(l.id) },
      el('span', { class: 'lesson-name' }, l.title, entry.custom ? ` (${t('list.custom')})` : ''),
      el('span', { class: 'lesson-meta' }, `${t('list.minutes', { minutes: l.minutes })} \u00b7 ${progress}`)),
    el('progress', { max: String(info.steps), value: String(info.completedSteps), 'aria-label': progress }),
    el('p', { class: 'muted' }, l.summary), pre);
}

function teacherForm(runner, ctx) {
  const boxes = runner.lessons().filter((l) => !ctx.isCustom(l.id)).map((l) =>
    el('label', { class: 'choice' }, el('input', { type: 'checkbox', value: l.id, id: `assign-${l.id}` }), ' ', l.title));
  const title = el('input', { type: 'text', id: 'assign-title', autocomplete: 'off' });
  const out = el('output', { id: 'assign-link', class: 'link-output' });
  const copy = el('button', { type: 'button', id: 'assign-copy', hidden: true, onclick: async () => { await copyText(out.textContent); } }, t('teacher.copy'));
  const form = el('form', { id: 'assign-form', onsubmit: (e) => {
    e.preventDefault();
    const ids = boxes.map((b) => b.querySelector('input')).filter((i) => i.checked).map((i) => i.value);
    if (!ids.length) { out.textContent = t('teacher.none'); copy.hidden = true; return; }
    const url = new URL(location.pathname, location.origin);
    url.searchParams.set('lessons', ids.join(','));
    if (title.value.trim()) url.searchParams.set('title', title.value.trim());
    out.textContent = url.href;
    copy.hidden = false;
  } },
  el('fieldset', {}, el('legend', {}, t('teacher.lessons')), boxes),
  el('div', { class: 'control-row' }, el('label', { for: title.id }, t('teacher.name')), title),
  el('div', { class: 'control-row' }, el('button', { type: 'submit', id: 'assign-make' }, t('teacher.make')), copy),
  el('p', {}, t('teacher.link'), ': ', out));
  return el('details', { class: 'teacher', id: 'teacher' }, el('summary', {}, t('teacher.title')), form);
}

// Renders the list into `container`. ctx: {open(id), openFile(file), isCustom(id), embed}.
export function renderList(container, runner, ctx) {
  const infos = new Map(runner.lessons().map((l) => [l.id, l]));
  const items = runner.entries().map((e) => lessonItem(e, infos.get(e.id), ctx));
  const file = el('input', { type: 'file', id: 'lesson-file', accept: '.md,text/markdown,text/plain' });
  file.addEventListener('change', () => file.files[0] && ctx.openFile(file.files[0]));
  const heading = runner.assignment ? t('assignment.title', { title: runner.assignment.title }) : t('list.title');
  container.replaceChildren(
    el('h2', { id: 'lesson-list-title', tabindex: '-1' }, heading),
    el('ol', { class: 'lesson-items' }, items),
    runner.assignment ? el('p', {}, el('button', { type: 'button', id: 'summary-open', onclick: ctx.openSummary }, t('assignment.open'))) : '',
    ctx.embed ? '' : el('p', { class: 'control-row' }, el('label', { for: file.id }, t('tools.openFile')), file),
    ctx.embed || runner.assignment ? '' : teacherForm(runner, ctx),
  );
}
