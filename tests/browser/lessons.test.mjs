// The lessons (issue 11) in headless Chromium: the page opens on the first lesson with the
// panels hidden; every step of every lesson is walked through the lesson bridge (predict
// tasks take the core's value and refuse others, do-task predicates are false before their
// solution and true after, Next waits for the tasks), and the lint's scene checks pass;
// progress survives a reload; deep links and assignment links open the right step; the
// assignment summary is right; the teachers' form builds the link; custom lessons open from
// a file and a same-origin preview; a malformed lesson is reported with its file and line
// while the others work; blocked or full storage does not stop the page.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { launch, openPage, waitForReady, root } from './harness.mjs';
import { readLessons, checkInBrowser } from '../../scripts/lesson_checks.mjs';
import { buildWeb } from '../../scripts/build_web.mjs';
import { walkLesson, lessonCall as call, answersFor, openLessonPage } from './lesson_walk.mjs';

let env, lessons;
const tmp = [];

const lessonPage = (pagePath, options) => openLessonPage(env, pagePath, options);

before(async () => {
  await buildWeb({ quiet: true });
  lessons = (await readLessons()).filter((e) => e.lesson).map((e) => e.lesson).filter((l) => l.language === 'en');
  env = await launch();
});

after(async () => {
  await env?.close();
  tmp.forEach((d) => fs.rmSync(d, { recursive: true, force: true }));
});

test('every lesson file parses, with 5 to 12 steps, at least 2 predict and 1 do task', async () => {
  const entries = await readLessons();
  assert.deepEqual(entries.filter((e) => e.error).map((e) => e.error), []);
  assert.equal(lessons.length, 9);
  for (const l of lessons) {
    assert.ok(l.steps.length >= 5 && l.steps.length <= 12, `${l.file}: ${l.steps.length} steps`);
    assert.ok(l.tasks.filter((t) => t.kind === 'predict').length >= 2, `${l.file}: predict tasks`);
    assert.ok(l.tasks.filter((t) => t.kind === 'do').length >= 1, `${l.file}: do tasks`);
  }
});

test('the page opens on the first lesson with the panels hidden and the scene described', async () => {
  const tab = await lessonPage('');
  try {
    const ls = await tab.page.evaluate(() => window.bcs.lessonState());
    assert.equal(ls.lesson, 'prologue');
    assert.equal(ls.step, 0);
    const st = await tab.page.evaluate(() => window.bcs.state());
    assert.equal(st.panelsVisible, false, 'ImGui windows are hidden in a lesson');
    assert.equal(st.scene.N, 4);
    assert.equal(await tab.page.locator('#step-title').textContent(), lessons[0].steps[0].title);
    assert.match(await tab.page.locator('#lesson-step-of').textContent(), /Step 1 of 9/);
    assert.match(await tab.page.locator('#scene-description').textContent(), /^4-fold cover of a torus: 2 ramification points, connected, genus 4\./);
    assert.equal(await tab.page.locator('#lesson-next').isDisabled(), true, 'Next waits for the step\'s task');
    await tab.page.locator('#explore-freely').check();
    await tab.page.waitForFunction(() => window.bcs.state().panelsVisible);
    assert.deepEqual(tab.problems, []);
  } finally {
    await tab.close();
  }
});

test('every step of every lesson: scenes load, claims hold, do tasks false before and true after their solution', async () => {
  const tab = await lessonPage('');
  try {
    const problems = [];
    for (const l of lessons) problems.push(...(await checkInBrowser(tab.page, l)).problems);
    assert.deepEqual(problems, []);
  } finally {
    await tab.close();
  }
});

test('a scripted run of all lessons through the bridge completes each one, every task checked', async () => {
  const tab = await lessonPage('');
  try {
    const completed = [];
    const t0 = performance.now();
    for (const l of lessons) {
      const ls = await walkLesson(tab.page, l);
      assert.equal(ls.completed, true, `${l.id} completed`);
      assert.equal(ls.completedSteps.length, l.steps.length);
      const sum = ls.summary.lessons.find((x) => x.id === l.id);
      assert.equal(sum.total, l.tasks.length);
      // Wrong first answers were given on purpose: only the do tasks count as right first try.
      assert.equal(sum.score, 0, `${l.id}: every do task used its solution, every predict had a wrong first try`);
      completed.push(l.id);
    }
    console.log(`scripted run of ${completed.length} lessons: ${((performance.now() - t0) / 1000).toFixed(1)} s`);
    assert.deepEqual(tab.problems, []);
  } finally {
    await tab.close();
  }
});

