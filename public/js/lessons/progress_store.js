// Lesson progress in localStorage, under one key. When the browser blocks storage (private
// modes, a sandboxed iframe) or it is full, the progress is kept in memory for this visit and
// `problem` says why ('blocked' | 'full'); nothing else changes for the student.
const KEY = 'bcs-lessons-v1';

function openStorage() {
  try {
    const s = window.localStorage;
    s.getItem(KEY);
    return s;
  } catch {
    return null;
  }
}

export function createProgressStore(storage = openStorage()) {
  let problem = storage ? null : 'blocked';
  let data = { lessons: {}, assignments: {}, last: null };
  try {
    const text = storage?.getItem(KEY);
    if (text) {
      const parsed = JSON.parse(text);
      if (parsed && typeof parsed === 'object' && parsed.lessons) data = { assignments: {}, last: null, ...parsed };
    }
  } catch {
    data = { lessons: {}, assignments: {}, last: null };  // damaged: start again rather than fail
  }
  const save = () => {
    if (!storage || problem === 'blocked') return;
    try {
      storage.setItem(KEY, JSON.stringify(data));
      problem = null;
    } catch (e) {
      problem = e?.name === 'SecurityError' ? 'blocked' : 'full';
    }
  };
  return {
    get problem() { return problem; },
    lesson: (id) => data.lessons[id] ?? null,
    // fn(record) changes the record of lesson `id` (created empty) and the store saves it.
    updateLesson(id, fn) {
      const rec = data.lessons[id] ?? (data.lessons[id] = { step: 0, completedSteps: [], tasks: {}, startedAt: null, completedAt: null });
      fn(rec);
      save();
      return rec;
    },
    resetLesson(id) {
      delete data.lessons[id];
      save();
    },
    assignment: (key) => data.assignments[key] ?? null,
    updateAssignment(key, fn) {
      const rec = data.assignments[key] ?? (data.assignments[key] = { startedAt: null, completedAt: null });
      fn(rec);
      save();
      return rec;
    },
    get last() { return data.last; },
    setLast(last) {
      data.last = last;
      save();
    },
  };
}
