// Walking a lesson through the page's lesson bridge, as a student would with the right
// answers: every predict task first refuses a wrong answer and then takes the core's value,
// every do task's `done` is false before its solution and true after, Next is refused while a
// task is open and moves on once all are done. Used by lessons.test.mjs and lessons_bench.mjs.
import assert from 'node:assert/strict';
import { waitForReady } from './harness.mjs';

// The lesson page (pagePath after the site's root) in a new context, the lessons ready.
// `problems` collects uncaught page errors.
export async function openLessonPage(env, pagePath = '', { viewport = { width: 1000, height: 720 }, init, ...options } = {}) {
  const context = await env.browser.newContext({ viewport, ...options });
  if (init) await context.addInitScript(init);
  const page = await context.newPage();
  const problems = [];
  page.on('pageerror', (e) => problems.push(e.message));
  await page.goto(env.baseUrl + pagePath);
  await waitForReady(page);
  await page.evaluate(() => window.bcs.lessonsReady);
  return { page, context, problems, close: () => context.close() };
}

const call = (page, name, ...args) => page.evaluate(async ([n, a]) => {
  try { return { value: await window.bcs[n](...a) }; } catch (e) { return { error: e.message }; }
}, [name, args]);

export const lessonCall = call;

// The answer the core computed for a predict task on `state`, and one that is wrong.
export function answersFor(task, state) {
  const expected = task.answer.evaluate(state);
  if (task.choices) return { right: String(expected), wrong: task.choices.find((c) => c !== String(expected)) };
  return { right: String(expected), wrong: String(expected + 1) };
}

export async function walkLesson(page, lesson, { checkWrong = true } = {}) {
  let r = await call(page, 'openLesson', lesson.id, 0);
  assert.equal(r.error, undefined, `${lesson.file}: openLesson: ${r.error}`);
  for (let i = 0; i < lesson.steps.length; ++i) {
    const step = lesson.steps[i];
    const where = `${lesson.file}:${step.line} (step ${i + 1})`;
    let ls = (await call(page, 'lessonSettled')).value;
    assert.equal(ls.lesson, lesson.id, where);
    assert.equal(ls.step, i, where);
    if (step.tasks.length) {
      const next = await call(page, 'nextStep');
      assert.match(next.error ?? '', /not done yet/, `${where}: Next is refused while a task is open`);
    }
    for (const task of step.tasks) {
      if (task.kind === 'predict') {
        const state = (await call(page, 'state')).value;
        const { right, wrong } = answersFor(task, state);
        if (checkWrong) {
          const w = (await call(page, 'answerTask', task.id, wrong)).value;
          assert.equal(w.correct, false, `${where}: '${task.id}' refuses ${wrong}`);
        }
        const ok = (await call(page, 'answerTask', task.id, right)).value;
        assert.equal(ok.correct, true, `${where}: '${task.id}' takes the core's value ${right}`);
        await call(page, 'lessonSettled');
      } else {
        const before = (await call(page, 'state')).value;
        assert.equal(Boolean(task.done.evaluate(before)), false, `${where}: '${task.id}' is not done before its solution`);
        assert.equal((await call(page, 'lessonState')).value.tasks.find((x) => x.id === task.id).done, false);
        const run = await call(page, 'runSolution', task.id);
        assert.equal(run.error, undefined, `${where}: '${task.id}' solution: ${run.error}`);
        assert.equal(run.value.done, true, `${where}: '${task.id}' is done after its solution`);
        assert.equal(Boolean(task.done.evaluate((await call(page, 'state')).value)), true);
      }
    }
    ls = (await call(page, 'lessonState')).value;
    assert.equal(ls.canNext, true, `${where}: every task done, Next is allowed`);
    r = await call(page, 'nextStep');
    assert.equal(r.error, undefined, `${where}: nextStep: ${r.error}`);
  }
  return (await call(page, 'lessonState')).value;
}