test('predict tasks take the core\'s value in other forms and refuse nonsense without counting it', async () => {
  const tab = await lessonPage('#lesson=index-relation&step=1');
  try {
    const ls = await tab.page.evaluate(() => window.bcs.lessonState());
    assert.equal(ls.lesson, 'index-relation');
    const task = lessons.find((l) => l.id === 'index-relation').steps[0].tasks[0];
    const st = await tab.page.evaluate(() => window.bcs.state());
    assert.equal(answersFor(task, st).right, '-2', 'the lifted index the app measured');
    const bad = (await call(tab.page, 'answerTask', task.id, 'two')).value;
    assert.equal(bad.invalid, true);
    assert.equal(bad.attempts, 0, 'nonsense is not a try');
    const minus = (await call(tab.page, 'answerTask', task.id, '\u22122')).value;
    assert.equal(minus.correct, true, 'a Unicode minus sign is a minus');
    assert.match(minus.explanation, /saddle/);
    const again = (await call(tab.page, 'answerTask', task.id, '5')).value;
    assert.equal(again.already, true, 'an answered task stays answered');
  } finally {
    await tab.close();
  }
});

test('progress survives a reload', async () => {
  const tab = await lessonPage('#lesson=layers&step=1');
  try {
    const l = lessons.find((x) => x.id === 'layers');
    const st = await tab.page.evaluate(() => window.bcs.state());
    const r = (await call(tab.page, 'answerTask', 'sheets', answersFor(l.tasks[0], st).right)).value;
    assert.equal(r.correct, true);
    await call(tab.page, 'nextStep');
    await tab.page.reload();
    await waitForReady(tab.page);
    await tab.page.evaluate(() => window.bcs.lessonsReady);
    const ls = await tab.page.evaluate(() => window.bcs.lessonState());
    assert.equal(ls.lesson, 'layers');
    assert.equal(ls.step, 1, 'the step the student was on');
    const rec = ls.tasks.find((x) => x.id === 'sheets');
    assert.deepEqual([rec.done, rec.correct, rec.attempts], [true, true, 1]);
    assert.deepEqual(ls.completedSteps, [0]);
    await tab.page.locator('#lesson-list-toggle').click();
    assert.match(await tab.page.locator('#open-layers').textContent(), /1 of 6 steps/);
  } finally {
    await tab.close();
  }
});

