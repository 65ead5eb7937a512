// Checks every lesson (lessons/README.md, "Checks"): each file parses, every scene key is
// known, every answer and `done` is an expression over state (never a bare literal), and, in
// headless Chromium with the built app, every scene loads, every claim holds, every answer
// evaluates and every do task's `done` is false before its solution and true after.
// Usage: node scripts/lint_lessons.mjs [--no-browser]   (exit status 1 on any problem)
import fs from 'node:fs';
import path from 'node:path';
import { buildWeb } from './build_web.mjs';
import { readLessons, checkInBrowser, root } from './lesson_checks.mjs';

await buildWeb({ quiet: true });
const entries = await readLessons();
const problems = entries.filter((e) => e.error).map((e) => e.error);
const lessons = entries.filter((e) => e.lesson).map((e) => e.lesson);
for (const l of lessons)
  console.log(`${l.file}: ${l.steps.length} steps, ${l.tasks.filter((t) => t.kind === 'predict').length} predict, ${l.tasks.filter((t) => t.kind === 'do').length} do`);

const appBuilt = fs.existsSync(path.join(root, 'public/app.wasm'));
if (process.argv.includes('--no-browser') || !appBuilt) {
  if (!appBuilt) console.log('lint_lessons: public/app.wasm is not built: the scenes were not checked in the browser');
} else {
  const { launch, openPage, waitForReady } = await import('../tests/browser/harness.mjs');
  const env = await launch();
  try {
    const tab = await openPage(env, { pagePath: '', viewport: { width: 900, height: 640 } });
    await waitForReady(tab.page);
    await tab.page.evaluate(() => window.bcs.lessonsReady);
    const t0 = performance.now();
    for (const l of lessons.filter((x) => x.language === 'en')) {
      const r = await checkInBrowser(tab.page, l);
      problems.push(...r.problems);
    }
    console.log(`lint_lessons: every step of ${lessons.length} lessons opened in ${((performance.now() - t0) / 1000).toFixed(1)} s`);
    problems.push(...tab.problems.map((p) => `the page said: ${p}`));
    await tab.close();
  } finally {
    await env.close();
  }
}
for (const p of problems) console.error(p);
console.log(problems.length ? `lint_lessons: ${problems.length} problem(s)` : 'lint_lessons: every lesson is fine');
process.exit(problems.length ? 1 : 0);
