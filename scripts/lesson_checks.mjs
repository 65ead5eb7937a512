// The lesson checks shared by scripts/lint_lessons.mjs and the browser tests:
// - readLessons(): parse every lesson file lessons/index.yaml lists (in every language found),
//   each either a lesson or its `file:line: what is wrong`;
// - checkInBrowser(page, lesson): open every step of a parsed lesson through the page's lesson
//   bridge and check, against the state() the app reports, that the scene loads, every claim
//   holds, every predict answer is a value a student can type (a number, or one of the
//   choices), and every do task's `done` is false before its solution and true after.
// The expressions are evaluated here in Node with the page's own interpreter, on the page's
// state(), so a check reads exactly what the page would.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');

export async function readLessons() {
  const { parseLesson, LessonError } = await import('../public/js/lessons/lesson_format.js');
  const { parseDocument } = await import('../public/vendor/lesson_libs.js');
  const dir = path.join(root, 'lessons');
  const index = parseDocument(fs.readFileSync(path.join(dir, 'index.yaml'), 'utf8'));
  if (index.errors.length) return [{ file: 'lessons/index.yaml', error: `lessons/index.yaml: ${index.errors[0].message}` }];
  const ids = index.toJS().lessons ?? [];
  const out = [];
  for (const id of ids) {
    const files = fs.readdirSync(dir).filter((f) => f.startsWith(`${id}.`) && f.endsWith('.md')).sort();
    if (!files.length) out.push({ id, file: `lessons/${id}.en.md`, error: `lessons/index.yaml lists '${id}' but there is no lessons/${id}.en.md` });
    for (const f of files) {
      const file = `lessons/${f}`;
      try {
        const lesson = parseLesson(fs.readFileSync(path.join(dir, f), 'utf8'), file);
        if (lesson.id !== id) throw new LessonError(file, 2, `the header says id ${lesson.id}, but the file name says ${id}`);
        out.push({ id, file, lesson });
      } catch (e) {
        if (!(e instanceof LessonError)) throw e;
        out.push({ id, file, error: e.message });
      }
    }
  }
  return out;
}

const evalOn = (compiled, state) => {
  try { return { value: compiled.evaluate(state) }; } catch (e) { return { error: e.message }; }
};
const where = (lesson, step, line) => `${lesson.file}:${line ?? step.line}`;

// Opens step `i` in the page; returns {state, ms} or {error}.
async function openStep(page, lesson, i) {
  return page.evaluate(async ([id, n]) => {
    const t0 = performance.now();
    try {
      await window.bcs.openLesson(id, n);
      return { state: window.bcs.state(), ms: performance.now() - t0 };
    } catch (e) {
      return { error: e.message };
    }
  }, [lesson.id, i]);
}

export async function checkInBrowser(page, lesson) {
  const problems = [];
  const timings = [];
  for (let i = 0; i < lesson.steps.length; ++i) {
    const step = lesson.steps[i];
    const opened = await openStep(page, lesson, i);
    if (opened.error) { problems.push(`${where(lesson, step)}: step ${i + 1}'s scene does not load: ${opened.error}`); continue; }
    timings.push(opened.ms);
    const state = opened.state;
    if (state.scene.error) problems.push(`${where(lesson, step)}: step ${i + 1}: the app reports ${state.scene.error}`);
    for (const c of step.claims) {
      const r = evalOn(c.check, state);
      if (r.error || !r.value) problems.push(`${where(lesson, step, c.line)}: claim '${c.check.source}' does not hold on step ${i + 1}'s scene (${r.error ?? JSON.stringify(r.value)})`);
    }
    for (const task of step.tasks) {
      if (task.kind === 'predict') {
        const r = evalOn(task.answer, state);
        const ok = !r.error && (task.choices ? task.choices.includes(String(r.value)) : typeof r.value === 'number' && Number.isFinite(r.value));
        if (!ok) problems.push(`${where(lesson, step, task.line)}: task '${task.id}': the answer '${task.answer.source}' gives ${r.error ?? JSON.stringify(r.value)}, ${task.choices ? 'not one of its choices' : 'not a number'}`);
        continue;
      }
      const before = evalOn(task.done, state);
      if (before.error || before.value) problems.push(`${where(lesson, step, task.line)}: task '${task.id}': done '${task.done.source}' already holds before the student acts`);
      const ran = await page.evaluate(async (id) => {
        try { return await window.bcs.runSolution(id); } catch (e) { return { error: e.message }; }
      }, task.id);
      const after = evalOn(task.done, await page.evaluate(() => window.bcs.state()));
      if (ran.error) problems.push(`${where(lesson, step, task.line)}: task '${task.id}': its solution fails: ${ran.error}`);
      else if (after.error || !after.value || !ran.done) problems.push(`${where(lesson, step, task.line)}: task '${task.id}': done '${task.done.source}' is still false after its solution`);
    }
  }
  return { problems, timings };
}
