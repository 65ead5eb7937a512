// The lessons the site ships: lessons/index.yaml lists their ids in order; each lesson is
// lessons/<id>.<language>.md (English when the language has no file), the glossary
// lessons/glossary.<language>.yaml. A lesson that cannot be fetched or read becomes an
// entry with its error (file, line, what is wrong); every other lesson still works.
import { parseDocument } from '../../vendor/lesson_libs.js';
import { parseLesson, renderMarkdown, lazyProperty, LessonError } from './lesson_format.js';

const lessonsUrl = new URL('../../lessons/', import.meta.url);

async function fetchText(url) {
  const res = await fetch(url);
  if (!res.ok) throw new Error(`cannot fetch ${url.pathname ?? url} (HTTP ${res.status})`);
  return res.text();
}

function yaml(text, file) {
  const doc = parseDocument(text);
  if (doc.errors.length) {
    const e = doc.errors[0];
    throw new LessonError(file, e.linePos?.[0]?.line ?? 1, e.message.split('\n')[0]);
  }
  return doc.toJS();
}

// One entry: {id, file, lesson} or {id, file, error}.
export function lessonEntry(text, file, custom = false) {
  try {
    const lesson = parseLesson(text, file);
    return { id: lesson.id, file, lesson, error: null, custom };
  } catch (e) {
    if (!(e instanceof LessonError)) throw e;
    return { id: file.replace(/^.*\//, '').replace(/\.md$/, ''), file, lesson: null, error: e.message, custom };
  }
}

// An entry whose file is read when its lesson or error is first asked for (reading all nine
// lessons with their math takes longer than showing the first step).
function lazyEntry(id, file, text) {
  let read = null;
  const get = () => {
    if (read) return read;
    const entry = lessonEntry(text, file);
    read = entry.lesson && entry.lesson.id !== id
      ? { lesson: null, error: `${file}:2: the header says id ${entry.lesson.id}, but lessons/index.yaml lists it as ${id}` }
      : entry;
    return read;
  };
  return { id, file, custom: false, get lesson() { return get().lesson; }, get error() { return get().error; } };
}

async function loadOne(id, lang, base) {
  for (const l of lang === 'en' ? ['en'] : [lang, 'en']) {
    const file = `lessons/${id}.${l}.md`;
    try {
      return lazyEntry(id, file, await fetchText(new URL(`${id}.${l}.md`, base)));
    } catch (e) {
      if (l === 'en') return { id, file, lesson: null, error: `${file}: ${e.message}` };
    }
  }
  return null;
}

// Reads every lesson not read yet, one per idle moment (after the first step is shown).
export function readRestWhenIdle(entries) {
  const idle = window.requestIdleCallback ?? ((fn) => setTimeout(fn, 50));
  const next = (i) => {
    if (i >= entries.length) return;
    void entries[i].lesson;
    idle(() => next(i + 1));
  };
  idle(() => next(0));
}

async function loadGlossary(lang, base) {
  for (const l of lang === 'en' ? ['en'] : [lang, 'en']) {
    let text;
    try { text = await fetchText(new URL(`glossary.${l}.yaml`, base)); } catch { continue; }
    const raw = yaml(text, `lessons/glossary.${l}.yaml`) ?? {};
    // The terms' math is rendered when the glossary is first opened, not before the first step.
    return Object.fromEntries(Object.entries(raw).map(([term, v]) => [term, lazyProperty({ title: v.title ?? term }, 'html', () => renderMarkdown(v.text ?? ''))]));
  }
  return {};
}

// Loads the index, every lesson and the glossary. Never throws for a broken lesson.
export async function loadCatalogue({ lang = 'en', base = lessonsUrl } = {}) {
  let index;
  try {
    index = yaml(await fetchText(new URL('index.yaml', base)), 'lessons/index.yaml');
  } catch (e) {
    return { entries: [{ id: 'index', file: 'lessons/index.yaml', lesson: null, error: e.message }], glossary: {}, languages: ['en'] };
  }
  const ids = Array.isArray(index?.lessons) ? index.lessons.map(String) : [];
  const [entries, glossary] = await Promise.all([
    Promise.all(ids.map((id) => loadOne(id, lang, base))),
    loadGlossary(lang, base).catch(() => ({})),
  ]);
  return { entries, glossary, languages: index.languages ?? ['en'] };
}