test('deep links open the right step and follow hash changes', async () => {
  const tab = await lessonPage('#lesson=riemann-hurwitz&step=4');
  try {
    let ls = await tab.page.evaluate(() => window.bcs.lessonState());
    assert.deepEqual([ls.lesson, ls.step], ['riemann-hurwitz', 3]);
    assert.equal((await tab.page.evaluate(() => window.bcs.state())).scene.singularities.length, 6, 'the step\'s scene');
    await tab.page.evaluate(() => { location.hash = 'lesson=lifting&step=2'; });
    await tab.page.waitForFunction(() => window.bcs.lessonState().lesson === 'lifting');
    ls = await tab.page.evaluate(() => window.bcs.lessonSettled());
    assert.equal(ls.step, 1);
    // The link is written once the clipboard answers (asynchronous), so wait for the output to show it.
    const linkShown = (re) => tab.page.waitForFunction((src) => new RegExp(src).test(document.getElementById('link-output').textContent), re.source);
    await tab.page.locator('#copy-step-link').click();
    await linkShown(/#lesson=lifting&step=2$/);
    await tab.page.locator('#copy-scene-link').click();
    await linkShown(/\?explore=1&scene=/);
    const out = await tab.page.locator('#link-output').textContent();
    const url = out.slice(out.indexOf('http'));
    assert.match(url, /\?explore=1&scene=/);
    const other = await openPage(env, { pagePath: url.slice(url.indexOf('?')) });
    await waitForReady(other.page);
    await other.page.evaluate(() => window.bcs.sceneReady);
    const s = await other.page.evaluate(() => window.bcs.sceneState());
    assert.equal(s.N, 2);
    assert.equal(s.arrangement, 'base', 'the lesson step\'s scene, in the explorer');
    await other.close();
  } finally {
    await tab.close();
  }
});

test('an assignment link lists its lessons, runs them in order and ends with a correct summary', async () => {
  const tab = await lessonPage('?lessons=sphere-covers,cut-independence&title=Week%203');
  try {
    const list = await tab.page.evaluate(() => window.bcs.lessons().map((l) => l.id));
    assert.deepEqual(list, ['sphere-covers', 'cut-independence']);
    let ls = await tab.page.evaluate(() => window.bcs.lessonState());
    assert.equal(ls.lesson, 'sphere-covers', 'the first lesson of the assignment');
    const a = lessons.find((l) => l.id === 'sphere-covers'), b = lessons.find((l) => l.id === 'cut-independence');
    await walkLesson(tab.page, a, { checkWrong: false });
    ls = await tab.page.evaluate(() => window.bcs.lessonState());
    assert.equal(ls.lesson, 'cut-independence', 'Next after the last step opens the next lesson');
    await walkLesson(tab.page, b, { checkWrong: false });
    const sum = await tab.page.evaluate(() => window.bcs.lessonSummary());
    assert.equal(sum.title, 'Week 3');
    assert.equal(sum.completed, true);
    assert.deepEqual(sum.lessons.map((l) => l.id), ['sphere-covers', 'cut-independence']);
    const predicts = a.tasks.concat(b.tasks).filter((t) => t.kind === 'predict').length;
    assert.equal(sum.total, a.tasks.length + b.tasks.length);
    assert.equal(sum.score, predicts, 'every predict right on the first try; the do tasks used "Show me"');
    for (const l of sum.lessons) for (const t of l.tasks) {
      if (t.kind === 'predict') assert.deepEqual([t.attempts, t.firstTry, t.answers.length], [1, true, 1]);
      else assert.deepEqual([t.done, t.usedSolution, t.firstTry], [true, true, false]);
    }
    assert.ok(sum.seconds >= 0);
    await tab.page.locator('#lesson-summary').waitFor({ state: 'visible' });
    assert.match(await tab.page.locator('#summary-title').textContent(), /Week 3/);
    assert.match(await tab.page.locator('#summary-score').textContent(), new RegExp(`${predicts} of ${sum.total}`));
    const shown = JSON.parse(await tab.page.locator('#summary-json').textContent());
    assert.deepEqual(shown.lessons, sum.lessons);
    const [download] = await Promise.all([tab.page.waitForEvent('download'), tab.page.locator('#summary-download').click()]);
    assert.equal(download.suggestedFilename(), 'bcs-summary.json');
  } finally {
    await tab.close();
  }
});

test('the teachers\' form builds the assignment link', async () => {
  const tab = await lessonPage('');
  try {
    await tab.page.locator('#lesson-list-toggle').click();
    await tab.page.locator('#teacher summary').click();
    await tab.page.locator('#assign-layers').check();
    await tab.page.locator('#assign-riemann-hurwitz').check();
    await tab.page.locator('#assign-title').fill('Handles, week 2');
    await tab.page.locator('#assign-make').click();
    const url = new URL(await tab.page.locator('#assign-link').textContent());
    assert.equal(url.searchParams.get('lessons'), 'layers,riemann-hurwitz');
    assert.equal(url.searchParams.get('title'), 'Handles, week 2');
    assert.equal(url.origin + url.pathname, env.baseUrl);
  } finally {
    await tab.close();
  }
});

const CUSTOM = `---
id: my-test
title: A teacher's lesson
summary: Written in a minute.
minutes: 2
prerequisites: []
language: en
---

## One step

\`\`\`scene
surface: torus
N: 5
singularities: [[75, 1], [375, -1]]
\`\`\`

\`\`\`predict
id: n
question: How many sheets?
answer: scene.N
\`\`\`
`;

test('a custom lesson opens from a file and from a same-origin preview link, not from another origin', async () => {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'bcs-lesson-'));
  tmp.push(dir);
  const file = path.join(dir, 'mine.md');
  fs.writeFileSync(file, CUSTOM);
  const tab = await lessonPage('');
  try {
    await tab.page.locator('#lesson-list-toggle').click();
    await tab.page.locator('#lesson-file').setInputFiles(file);
    await tab.page.waitForFunction(() => window.bcs.lessonState().lesson === 'my-test');
    await tab.page.evaluate(() => window.bcs.lessonSettled());
    assert.equal((await tab.page.evaluate(() => window.bcs.state())).scene.N, 5);
    assert.equal((await call(tab.page, 'answerTask', 'n', '5')).value.correct, true);
  } finally {
    await tab.close();
  }
  const preview = await lessonPage('?preview=lessons/layers.en.md');
  try {
    assert.equal((await preview.page.evaluate(() => window.bcs.lessonState())).lesson, 'layers');
  } finally {
    await preview.close();
  }
  const far = await lessonPage('?preview=http://example.invalid/x.md');
  try {
    assert.match(await far.page.locator('#message-text').textContent(), /must come from this site/);
    assert.equal((await far.page.evaluate(() => window.bcs.lessonState())).lesson, 'prologue');
  } finally {
    await far.close();
  }
});

