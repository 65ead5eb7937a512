// The lesson bridge's logic (web/README.md, "Lessons"): which lesson and step are open, the
// tasks' records (in the progress store), answers checked against what the core computed,
// do-task predicates over state(), solutions, step and lesson completion, the assignment
// summary. No DOM: the page (lesson_page.js) renders what it reports through on().
import { applyScene, stepIndex } from './apply_scene.js';
import { resolveScene, quoted } from './step_scene.js';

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
const freshTask = () => ({ done: false, correct: false, firstTry: false, attempts: 0, answers: [], usedSolution: false, revealed: false });

// Whether a typed value is the expected one: {invalid} for no number / no choice.
function judge(task, value, expected) {
  if (task.choices) {
    const v = String(value ?? '').trim().toLowerCase();
    if (!task.choices.some((c) => c.toLowerCase() === v)) return { invalid: true };
    return { correct: v === String(expected).trim().toLowerCase() };
  }
  const v = parseNumber(value);
  if (v === null) return { invalid: true };
  return { correct: typeof expected === 'number' && Math.abs(v - expected) <= task.tolerance };
}

export class LessonRunner {
  // catalogue: {entries}; store: progress_store.js; assignment: {key, title, ids} or null.
  constructor({ bcs, catalogue, store, assignment = null, reducedMotion = false, now = () => Date.now() }) {
    Object.assign(this, { bcs, catalogue, store, assignment, reducedMotion, now });
    this.listeners = {};
    this.open = null;                 // { entry, step }
    this.queue = Promise.resolve();   // scene changes, one after another
    this.checking = false;
  }

  on(name, fn) {
    (this.listeners[name] ??= []).push(fn);
    return () => { this.listeners[name] = this.listeners[name].filter((f) => f !== fn); };
  }
  emit(name, detail) { (this.listeners[name] ?? []).forEach((fn) => fn(detail)); }

  get lesson() { return this.open?.entry.lesson; }
  get step() { return this.lesson?.steps[this.open.step]; }
  inScope(e) { return !this.assignment || this.assignment.ids.includes(e.id) || e.custom; }
  // The catalogue's entries (an assignment's only, in its order; custom lessons last).
  entries() {
    const list = this.catalogue.entries.filter((e) => this.inScope(e));
    if (!this.assignment) return list;
    const rank = (e) => (e.custom ? Infinity : this.assignment.ids.indexOf(e.id));
    return list.sort((a, b) => rank(a) - rank(b));
  }
  record(id) { return this.store.lesson(id) ?? { tasks: {}, completedSteps: [] }; }
  taskRec(lessonId, taskId) { return this.record(lessonId).tasks[taskId] ?? freshTask(); }
  updateTask(taskId, fn) {
    this.store.updateLesson(this.lesson.id, (r) => fn(r.tasks[taskId] ??= freshTask()));
  }
  stepDone(s) { return s.tasks.every((x) => this.taskRec(this.lesson.id, x.id).done); }
  current() { return this.open ? { lesson: this.lesson, step: this.step, index: this.open.step } : null; }

  find(id) {
    const e = this.catalogue.entries.find((x) => x.id === id && (x.lesson || x.error));
    if (!e) throw new Error(`there is no lesson ${quoted(id)}: the lessons are ${this.catalogue.entries.filter((x) => x.lesson).map((x) => x.id).join(', ')}`);
    if (!e.lesson) throw new Error(e.error);
    return e;
  }

  currentTask(id, kind) {
    if (!this.lesson) throw new Error('no lesson is open: call openLesson(id, step) first');
    const task = this.lesson.tasks.find((x) => x.id === id);
    if (!task) throw new Error(`lesson ${this.lesson.id} has no task ${quoted(id)}`);
    if (task.step !== this.open.step) throw new Error(`task ${quoted(id)} is on step ${task.step + 1}, not on the step shown (${this.open.step + 1})`);
    if (kind && task.kind !== kind) throw new Error(`task ${quoted(id)} is a ${task.kind} task`);
    return task;
  }

  // Step `index` of `lesson`: its scene with the reveals of the predict tasks already answered on top.
  sceneOf(lesson, index) {
    const step = lesson.steps[index];
    return step.tasks.reduce((sc, x) => (x.reveal && this.taskRec(lesson.id, x.id).done ? resolveScene(sc, x.reveal) : sc), step.scene);
  }

  // The step's scene with the reveals of the predict tasks already answered on top; shown
  // after whatever scene change is under way (a failed one does not block the next).
  show() {
    const s = this.sceneOf(this.lesson, this.open.step);
    this.queue = this.queue.catch(() => {}).then(() => applyScene(this.bcs, s, { reducedMotion: this.reducedMotion }));
    return this.queue;
  }
  whenShown() { return this.queue; }

