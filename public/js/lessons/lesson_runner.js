// The lesson bridge's logic (web/README.md, "Lessons"): which lesson and step are open, the
// tasks' records (in the progress store), answers checked against what the core computed,
// do-task predicates over state(), solutions, step and lesson completion, the assignment
// summary. No DOM: the page (lesson_page.js) renders what it reports through on().
import { applyScene, stepIndex } from './apply_scene.js';
import { resolveScene } from './step_scene.js';

// A typed answer as a number: "3", "-1/2", "0.5", with a Unicode minus allowed.
export function parseNumber(value) {
  if (typeof value === 'number') return Number.isFinite(value) ? value : null;
  const s = String(value ?? '').trim().replace(/\u2212/g, '-').replace(/\s+/g, '');
  const m = s.match(/^([+-]?\d+(?:\.\d+)?)(?:\/(\d+(?:\.\d+)?))?$/);
  if (!m) return null;
  const v = m[2] === undefined ? Number(m[1]) : Number(m[1]) / Number(m[2]);
  return Number.isFinite(v) ? v : null;
}

const plain = (html) => String(html ?? '').replace(/<[^>]*>/g, '').replace(/\s+/g, ' ').trim();

export function createLessonRunner({ bcs, catalogue, store, assignment = null, reducedMotion = false, now = () => Date.now() }) {
  const listeners = {};
  const emit = (name, detail) => (listeners[name] ?? []).forEach((fn) => fn(detail));
  let current = null;   // { entry, step }
  let queue = Promise.resolve();  // scene changes, one after another
  let checking = false;

  const entries = () => catalogue.entries;
  const inScope = (e) => !assignment || assignment.ids.includes(e.id) || e.custom;
  const find = (id) => {
    const e = entries().find((x) => x.id === id && (x.lesson || x.error));
    if (!e) throw new Error(`there is no lesson '${id}': the lessons are ${entries().filter((x) => x.lesson).map((x) => x.id).join(', ')}`);
    if (!e.lesson) throw new Error(e.error);
    return e;
  };
  const lesson = () => current?.entry.lesson;
  const step = () => lesson()?.steps[current.step];
  const record = (id) => store.lesson(id) ?? { tasks: {}, completedSteps: [] };
  const taskRec = (lessonId, taskId) => record(lessonId).tasks[taskId] ?? { done: false, correct: false, firstTry: false, attempts: 0, answers: [], usedSolution: false, revealed: false };
  const updateTask = (taskId, fn) => store.updateLesson(lesson().id, (r) => {
    const t = r.tasks[taskId] ?? (r.tasks[taskId] = { done: false, correct: false, firstTry: false, attempts: 0, answers: [], usedSolution: false, revealed: false });
    fn(t);
  });
  const currentTask = (id, kind) => {
    if (!lesson()) throw new Error('no lesson is open: call openLesson(id, step) first');
    const task = lesson().tasks.find((x) => x.id === id);
    if (!task) throw new Error(`lesson ${lesson().id} has no task '${id}'`);
    if (task.step !== current.step) throw new Error(`task '${id}' is on step ${task.step + 1}, not on the step shown (${current.step + 1})`);
    if (kind && task.kind !== kind) throw new Error(`task '${id}' is a ${task.kind} task`);
    return task;
  };
  const stepDone = (s) => s.tasks.every((x) => taskRec(lesson().id, x.id).done);

  // The step's scene with the reveals of the predict tasks already answered on top.
  const stepScene = () => step().tasks.reduce((sc, x) => (x.reveal && taskRec(lesson().id, x.id).done ? resolveScene(sc, x.reveal) : sc), step().scene);
  const show = () => {
    const s = stepScene();
    const shown = queue.catch(() => {}).then(() => applyScene(bcs, s, { reducedMotion }));  // a failed scene does not block the next
    queue = shown;
    return shown;
  };

  const lessonScore = (l) => {
    let score = 0;
    for (const x of l.tasks) {
      const r = taskRec(l.id, x.id);
      if (x.kind === 'predict' ? r.firstTry : r.done && !r.usedSolution) score += 1;
    }
    return score;
  };

  function completeStep(index) {
    const l = lesson();
    if (record(l.id).completedSteps?.includes(index)) return;
    store.updateLesson(l.id, (r) => { r.completedSteps = [...new Set([...(r.completedSteps ?? []), index])].sort((a, b) => a - b); });
    const tasks = l.steps[index].tasks;
    const correct = tasks.every((x) => (x.kind === 'predict' ? taskRec(l.id, x.id).firstTry : !taskRec(l.id, x.id).usedSolution));
    emit('step-completed', { lesson: l.id, step: index, correct });
    if (record(l.id).completedSteps.length === l.steps.length && !record(l.id).completedAt) {
      store.updateLesson(l.id, (r) => { r.completedAt = now(); });
      emit('lesson-completed', { lesson: l.id, score: lessonScore(l), total: l.tasks.length });
      if (assignment && assignment.ids.every((id) => entries().some((e) => e.id === id && e.lesson && record(id).completedAt)))
        store.updateAssignment(assignment.key, (a) => { a.completedAt ??= now(); });
    }
  }

  function afterTaskChange(task) {
    emit('task', { lesson: lesson().id, task: task.id });
    if (stepDone(step())) completeStep(current.step);
  }

  // Evaluates the open step's do-task predicates on state(); marks the ones that now hold.
  function checkTasks(st = null) {
    if (!lesson() || checking) return [];
    checking = true;
    const newly = [];
    try {
      st ??= bcs.state();
      for (const task of step().tasks) {
        if (task.kind !== 'do' || taskRec(lesson().id, task.id).done) continue;
        let ok = false;
        try { ok = Boolean(task.done.evaluate(st)); } catch { ok = false; }
        if (!ok) continue;
        updateTask(task.id, (r) => { r.done = true; r.correct = !r.usedSolution; r.doneAt = now(); });
        newly.push(task.id);
        emit('announce', { kind: 'done', task });
        afterTaskChange(task);
      }
    } finally {
      checking = false;
    }
    return newly;
  }

  function lessonSummary(l) {
    const r = record(l.id);
    return {
      id: l.id, title: l.title, completed: Boolean(r.completedAt), score: lessonScore(l), total: l.tasks.length,
      seconds: r.startedAt ? Math.round(((r.completedAt ?? now()) - r.startedAt) / 1000) : 0,
      tasks: l.tasks.map((x) => {
        const t = taskRec(l.id, x.id);
        return { id: x.id, kind: x.kind, step: x.step, answers: t.answers, attempts: t.attempts, done: t.done,
                 correct: t.correct, firstTry: x.kind === 'predict' ? t.firstTry : t.done && !t.usedSolution, usedSolution: t.usedSolution, revealed: t.revealed };
      }),
    };
  }

  function summary() {
    const list = assignment ? assignment.ids.map((id) => entries().find((e) => e.id === id)?.lesson).filter(Boolean) : lesson() ? [lesson()] : [];
    const lessons = list.map(lessonSummary);
    const a = assignment ? store.assignment(assignment.key) : null;
    return {
      title: assignment?.title ?? lesson()?.title ?? '',
      lessons,
      score: lessons.reduce((s, l) => s + l.score, 0),
      total: lessons.reduce((s, l) => s + l.total, 0),
      seconds: a?.startedAt ? Math.round(((a.completedAt ?? now()) - a.startedAt) / 1000) : lessons.reduce((s, l) => s + l.seconds, 0),
      completed: lessons.length > 0 && lessons.every((l) => l.completed),
    };
  }

  const api = {
    on(name, fn) { (listeners[name] ??= []).push(fn); return () => { listeners[name] = listeners[name].filter((f) => f !== fn); }; },
    get assignment() { return assignment; },
    entries: () => entries().filter(inScope),
    lessons: () => entries().filter((e) => e.lesson && inScope(e)).map(({ lesson: l }) => ({
      id: l.id, title: l.title, summary: l.summary, minutes: l.minutes, prerequisites: l.prerequisites, steps: l.steps.length,
      tasks: l.tasks.map((x) => ({ id: x.id, step: x.step, kind: x.kind })),
      completedSteps: record(l.id).completedSteps?.length ?? 0, completed: Boolean(record(l.id).completedAt),
    })),
    current: () => (current ? { lesson: lesson(), step: step(), index: current.step } : null),
    async openLesson(id, index = 0) {
      const e = find(id);
      const n = e.lesson.steps.length;
      if (!Number.isInteger(index) || index < 0 || index >= n) throw new Error(`lesson ${id} has steps 1 to ${n} (openLesson takes 0 to ${n - 1}), not ${index}`);
      current = { entry: e, step: index };
      store.updateLesson(id, (r) => { r.step = index; r.startedAt ??= now(); });
      if (assignment && assignment.ids.includes(id)) store.updateAssignment(assignment.key, (a) => { a.startedAt ??= now(); });
      store.setLast({ lesson: id, step: index });
      emit('step', { lesson: id, step: index });
      await show();
      checkTasks();
      emit('shown', { lesson: id, step: index });
      return api.lessonState();
    },
    lessonState() {
      if (!lesson()) return { lesson: null, step: null, steps: 0, tasks: [], canNext: false, summary: summary() };
      const l = lesson();
      return {
        lesson: l.id, title: l.title, step: current.step, steps: l.steps.length, stepTitle: step().title,
        tasks: l.tasks.map((x) => {
          const r = taskRec(l.id, x.id);
          return { id: x.id, kind: x.kind, step: x.step, done: r.done, correct: r.correct, attempts: r.attempts };
        }),
        canNext: stepDone(step()),
        completedSteps: record(l.id).completedSteps ?? [],
        completed: Boolean(record(l.id).completedAt),
        summary: summary(),
      };
    },
    answerTask(id, value) {
      const task = currentTask(id, 'predict');
      const before = taskRec(lesson().id, id);
      if (before.done) return { correct: before.correct, explanation: task.explanation, hint: null, attempts: before.attempts, already: true };
      const expected = task.answer.evaluate(bcs.state());
      let correct;
      if (task.choices) {
        const v = String(value ?? '').trim().toLowerCase();
        if (!task.choices.some((c) => c.toLowerCase() === v)) return { correct: false, invalid: true, explanation: '', hint: null, attempts: before.attempts };
        correct = v === String(expected).trim().toLowerCase();
      } else {
        const v = parseNumber(value);
        if (v === null) return { correct: false, invalid: true, explanation: '', hint: null, attempts: before.attempts };
        correct = typeof expected === 'number' && Math.abs(v - expected) <= task.tolerance;
      }
      updateTask(id, (r) => {
        r.attempts += 1;
        r.answers.push(String(value));
        if (correct) { r.done = true; r.correct = true; r.firstTry = r.attempts === 1; r.doneAt = now(); }
      });
      const rec = taskRec(lesson().id, id);
      const hint = correct || task.hints.length === 0 ? null : task.hints[Math.min(rec.attempts, task.hints.length) - 1];
      emit('announce', { kind: correct ? 'correct' : 'wrong', task, hint: plain(hint) });
      if (correct) {
        afterTaskChange(task);
        if (task.reveal) show();
      } else {
        emit('task', { lesson: lesson().id, task: id });
      }
      return { correct, explanation: correct ? task.explanation : '', hint, attempts: rec.attempts };
    },
    // Gives up on a predict task: it is done, not correct; the answer is returned.
    revealAnswer(id) {
      const task = currentTask(id, 'predict');
      const expected = task.answer.evaluate(bcs.state());
      if (!taskRec(lesson().id, id).done) {
        updateTask(id, (r) => { r.done = true; r.revealed = true; r.doneAt = now(); });
        afterTaskChange(task);
        if (task.reveal) show();
      }
      return { answer: expected, explanation: task.explanation };
    },
    async runSolution(id) {
      const task = currentTask(id, 'do');
      if (!taskRec(lesson().id, id).done) updateTask(id, (r) => { r.usedSolution = true; });
      for (const { method, args } of task.solution)
        await bcs[method](...(method === 'setStep' ? [stepIndex(bcs, args[0])] : args));
      await bcs.waitFrames(1);
      checkTasks();
      return { done: taskRec(lesson().id, id).done };
    },
    checkTasks,
    async nextStep() {
      if (!lesson()) throw new Error('no lesson is open');
      if (!stepDone(step())) throw new Error('this step has tasks that are not done yet');
      completeStep(current.step);
      if (current.step + 1 < lesson().steps.length) return api.openLesson(lesson().id, current.step + 1);
      const nextId = assignment ? assignment.ids[assignment.ids.indexOf(lesson().id) + 1] : null;
      if (nextId && entries().some((e) => e.id === nextId && e.lesson)) return api.openLesson(nextId, 0);
      emit('finished', { lesson: lesson().id });
      return api.lessonState();
    },
    async prevStep() {
      if (!lesson()) throw new Error('no lesson is open');
      if (current.step === 0) return api.lessonState();
      return api.openLesson(lesson().id, current.step - 1);
    },
    summary,
    whenShown: () => queue,
  };
  return api;
}
