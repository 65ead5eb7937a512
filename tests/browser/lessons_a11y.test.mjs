// Accessibility of the lesson pages (issue 11): one whole lesson completed with the keyboard
// alone (Tab, typing, Enter), the ARIA live region announcing step changes and check results,
// the scene's text description kept up to date, visible focus, targets of at least 24 px and
// no horizontal scrolling at 360 px wide, touch, prefers-reduced-motion (no LIC animation),
// and axe-core reporting no serious or critical violation on the lesson pages.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import { createRequire } from 'node:module';
import { launch } from './harness.mjs';
import { readLessons } from '../../scripts/lesson_checks.mjs';
import { buildWeb } from '../../scripts/build_web.mjs';
import { answersFor, openLessonPage } from './lesson_walk.mjs';

const require = createRequire(import.meta.url);
const axeSource = fs.readFileSync(require.resolve('axe-core/axe.min.js'), 'utf8');
let env, lessons;

const lessonPage = (pagePath, options) => openLessonPage(env, pagePath, options);

// Presses Tab until the element with `id` has the focus (the keyboard is the only input).
async function tabTo(page, id) {
  for (let i = 0; i < 400; ++i) {
    if (await page.evaluate(() => document.activeElement?.id) === id) return;
    await page.keyboard.press('Tab');
  }
  throw new Error(`Tab never reached #${id}`);
}

async function axeViolations(page) {
  // Evaluated by the test driver, not added as a <script>: the page's CSP refuses inline scripts.
  if (!(await page.evaluate(() => 'axe' in window))) await page.evaluate(axeSource);
  const r = await page.evaluate(() => window.axe.run(document, { resultTypes: ['violations'] }));
  return r.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical')
    .map((v) => `${v.id} (${v.impact}): ${v.nodes.slice(0, 3).map((n) => n.target.join(' ')).join(', ')}`);
}

before(async () => {
  await buildWeb({ quiet: true });
  lessons = (await readLessons()).filter((e) => e.lesson).map((e) => e.lesson);
  env = await launch();
});

after(async () => {
  await env?.close();
});

test('a whole lesson is completed with the keyboard alone, with announcements and a live description', async () => {
  const tab = await lessonPage('#lesson=sphere-covers&step=1');
  const { page } = tab;
  const lesson = lessons.find((l) => l.id === 'sphere-covers');
  const state = () => page.evaluate(() => window.bcs.state());
  try {
    for (let i = 0; i < lesson.steps.length; ++i) {
      await page.evaluate(() => window.bcs.lessonSettled());
      await page.waitForFunction((n) => document.getElementById('lesson-announcer').textContent.includes(`step ${n} of`), i + 1);
      for (const task of lesson.steps[i].tasks) {
        if (task.kind === 'predict') {
          const { right, wrong } = answersFor(task, await state());
          await tabTo(page, `task-${task.id}-input`);
          await page.keyboard.type(wrong);
          await page.keyboard.press('Enter');
          await page.waitForFunction(() => /^Not quite/.test(document.getElementById('lesson-announcer').textContent));
          await page.keyboard.press('Control+a');
          await page.keyboard.type(right);
          await page.keyboard.press('Enter');
          await page.waitForFunction(() => /^Correct/.test(document.getElementById('lesson-announcer').textContent));
          assert.equal(await page.locator(`#task-${task.id}-feedback .ok`).textContent(), 'Correct.');
        } else {
          // genus-three: add two pairs with the pair control's own suggestions, by keyboard.
          const button = `control-${task.id}-addPair-apply`;
          const before = await state();
          await tabTo(page, button);
          await page.keyboard.press('Enter');
          await page.waitForFunction((n) => window.bcs.state().scene.singularities.length === n + 2, before.scene.singularities.length);
          await page.waitForFunction((g) => document.getElementById('scene-description').textContent.includes(`genus ${g}`), before.scene.cover.genus + 1);
          await tabTo(page, button);
          await page.keyboard.press('Enter');
          await page.waitForFunction((id) => document.getElementById(`task-${id}-status`).textContent === 'Done.', task.id);
          await page.waitForFunction(() => /^Task done/.test(document.getElementById('lesson-announcer').textContent));
          assert.equal((await state()).scene.cover.genus, 3);
        }
      }
      await page.waitForFunction(() => !document.getElementById('lesson-next').disabled);
      await tabTo(page, 'lesson-next');
      await page.keyboard.press('Enter');
    }
    await page.locator('#lesson-summary').waitFor({ state: 'visible' });
    const ls = await page.evaluate(() => window.bcs.lessonState());
    assert.equal(ls.completed, true);
    const sum = ls.summary.lessons.find((l) => l.id === 'sphere-covers');
    assert.equal(sum.score, 1, 'the do task done by hand is right; every predict had a wrong first try');
    assert.deepEqual(tab.problems, []);
  } finally {
    await tab.close();
  }
});