  lessons() {
    return this.entries().filter((e) => e.lesson).map(({ lesson: l }) => ({
      id: l.id, title: l.title, summary: l.summary, minutes: l.minutes, prerequisites: l.prerequisites, steps: l.steps.length,
      tasks: l.tasks.map((x) => ({ id: x.id, step: x.step, kind: x.kind })),
      completedSteps: this.record(l.id).completedSteps?.length ?? 0, completed: Boolean(this.record(l.id).completedAt),
    }));
  }

  async openLesson(id, index = 0) {
    const e = this.find(id);
    const n = e.lesson.steps.length;
    if (!Number.isInteger(index) || index < 0 || index >= n) throw new Error(`lesson ${id} has steps 1 to ${n} (openLesson takes 0 to ${n - 1}), not ${index}`);
    const before = this.open;
    this.open = { entry: e, step: index };
    this.emit('step', { lesson: id, step: index });
    try {
      await this.show();
    } catch (err) {
      // The step's scene was refused (a custom lesson's, a host's goto): back to the step
      // that was open, with its scene, so the student loses nothing; the caller shows why.
      this.open = before;
      if (before) {
        this.emit('step', { lesson: before.entry.id, step: before.step });
        await this.show().catch(() => {});
        this.emit('shown', { lesson: before.entry.id, step: before.step });
      }
      throw err;
    }
    this.store.updateLesson(id, (r) => { r.step = index; r.startedAt ??= this.now(); });
    if (this.assignment?.ids.includes(id)) this.store.updateAssignment(this.assignment.key, (a) => { a.startedAt ??= this.now(); });
    this.store.setLast({ lesson: id, step: index });
    this.checkTasks();
    this.emit('shown', { lesson: id, step: index });
    return this.lessonState();
  }

  lessonState() {
    if (!this.lesson) return { lesson: null, step: null, steps: 0, tasks: [], canNext: false, summary: this.summary() };
    const l = this.lesson, r = this.record(l.id);
    return {
      lesson: l.id, title: l.title, step: this.open.step, steps: l.steps.length, stepTitle: this.step.title,
      tasks: l.tasks.map((x) => {
        const t = this.taskRec(l.id, x.id);
        return { id: x.id, kind: x.kind, step: x.step, done: t.done, correct: t.correct, attempts: t.attempts };
      }),
      canNext: this.stepDone(this.step), completedSteps: r.completedSteps ?? [], completed: Boolean(r.completedAt),
      summary: this.summary(),
    };
  }

  lessonScore(l) {
    return l.tasks.filter((x) => {
      const r = this.taskRec(l.id, x.id);
      return x.kind === 'predict' ? r.firstTry : r.done && !r.usedSolution;
    }).length;
  }

  completeStep(index) {
    const l = this.lesson;
    if (this.record(l.id).completedSteps?.includes(index)) return;
    this.store.updateLesson(l.id, (r) => { r.completedSteps = [...new Set([...(r.completedSteps ?? []), index])].sort((a, b) => a - b); });
    const correct = l.steps[index].tasks.every((x) => (x.kind === 'predict' ? this.taskRec(l.id, x.id).firstTry : !this.taskRec(l.id, x.id).usedSolution));
    this.emit('step-completed', { lesson: l.id, step: index, correct });
    if (this.record(l.id).completedSteps.length !== l.steps.length || this.record(l.id).completedAt) return;
    this.store.updateLesson(l.id, (r) => { r.completedAt = this.now(); });
    this.emit('lesson-completed', { lesson: l.id, score: this.lessonScore(l), total: l.tasks.length });
    const a = this.assignment;
    if (a && a.ids.every((id) => this.catalogue.entries.some((e) => e.id === id && e.lesson && this.record(id).completedAt)))
      this.store.updateAssignment(a.key, (x) => { x.completedAt ??= this.now(); });
  }

  afterTaskChange(task) {
    this.emit('task', { lesson: this.lesson.id, task: task.id });
    if (this.stepDone(this.step)) this.completeStep(this.open.step);
  }

  // Evaluates the open step's do-task predicates on `st` (default state()); marks the ones
  // that now hold. Returns their ids.
  checkTasks(st = null) {
    if (!this.lesson || this.checking) return [];
    this.checking = true;
    const newly = [];
    try {
      st ??= this.bcs.state();
      for (const task of this.step.tasks) {
        if (task.kind !== 'do' || this.taskRec(this.lesson.id, task.id).done) continue;
        let ok = false;
        try { ok = Boolean(task.done.evaluate(st)); } catch { ok = false; }
        if (!ok) continue;
        this.updateTask(task.id, (r) => { r.done = true; r.correct = !r.usedSolution; r.doneAt = this.now(); });
        newly.push(task.id);
        this.emit('announce', { kind: 'done', task });
        this.afterTaskChange(task);
      }
    } finally {
      this.checking = false;
    }
    return newly;
  }

