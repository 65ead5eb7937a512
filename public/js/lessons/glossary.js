// The glossary, one click away: a modal <dialog> listing every term of
// lessons/glossary.<language>.yaml; open(term) scrolls to that term and focuses it.
import { el } from './dom.js';
import { t } from './ui_strings.js';

export function createGlossary(terms) {
  const list = el('dl', { class: 'glossary-list' });
  const dialog = el('dialog', { id: 'glossary', 'aria-labelledby': 'glossary-title' },
    el('div', { class: 'glossary-head' },
      el('h2', { id: 'glossary-title' }, t('glossary.title')),
      el('button', { type: 'button', id: 'glossary-close', onclick: () => dialog.close() }, t('glossary.close'))),
    list);
  document.body.append(dialog);
  // The terms' text, with its math, is laid out when the glossary is first opened.
  const fill = () => {
    if (list.childElementCount) return;
    list.append(...Object.entries(terms).flatMap(([id, g]) => [
      el('dt', { id: `term-${id}`, tabindex: '-1' }, g.title),
      el('dd', { html: g.html }),
    ]));
  };
  return {
    open(term) {
      fill();
      if (!dialog.open) dialog.showModal();
      const target = term && document.getElementById(`term-${term}`);
      if (target) {
        target.scrollIntoView({ block: 'start' });
        target.focus();
      }
    },
  };
}