test('focus is visible and the lesson panel\'s targets are at least 24 px; no horizontal scrolling at 360 px', async () => {
  const tab = await lessonPage('#lesson=layers&step=3', { viewport: { width: 360, height: 740 }, hasTouch: true, isMobile: true, deviceScaleFactor: 2 });
  const { page } = tab;
  try {
    await page.evaluate(() => window.bcs.lessonSettled());
    assert.equal(await page.evaluate(() => document.documentElement.scrollWidth), 360);
    const small = await page.evaluate(() => [...document.querySelectorAll('#lesson button, #lesson input, #lesson select, #lesson summary')]
      .filter((e) => e.offsetParent !== null)
      .map((e) => ({ id: e.id || e.textContent.trim().slice(0, 20), r: e.getBoundingClientRect() }))
      .filter(({ r }) => r.width < 24 || r.height < 24).map(({ id, r }) => `${id} ${r.width}x${r.height}`));
    assert.deepEqual(small, []);
    await tabTo(page, 'lesson-list-toggle');
    const outline = await page.evaluate(() => getComputedStyle(document.activeElement));
    assert.notEqual(outline.outlineStyle, 'none');
    assert.ok(parseFloat(outline.outlineWidth) >= 2, `outline ${outline.outlineWidth}`);
    // Touch: a tap answers and moves on.
    await page.locator('#task-regular-fiber-input').tap();
    await page.locator('#task-regular-fiber-input').fill('3');
    await page.locator('#task-regular-fiber-check').tap();
    await page.locator('#control-show-regular-fiber-apply').tap();
    await page.waitForFunction(() => !document.getElementById('lesson-next').disabled);
    await page.locator('#lesson-next').tap();
    await page.waitForFunction(() => window.bcs.lessonState().step === 3);
    assert.deepEqual(tab.problems, []);
  } finally {
    await tab.close();
  }
});

test('with prefers-reduced-motion the flow lines stay still', async () => {
  const tab = await lessonPage('#lesson=lifting&step=4', { reducedMotion: 'reduce' });
  const { page } = tab;
  try {
    await page.evaluate(() => window.bcs.lessonSettled());
    await page.locator('#control-flow-lic-on').check();
    await page.locator('#control-flow-lic-animate').check();
    await page.waitForFunction(() => window.bcs.state().lic.on);
    assert.equal((await page.evaluate(() => window.bcs.state())).lic.animate, false);
    await page.evaluate(() => window.bcs.openLesson('lifting', 0));
    const st = await page.evaluate(() => window.bcs.state());
    assert.equal(st.lic.on, true, 'the step shows the field as lines');
    assert.equal(st.lic.animate, false);
  } finally {
    await tab.close();
  }
});

test('axe-core finds no serious or critical violation on the lesson pages', async () => {
  const tab = await lessonPage('#lesson=layers&step=3');
  const { page } = tab;
  try {
    await page.evaluate(() => window.bcs.lessonSettled());
    const found = [];
    found.push(...(await axeViolations(page)).map((v) => `step: ${v}`));
    await page.evaluate(() => window.bcs.openLesson('riemann-hurwitz', 1));
    found.push(...(await axeViolations(page)).map((v) => `facts and math: ${v}`));
    await page.locator('#glossary-open').click();
    found.push(...(await axeViolations(page)).map((v) => `glossary: ${v}`));
    await page.keyboard.press('Escape');
    await page.locator('#lesson-list-toggle').click();
    await page.locator('#teacher summary').click();
    found.push(...(await axeViolations(page)).map((v) => `list: ${v}`));
    assert.deepEqual(found, []);
  } finally {
    await tab.close();
  }
  const summary = await lessonPage('?lessons=sphere-covers&title=A#lesson=sphere-covers&step=1');
  try {
    await summary.page.locator('#lesson-list-toggle').click();
    await summary.page.locator('#summary-open').click();
    assert.deepEqual(await axeViolations(summary.page), []);
  } finally {
    await summary.close();
  }
});
