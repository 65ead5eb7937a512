// The lesson page's first scene (issue 11, first step within 2 s): the app builds the first
// step's scene from the build's public/lessons/step_scenes.json while the lesson code still
// loads (public/js/lessons/first_scene.js), and the lesson page does not build it again. The
// copy is only trusted while the lesson file is the one the build read, and a wrong copy
// costs a rebuild, never a wrong scene.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { createHash } from 'node:crypto';
import { launch, root } from './harness.mjs';
import { buildWeb } from '../../scripts/build_web.mjs';
import { openLessonPage } from './lesson_walk.mjs';
import { parseLesson } from '../../public/js/lessons/lesson_format.js';
import { sceneJson } from '../../public/js/lessons/step_scene.js';

let env;
const tmp = [];

before(async () => {
  await buildWeb({ quiet: true });
  env = await launch();
});

after(async () => {
  await env?.close();
  tmp.forEach((d) => fs.rmSync(d, { recursive: true, force: true }));
});

const stepScene = (text, file, step) => sceneJson(parseLesson(text, file).steps[step].scene);
const lessonText = (dir, id) => fs.readFileSync(path.join(dir, `lessons/${id}.en.md`), 'utf8');
const revision = (page) => page.evaluate(() => window.bcs.state().scene.revision);
const firstSceneOpened = (page) => page.evaluate(() => window.bcs.firstSceneOpened);

// Opens the lesson page at `hash` on `site`, runs `check(page)`, and asks for no page error.
async function onLessonPage(site, hash, check) {
  const tab = await openLessonPage(site, hash);
  try {
    await check(tab.page);
    assert.deepEqual(tab.problems, []);
  } finally {
    await tab.close();
  }
}

// A copy of public/ changed by `edit(dir)`, served on its own.
async function withSite(edit, fn) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'bcs-public-'));
  tmp.push(dir);
  fs.cpSync(path.join(root, 'public'), dir, { recursive: true });
  edit(dir);
  const site = await launch({ publicDir: dir });
  try {
    await fn(site, dir);
  } finally {
    await site.close();
  }
}

test('the build\'s step scenes are each lesson file\'s own, with its SHA-256', async () => {
  const built = JSON.parse(fs.readFileSync(path.join(root, 'public/lessons/step_scenes.json'), 'utf8'));
  const files = fs.readdirSync(path.join(root, 'lessons')).filter((f) => f.endsWith('.md') && f !== 'README.md');
  assert.deepEqual(Object.keys(built.files).sort(), files.sort());
  for (const f of files) {
    const text = fs.readFileSync(path.join(root, 'lessons', f), 'utf8');
    const lesson = parseLesson(text, f);
    assert.deepEqual(built.files[f].scenes, lesson.steps.map((s) => sceneJson(s.scene)), f);
    assert.equal(built.files[f].sha256, createHash('sha256').update(text).digest('hex'), f);
  }
});

for (const [where, hash, id, step] of [['the first lesson', '', 'prologue', 0], ['a deep link', '#lesson=layers&step=3', 'layers', 2]]) {
  test(`${where}: the app builds the step's scene once, and the lesson opens on it without a rebuild`, async () => {
    await onLessonPage(env, hash, async (page) => {
      const want = stepScene(lessonText(path.join(root, 'public'), id), id, step);
      assert.equal(await firstSceneOpened(page), want);
      assert.deepEqual(await page.evaluate(() => [window.bcs.lessonState().lesson, window.bcs.lessonState().step]), [id, step]);
      const r = await revision(page);
      await page.evaluate(([l, s]) => window.bcs.openLesson(l, s), [id, step]);
      assert.equal(await revision(page), r, 'the scene shown is the step\'s: opening the step again keeps it');
    });
  });
}

test('a lesson file edited after the build is read as it is now: its scene, not the build\'s', async () => {
  await withSite((dir) => {
    const file = path.join(dir, 'lessons/prologue.en.md');
    fs.writeFileSync(file, fs.readFileSync(file, 'utf8').replace('surface: torus\n  N: 4\n', 'surface: torus\n  N: 3\n'));
  }, (site, dir) => onLessonPage(site, '', async (page) => {
    const want = stepScene(lessonText(dir, 'prologue'), 'prologue', 0);
    assert.match(want, /"N":3/);
    assert.equal(await firstSceneOpened(page), want, 'the stale copy (N = 4) was not built');
    assert.equal(await page.evaluate(() => window.bcs.state().scene.N), 3);
  }));
});

test('a wrong copy in the build is built first, then replaced by the lesson\'s own scene', async () => {
  await withSite((dir) => {
    const file = path.join(dir, 'lessons/step_scenes.json');
    const built = JSON.parse(fs.readFileSync(file, 'utf8'));
    const scenes = built.files['prologue.en.md'].scenes;
    scenes[0] = scenes[0].replace('"N":4', '"N":2');
    fs.writeFileSync(file, JSON.stringify(built));
  }, (site) => onLessonPage(site, '', async (page) => {
    assert.match(await firstSceneOpened(page), /"N":2/, 'the copy was used');
    assert.equal(await page.evaluate(() => window.bcs.state().scene.N), 4, 'the step shows its own scene');
  }));
});
