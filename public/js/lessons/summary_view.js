// The end-of-assignment (or end-of-lesson) summary: per lesson its tasks, the answers given,
// right on the first try, tries, time; to copy or download as JSON.
import { el, copyText, download } from './dom.js';
import { t } from './ui_strings.js';

function duration(seconds) {
  const m = Math.floor(seconds / 60), s = seconds % 60;
  return m ? `${m} min ${s} s` : `${s} s`;
}

export function renderSummary(container, summary, { announce }) {
  const json = JSON.stringify({ ...summary, generatedAt: new Date().toISOString() }, null, 2);
  const tables = summary.lessons.map((l) => el('table', { class: 'summary-table' },
    el('caption', {}, `${l.title}: ${t('assignment.score', { score: l.score, total: l.total })}, ${duration(l.seconds)}`),
    el('thead', {}, el('tr', {}, [t('summary.task'), t('summary.answer'), t('summary.firstTry'), t('summary.attempts')].map((h) => el('th', { scope: 'col' }, h)))),
    el('tbody', {}, l.tasks.map((x) => el('tr', {},
      el('th', { scope: 'row' }, x.id),
      el('td', {}, x.kind === 'do' ? (x.usedSolution ? t('summary.solution') : x.done ? t('task.done') : t('task.notYet')) : x.answers.join(', ') || '\u2014'),
      el('td', {}, x.firstTry ? t('summary.yes') : t('summary.no')),
      el('td', {}, String(x.attempts)))))));
  container.replaceChildren(
    el('h2', { id: 'summary-title', tabindex: '-1' }, t('assignment.summary'), summary.title ? `: ${summary.title}` : ''),
    summary.completed ? el('p', { class: 'ok' }, t('assignment.done')) : '',
    el('p', { id: 'summary-score' }, t('assignment.score', { score: summary.score, total: summary.total })),
    el('p', { id: 'summary-time' }, t('assignment.time', { time: duration(summary.seconds) })),
    ...tables,
    el('div', { class: 'control-row' },
      el('button', { type: 'button', id: 'summary-copy', onclick: async () => announce(await copyText(json) ? t('tools.copied', { url: 'JSON' }) : json) }, t('assignment.copy')),
      el('button', { type: 'button', id: 'summary-download', onclick: () => download('bcs-summary.json', json) }, t('assignment.download'))),
    el('pre', { id: 'summary-json', class: 'summary-json', tabindex: '0', 'aria-label': 'JSON' }, json),
  );
}