  answerTask(id, value) {
    const task = this.currentTask(id, 'predict');
    const before = this.taskRec(this.lesson.id, id);
    if (before.done) return { correct: before.correct, explanation: task.explanation, hint: null, attempts: before.attempts, already: true };
    const verdict = judge(task, value, task.answer.evaluate(this.bcs.state()));
    if (verdict.invalid) return { correct: false, invalid: true, explanation: '', hint: null, attempts: before.attempts };
    const { correct } = verdict;
    this.updateTask(id, (r) => {
      r.attempts += 1;
      r.answers.push(String(value));
      if (correct) Object.assign(r, { done: true, correct: true, firstTry: r.attempts === 1, doneAt: this.now() });
    });
    const rec = this.taskRec(this.lesson.id, id);
    const hint = correct || task.hints.length === 0 ? null : task.hints[Math.min(rec.attempts, task.hints.length) - 1];
    this.emit('announce', { kind: correct ? 'correct' : 'wrong', task, hint: plain(hint) });
    if (correct) {
      this.afterTaskChange(task);
      if (task.reveal) this.show();
    } else {
      this.emit('task', { lesson: this.lesson.id, task: id });
    }
    return { correct, explanation: correct ? task.explanation : '', hint, attempts: rec.attempts };
  }

  // Gives up on a predict task: it is done, not correct; the answer is returned.
  revealAnswer(id) {
    const task = this.currentTask(id, 'predict');
    const answer = task.answer.evaluate(this.bcs.state());
    if (!this.taskRec(this.lesson.id, id).done) {
      this.updateTask(id, (r) => Object.assign(r, { done: true, revealed: true, doneAt: this.now() }));
      this.afterTaskChange(task);
      if (task.reveal) this.show();
    }
    return { answer, explanation: task.explanation };
  }

  async runSolution(id) {
    const task = this.currentTask(id, 'do');
    if (!this.taskRec(this.lesson.id, id).done) this.updateTask(id, (r) => { r.usedSolution = true; });
    for (const { method, args } of task.solution)
      await this.bcs[method](...(method === 'setConstructionStep' ? [stepIndex(this.bcs, args[0])] : args));
    await this.bcs.waitFrames(1);
    this.checkTasks();
    return { done: this.taskRec(this.lesson.id, id).done };
  }

  async nextStep() {
    if (!this.lesson) throw new Error('no lesson is open');
    if (!this.stepDone(this.step)) throw new Error('this step has tasks that are not done yet');
    this.completeStep(this.open.step);
    if (this.open.step + 1 < this.lesson.steps.length) return this.openLesson(this.lesson.id, this.open.step + 1);
    const ids = this.assignment?.ids ?? [];
    const nextId = ids[ids.indexOf(this.lesson.id) + 1];
    if (ids.includes(this.lesson.id) && nextId && this.catalogue.entries.some((e) => e.id === nextId && e.lesson)) return this.openLesson(nextId, 0);
    this.emit('finished', { lesson: this.lesson.id });
    return this.lessonState();
  }

  async prevStep() {
    if (!this.lesson) throw new Error('no lesson is open');
    if (this.open.step === 0) return this.lessonState();
    return this.openLesson(this.lesson.id, this.open.step - 1);
  }

  lessonSummary(l) {
    const r = this.record(l.id);
    return {
      id: l.id, title: l.title, completed: Boolean(r.completedAt), score: this.lessonScore(l), total: l.tasks.length,
      seconds: r.startedAt ? Math.round(((r.completedAt ?? this.now()) - r.startedAt) / 1000) : 0,
      tasks: l.tasks.map((x) => {
        const t = this.taskRec(l.id, x.id);
        return { id: x.id, kind: x.kind, step: x.step, answers: t.answers, attempts: t.attempts, done: t.done, correct: t.correct,
                 firstTry: x.kind === 'predict' ? t.firstTry : t.done && !t.usedSolution, usedSolution: t.usedSolution, revealed: t.revealed };
      }),
    };
  }

  // The assignment's summary, or the open lesson's when there is no assignment.
  summary() {
    const a = this.assignment;
    const list = a ? a.ids.map((id) => this.catalogue.entries.find((e) => e.id === id)?.lesson).filter(Boolean) : this.lesson ? [this.lesson] : [];
    const lessons = list.map((l) => this.lessonSummary(l));
    const rec = a ? this.store.assignment(a.key) : null;
    return {
      title: a?.title ?? this.lesson?.title ?? '',
      lessons,
      score: lessons.reduce((s, l) => s + l.score, 0),
      total: lessons.reduce((s, l) => s + l.total, 0),
      seconds: rec?.startedAt ? Math.round(((rec.completedAt ?? this.now()) - rec.startedAt) / 1000) : lessons.reduce((s, l) => s + l.seconds, 0),
      completed: lessons.length > 0 && lessons.every((l) => l.completed),
    };
  }
}
