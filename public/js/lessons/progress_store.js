// Lesson progress, saved under one key (public/js/saved_state.js): in localStorage, or in
// memory for this visit when the browser blocks storage (private modes, a sandboxed iframe)
// or it is full; `problem` then says why ('blocked' | 'full'); nothing else changes for the
// student.
import { SAVED_KEYS, openStorage, savedValue } from '../saved_state.js';

export function createProgressStore(storage = openStorage()) {
  const saved = savedValue(SAVED_KEYS.lessons, storage);
  let data = { lessons: {}, assignments: {}, last: null };
  const stored = saved.read();
  if (stored && typeof stored === 'object' && stored.lessons && typeof stored.lessons === 'object') data = { assignments: {}, last: null, ...stored };
  const save = () => saved.write(data);
  return {
    get problem() { return saved.problem; },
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