test('a malformed lesson is reported with its file, line and what is wrong; the others still work', async () => {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'bcs-public-'));
  tmp.push(dir);
  fs.cpSync(path.join(root, 'public'), dir, { recursive: true });
  const file = path.join(dir, 'lessons/layers.en.md');
  fs.writeFileSync(file, fs.readFileSync(file, 'utf8').replace('answer: scene.N\nhints: [It is', 'answer: 3\nhints: [It is'));
  const broken = await launch({ publicDir: dir });
  const saved = env;
  env = broken;
  try {
    const tab = await lessonPage('#lesson=lifting&step=1');
    try {
      assert.equal((await tab.page.evaluate(() => window.bcs.lessonState())).lesson, 'lifting', 'another lesson opens');
      await tab.page.locator('#lesson-list-toggle').click();
      const error = await tab.page.locator('.lesson-item.broken').textContent();
      assert.match(error, /lessons\/layers\.en\.md:\d+: task 'sheets' answer '3' is a bare literal/);
      const list = await tab.page.evaluate(() => window.bcs.lessons().map((l) => l.id));
      assert.ok(!list.includes('layers') && list.includes('prologue') && list.length === 8);
      const r = await call(tab.page, 'openLesson', 'layers', 0);
      assert.match(r.error, /layers\.en\.md:\d+/);
      assert.deepEqual(tab.problems, []);
    } finally {
      await tab.close();
    }
  } finally {
    env = saved;
    await broken.close();
  }
});

for (const [name, init, notice] of [
  ['blocked', () => Object.defineProperty(window, 'localStorage', { get() { throw new DOMException('blocked', 'SecurityError'); } }), /this browser does not let the page store it/],
  ['full', () => { Storage.prototype.setItem = () => { throw new DOMException('full', 'QuotaExceededError'); }; }, /storage is full/],
]) {
  test(`with storage ${name} the lessons still work and say progress is kept for this visit`, async () => {
    const tab = await lessonPage('#lesson=layers&step=1', { init });
    try {
      const ls = await tab.page.evaluate(() => window.bcs.lessonState());
      assert.equal(ls.lesson, 'layers');
      const r = (await call(tab.page, 'answerTask', 'sheets', '3')).value;
      assert.equal(r.correct, true);
      assert.equal((await tab.page.evaluate(() => window.bcs.lessonState())).tasks.find((x) => x.id === 'sheets').done, true);
      await tab.page.locator('#lesson-notice').waitFor({ state: 'visible' });
      assert.match(await tab.page.locator('#lesson-notice').textContent(), notice);
      assert.deepEqual(tab.problems, []);
    } finally {
      await tab.close();
    }
  });
}

test('the bridge facts lessons use: state().scene.ramification and fiberAt', async () => {
  const tab = await openPage(env, { pagePath: '?explore=1' });
  try {
    await waitForReady(tab.page);
    await tab.page.evaluate(() => window.bcs.sceneReady);
    const r = await tab.page.evaluate(async () => {
      const b = window.bcs;
      await b.loadSceneJson(JSON.stringify({ schema: 1, mesh: { kind: 'primitive', name: 'torus', faces: 1200 }, N: 4,
        field: { mode: 'prescribed', singularities: [[75, 2], [375, -1], [225, -1]], holonomy: [] } }));
      const s = b.sceneState();
      const vertex = b.fiberAt({ vertex: 75 }).fiber;
      const face = b.fiberAt({ face: 10 }).fiber;
      let bad = null;
      try { b.fiberAt({ vertex: 99999 }); } catch (e) { bad = e.message; }
      return { s, vertex, face, bad };
    });
    const gcd = (a, b) => (b ? gcd(b, a % b) : Math.abs(a));
    assert.equal(r.s.ramification.length, 3);
    for (const x of r.s.ramification) {
      assert.equal(x.preimages, gcd(x.k, 4), `vertex ${x.vertex}: gcd(k, N) lifts`);
      assert.equal(x.e, 4 / gcd(x.k, 4));
      assert.equal(x.coverVertices.length, x.preimages);
      assert.deepEqual(x.lifted, Array(x.preimages).fill((x.k - 4) / gcd(x.k, 4) + 1), 'measured lifted index = (k - N)/gcd + 1');
      assert.equal(x.expectedLifted, (x.k - 4) / gcd(x.k, 4) + 1);
      for (const a of x.coneAngle) assert.ok(Math.abs(a / x.baseAngle - x.e) < 1e-9, `cone angle ${a} = e x ${x.baseAngle}`);
    }
    assert.deepEqual([r.vertex.baseVertex, r.vertex.count, r.vertex.k], [75, 2, 2]);
    assert.deepEqual([r.face.baseVertex, r.face.count], [-1, 4]);
    assert.match(r.bad, /vertex 99999 does not exist/);
  } finally {
    await tab.close();
  }
});
