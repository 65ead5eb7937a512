// Lesson speed in headless Chromium (issue 11; figures, never a pass/fail):
// - first lesson step drawn after navigation (goal <= 2 s on localhost): the page's
//   'bcs-first-step-shown' mark, set once the first step's scene has been drawn;
// - a step change (goal <= 300 ms): openLesson(id, step) resolving, which waits for the
//   step's scene to be applied and a frame drawn, over every step of every lesson;
// - the scripted run of all lessons (every task answered or solved, as the tests do).
// Usage: node bench/browser/lessons_bench.mjs   (the app must be built)
import { launch, waitForReady } from '../../tests/browser/harness.mjs';
import { readLessons } from '../../scripts/lesson_checks.mjs';
import { buildWeb } from '../../scripts/build_web.mjs';
import { walkLesson } from '../../tests/browser/lesson_walk.mjs';

await buildWeb({ quiet: true });
const lessons = (await readLessons()).filter((e) => e.lesson && e.lesson.language === 'en').map((e) => e.lesson);
const env = await launch();
const stats = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  const q = (p) => s[Math.min(s.length - 1, Math.floor(p * s.length))];
  return `median ${q(0.5).toFixed(0)} ms, p90 ${q(0.9).toFixed(0)} ms, max ${s.at(-1).toFixed(0)} ms (${s.length} samples)`;
};
try {
  // Alternately the lesson page and, as the baseline on the same machine at the same time,
  // the explorer's default scene drawn (the app's own start, no lesson).
  const first = [], explorer = [];
  for (let i = 0; i < 10; ++i) {
    const lesson = i % 2 === 0;
    const context = await env.browser.newContext({ viewport: { width: 1280, height: 720 } });
    const page = await context.newPage();
    await page.goto(env.baseUrl + (lesson ? '' : '?explore=1'));
    await waitForReady(page);
    await page.evaluate(() => window.bcs.lessonsReady ?? window.bcs.sceneReady);
    const mark = lesson ? 'bcs-first-step-shown' : 'bcs-scene-shown';
    await page.waitForFunction((m) => performance.getEntriesByName(m).length > 0, mark);
    (lesson ? first : explorer).push(await page.evaluate((m) => performance.getEntriesByName(m)[0].startTime, mark));
    await context.close();
  }
  console.log(`first lesson step drawn after navigation: ${stats(first)} (goal <= 2000 ms)`);
  console.log(`  baseline, the explorer's scene drawn after navigation: ${stats(explorer)}`);

  const context = await env.browser.newContext({ viewport: { width: 1280, height: 720 } });
  const page = await context.newPage();
  await page.goto(env.baseUrl);
  await waitForReady(page);
  await page.evaluate(() => window.bcs.lessonsReady);
  const change = [];
  for (const l of lessons)
    for (let i = 0; i < l.steps.length; ++i)
      change.push(await page.evaluate(async ([id, n]) => {
        const t0 = performance.now();
        await window.bcs.openLesson(id, n);
        return performance.now() - t0;
      }, [l.id, i]));
  console.log(`step change, scene shown: ${stats(change)} (goal <= 300 ms)`);
  const t0 = performance.now();
  for (const l of lessons) await walkLesson(page, l, { checkWrong: false });
  console.log(`scripted run of all ${lessons.length} lessons (${lessons.reduce((n, l) => n + l.steps.length, 0)} steps, ${lessons.reduce((n, l) => n + l.tasks.length, 0)} tasks): ${((performance.now() - t0) / 1000).toFixed(1)} s`);
  await context.close();
} finally {
  await env.close();
}
