// Issue 12, bad input through the page: every file of tests/bad_inputs dropped on the view
// (the page's own drop handler), chosen in the explorer's file input, and put in a scene link
// (a scene whose mesh is that file, as the page opens ?scene=; two of them also as the link
// a page is opened with), malformed scene links, bad lesson files through the lesson list's
// file input, and bad host messages (deep nesting, huge strings, wrong types, unknown
// commands, another origin) posted to an embedded lesson page. Each refused case must show
// one line in the message area and in its live region (#message-live), leave the scene,
// camera, LIC and lesson progress as they were, and raise no page error or unhandled
// rejection; after all the cases the wasm module's memory is within 20 % of before.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { launch, waitForReady, root } from './harness.mjs';
import { startServer } from '../../scripts/static_server.mjs';

const BAD = path.join(root, 'tests/bad_inputs');
// The expected phrase of every corpus file: the one table, in tests/core/bad_input_test.cpp.
const TABLE = fs.readFileSync(path.join(root, 'tests/core/bad_input_test.cpp'), 'utf8');
const corpus = [...TABLE.matchAll(/^\s*\{"([^"]+)", "((?:[^"\\]|\\.)*)"\},$/gm)].map(([, file, phrase]) => ({ file, phrase: JSON.parse(`"${phrase}"`) }));
// The page opens meshes; a .rosy field file dropped on it is a file of a kind it does not read.
const phraseOnPage = ({ file, phrase }) => (file.endsWith('.rosy') ? "unknown mesh format '.rosy'" : phrase);

let env, hostServer, context, page;
let memoryBefore;
let shown;  // the lesson step's scene (JSON), the one the links below replace the mesh of
const counts = { drop: 0, link: 0, lesson: 0, host: 0, ignored: 0 };

// Every unhandled rejection and page error of every page of the context.
const RECORD = () => {
  window.__problems = [];
  window.addEventListener('unhandledrejection', (e) => window.__problems.push(`unhandled rejection: ${e.reason?.message ?? e.reason}`));
  window.addEventListener('error', (e) => window.__problems.push(`error: ${e.message}`));
};

// What a refused input must leave as it was.
const snapshot = (p) => p.evaluate(() => {
  const b = window.bcs, st = b.state();
  const { yaw, pitch, distance, target } = st.camera;
  const ls = b.lessonState?.();
  return {
    scene: b.sceneJson(false),
    camera: { yaw, pitch, distance, target },
    lic: st.lic.on,
    lesson: ls && { lesson: ls.lesson, step: ls.step, tasks: ls.tasks, completedSteps: ls.completedSteps, completed: ls.completed },
  };
});

const escape = (text) => text.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
const base64 = (bytes) => Buffer.from(bytes).toString('base64');
const base64url = (text) => Buffer.from(text, 'utf8').toString('base64url');

// Waits (a frame at a time, the app drawing them) until the page shows a message and no edit
// is running; returns {text, live}. The message area is emptied before each case.
async function refusal(p, what) {
  const r = await p.evaluate(async () => {
    const box = document.getElementById('message');
    for (let i = 0; i < 600; ++i) {
      if (!box.hidden && !window.bcs.sceneState().job) {
        await window.bcs.waitFrames(1);
        return { text: document.getElementById('message-text').textContent, live: document.getElementById('message-live').textContent };
      }
      await window.bcs.waitFrames(1);
    }
    return null;
  });
  assert.ok(r, `${what}: no message after 600 frames`);
  return r;
}

const dismiss = (p) => p.evaluate(() => document.getElementById('message-close').click());

// `expect`: what the message must say, a RegExp or a list of RegExps and texts it contains.
async function expectRefused(p, what, run, expect) {
  const before = await snapshot(p);
  await dismiss(p);
  await run();
  const { text, live } = await refusal(p, what);
  for (const e of [expect].flat()) {
    if (e instanceof RegExp) assert.match(text, e, `${what}: ${text}`);
    else assert.ok(text.includes(e), `${what}: "${text}" does not say "${e}"`);
  }
  assert.equal(live, text, `${what}: the live region says what the message area says`);
  assert.doesNotMatch(text, /[\r\n]/, `${what}: one line`);
  assert.ok(text.length <= 400, `${what}: ${text.length} characters`);
  assert.deepEqual(await snapshot(p), before, `${what}: the scene, camera, LIC and lesson progress are kept`);
  assert.deepEqual(await p.evaluate(() => window.__problems), [], `${what}: no page error or unhandled rejection`);
}

// Drops a file on the view as the browser does (a drop event with a DataTransfer holding it).
const drop = (p, name, bytes) => p.evaluate(([n, b64]) => {
  const data = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
  const dt = new DataTransfer();
  dt.items.add(new File([data], n));
  document.querySelector('.viewport').dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
}, [name, base64(bytes)]);

const memory = (p) => p.evaluate(() => window.bcs.state().memory);

before(async () => {
  env = await launch();
  hostServer = await startServer(path.join(root, 'public'), 0);
  context = await env.browser.newContext({ viewport: { width: 1100, height: 760 } });
  await context.addInitScript(RECORD);
  page = await context.newPage();
  page.on('pageerror', (e) => console.error(`page error: ${e.message}`));
  await page.goto(`${env.baseUrl}#lesson=layers&step=1`);
  await waitForReady(page);
  await page.evaluate(() => window.bcs.lessonsReady);
  // Some progress to keep: the first task answered.
  const r = await page.evaluate(() => window.bcs.answerTask('sheets', '3'));
  assert.equal(r.correct, true);
  // One refused file first, so that what the first refusal allocates for good is in the baseline.
  await expectRefused(page, 'warm-up', () => drop(page, 'warm_up.obj', Buffer.from('v 0 0 0\n')), /warm_up\.obj/);
  memoryBefore = await memory(page);
  shown = JSON.parse(await page.evaluate(() => window.bcs.sceneJson(false)));
});

after(async () => {
  await context?.close();
  await new Promise((r) => hostServer?.close(r));
  await env?.close();
});

test('the corpus table is read: every file of tests/bad_inputs has its phrase', () => {
  const files = fs.readdirSync(BAD).filter((f) => f !== 'README.md').sort();
  assert.deepEqual(corpus.map((c) => c.file).sort(), files);
});

test('every bad file dropped on the view is refused in one line naming it, and nothing changes', async () => {
  for (const c of corpus) {
    const bytes = fs.readFileSync(path.join(BAD, c.file));
    await expectRefused(page, `drop ${c.file}`, () => drop(page, c.file, bytes), [new RegExp(`^${escape(c.file)}`), phraseOnPage(c)]);
    ++counts.drop;
  }
});

test('every bad file as the mesh of a scene link, and malformed links, are refused and the scene kept', async () => {
  const link = (value) => () => page.evaluate((v) => window.bcs.openSceneLink(v), value);
  for (const c of corpus) {
    const data = fs.readFileSync(path.join(BAD, c.file));
    const scene = { ...shown, mesh: { kind: 'file', name: c.file, data_base64: base64(data) } };
    await expectRefused(page, `link ${c.file}`, link(base64url(JSON.stringify(scene))),
      [new RegExp(`^the scene in this link is broken \\(${escape(c.file)}`), phraseOnPage(c)]);
    ++counts.link;
  }
  const deep = (n) => '['.repeat(n) + ']'.repeat(n);
  const malformed = [
    ['not base64url', 'not-a-scene!', /it is not base64url text/],
    ['not UTF-8', Buffer.from([0xff, 0xfe, 0x80]).toString('base64url'), /broken/],
    ['not JSON', base64url('{"schema": 1, "mesh": '), /broken/],
    ['deeply nested JSON', base64url(`{"schema": 1, "N": ${deep(100000)}}`), /broken/],
    ['a huge string', base64url(JSON.stringify({ ...shown, mesh: { kind: 'primitive', name: 'x'.repeat(2_000_000), faces: 1200 } })), /broken/],
    ['wrong types', base64url(JSON.stringify({ ...shown, N: 'three' })), /broken.*N/],
    ['a huge face count', base64url(JSON.stringify({ ...shown, mesh: { kind: 'primitive', name: 'torus', faces: 2 ** 31 } })), /broken/],
    ['a sample outside the samples', base64url(JSON.stringify({ ...shown, mesh: { kind: 'sample', name: '../index.html' } })), /broken/],
    ['an empty value', '', /broken/],
  ];
  for (const [what, value, match] of malformed) {
    await expectRefused(page, `link: ${what}`, link(value), match);
    ++counts.link;
  }
});

test('bad lesson files through the lesson list are refused with file and line; progress is kept', async () => {
  const head = (extra = '', id = 'bad-one') => `---\nid: ${id}\ntitle: Bad\nsummary: s\nminutes: 5\nprerequisites: []\nlanguage: en\n${extra}---\n\n## Step\n\nText.\n`;
  const nested = (n) => '['.repeat(n) + ']'.repeat(n);
  const files = [
    ['empty.md', '', /empty\.md:1: the file is empty/],
    ['no-header.md', '## Just a heading\n\nText.\n', /no-header\.md:1: a lesson starts with a header/],
    ['header-unclosed.md', '---\nid: x\ntitle: X\n', /header-unclosed\.md:\d+: /],
    ['alias-bomb.md', head('a: &a [x, x, x, x, x, x, x, x, x]\nb: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a]\nc: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b]\nd: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c]\ne: [*d, *d, *d, *d, *d, *d, *d, *d, *d]\n'), /alias-bomb\.md:\d+: /],
    ['deep.md', head(`scene:\n  singularities: ${nested(20000)}\n`), /deep\.md:\d+: /],
    ['huge-id.md', head('', 'x'.repeat(1_000_000)), /huge-id\.md:\d+: id /],
    ['wrong-types.md', head('scene:\n  surface: torus\n  N: three\n'), /wrong-types\.md:\d+: .*N must be a whole number/],
    ['bad-answer.md', `${head()}\n\`\`\`predict\nid: p\nquestion: q?\nanswer: scene.N +* 2\nexplanation: e\n\`\`\`\n`, /bad-answer\.md:\d+: task 'p' answer/],
    ['binary.md', Buffer.from(Array.from({ length: 300 }, (_, i) => (i * 37) % 256)), /binary\.md:1: /],
    // Reads as a lesson, but the core refuses its scene (the indices do not add up to chi).
    ['refused-scene.md', head('scene:\n  surface: torus\n  N: 3\n  singularities: [[75, 1]]\n'), /Poincar|sum|index|chi/i],
  ];
  await page.locator('#lesson-list-toggle').click();
  for (const [name, text, match] of files) {
    const buffer = Buffer.isBuffer(text) ? text : Buffer.from(text, 'utf8');
    await expectRefused(page, `lesson ${name}`, async () => {
      if (!(await page.locator('#lesson-file').isVisible())) await page.locator('#lesson-list-toggle').click();
      await page.locator('#lesson-file').setInputFiles({ name, mimeType: 'text/markdown', buffer });
    }, match);
    ++counts.lesson;
  }
});

test('after the page cases the wasm memory is within 20 % of before', async () => {
  const after = await memory(page);
  const total = counts.drop + counts.link + counts.lesson;
  console.log(`bad_input_page: ${counts.drop} drops, ${counts.link} links, ${counts.lesson} lesson files; wasm heap ${memoryBefore.heapBytes} -> ${after.heapBytes} bytes, in use ${memoryBefore.usedBytes} -> ${after.usedBytes} bytes`);
  assert.ok(total >= 100, `${total} cases`);
  assert.ok(after.heapBytes <= 1.2 * memoryBefore.heapBytes, `heap ${memoryBefore.heapBytes} -> ${after.heapBytes}`);
  assert.ok(Math.abs(after.usedBytes - memoryBefore.usedBytes) <= 0.2 * memoryBefore.usedBytes, `in use ${memoryBefore.usedBytes} -> ${after.usedBytes}`);
});

test('bad host messages to an embedded lesson are refused on the page and to the host; another origin is ignored', async () => {
  const hostUrl = `http://127.0.0.1:${hostServer.address().port}/`;
  const host = await context.newPage();
  try {
    await host.goto(`${hostUrl}embed_example.html?app=${encodeURIComponent(`${env.baseUrl}index.html`)}`);
    await host.waitForFunction(() => window.hostEvents?.some((e) => e.type === 'bcs:ready'), null, { timeout: 120_000 });
    const frame = host.frames().find((f) => f.url().includes('embed=1'));
    await frame.evaluate(() => window.bcs.lessonSettled());
    const errors = () => host.evaluate(() => window.hostEvents.filter((e) => e.type === 'bcs:error'));
    // Big values are built in the host page (Playwright's own serialiser would overflow on
    // them): '@nested' is an array 1000 deep (postMessage itself refuses 5000), '@huge' a string of a million characters.
    const nested = '@nested', huge = '@huge';
    const send = (m) => host.evaluate((msg) => {
      const build = (v) => {
        if (v === '@nested') { let x = 1; for (let i = 0; i < 1000; ++i) x = [x]; return x; }
        if (typeof v === 'string') return v.replaceAll('@huge', 'x'.repeat(1_000_000));
        if (Array.isArray(v)) return v.map(build);
        if (v && typeof v === 'object') return Object.fromEntries(Object.entries(v).map(([k, x]) => [k, build(x)]));
        return v;
      };
      window.sendToLesson(build(msg));
    }, m);
    const cases = [
      ['deeply nested scene', { type: 'bcs:set-scene', scene: { singularities: nested } }, /singularities/],
      ['deeply nested camera', { type: 'bcs:set-scene', scene: { camera: { target: nested } } }, /camera/],
      ['huge lesson id', { type: 'bcs:goto', lesson: huge }, /no lesson/],
      ['huge scene string', { type: 'bcs:set-scene', scene: { surface: huge } }, /surface/],
      ['huge command name', { type: `bcs:${huge}` }, /unknown command/],
      ['lesson not a string', { type: 'bcs:goto', lesson: 5 }, /lesson/],
      ['step not a number', { type: 'bcs:goto', lesson: 'layers', step: 'two' }, /whole number/],
      ['step out of range', { type: 'bcs:goto', lesson: 'layers', step: 1e9 }, /steps/],
      ['scene not a map', { type: 'bcs:set-scene', scene: 'torus' }, /scene/],
      ['N a string', { type: 'bcs:set-scene', scene: { N: 'three' } }, /N/],
      ['unknown scene key', { type: 'bcs:set-scene', scene: { wormholes: 3 } }, /wormholes/],
      ['a fiber off the surface', { type: 'bcs:set-scene', scene: { fiber: { vertex: 999999 } } }, /999999|vertex/],
      ['scene the core refuses', { type: 'bcs:set-scene', scene: { surface: 'torus', N: 3, singularities: [[75, 1]] } }, /Poincar|sum|index|chi/i],
      ['unknown command', { type: 'bcs:launch-rockets' }, /unknown command/],
    ];
    for (const [what, message, match] of cases) {
      const seen = (await errors()).length;
      await expectRefused(frame, `host: ${what}`, () => send(message), match);
      const answered = (await errors()).slice(seen);
      assert.equal(answered.length, 1, `${what}: one bcs:error to the host`);
      assert.equal(answered[0].command.length, message.type.replace(huge, 'x'.repeat(1_000_000)).length, `${what}: the error names the command`);
      ++counts.host;
    }
    // Not ours, so ignored without a word: a message from a frame of another origin, and
    // messages that are no command at all.
    const before = await snapshot(frame);
    await dismiss(frame);
    await host.evaluate((url) => new Promise((resolve) => {
      const f = Object.assign(document.createElement('iframe'), { src: url, title: 'another origin' });
      f.addEventListener('load', resolve);
      document.body.append(f);
    }), `http://localhost:${new URL(env.baseUrl).port}/vendor/LICENCES.md`);
    const other = host.frames().find((f) => f.url().includes('LICENCES.md'));
    await other.evaluate(() => {
      const lesson = parent.frames[0];
      lesson.postMessage({ type: 'bcs:goto', lesson: 'prologue', step: 0 }, '*');
      lesson.postMessage({ type: 'bcs:launch-rockets' }, '*');
    });
    for (const m of [null, 'bcs:goto', 42, { type: 7 }, { type: 'other:goto', lesson: 'prologue' }, []]) await send(m);
    await frame.evaluate(() => window.bcs.waitFrames(10));
    assert.deepEqual(await snapshot(frame), before, 'ignored messages change nothing');
    assert.equal(await frame.evaluate(() => document.getElementById('message').hidden), true, 'nothing is shown for them');
    assert.equal((await errors()).length, counts.host, 'and nothing is answered');
    assert.deepEqual(await frame.evaluate(() => window.__problems), []);
    counts.ignored = 8;
  } finally {
    await host.close();
  }
});

test('a page opened with a broken ?scene= link says so in one line and shows the default scene; the explorer\'s file input refuses every bad file', async () => {
  const tab = await context.newPage();
  try {
    const bad = JSON.stringify({ ...shown, mesh: { kind: 'file', name: 'obj_index_zero.obj', data_base64: base64(fs.readFileSync(path.join(BAD, 'obj_index_zero.obj'))) } });
    for (const [value, match] of [['not-a-scene!', /not base64url/], [base64url(bad), /obj_index_zero\.obj:4: face index 0: OBJ indices start at 1/]]) {
      await tab.goto(`${env.baseUrl}?scene=${value}`);
      await waitForReady(tab);
      await tab.evaluate(() => window.bcs.sceneReady);
      const text = await tab.locator('#message-text').textContent();
      assert.match(text, /^the scene in this link is broken/);
      assert.match(text, match);
      assert.equal(await tab.locator('#message-live').textContent(), text);
      const s = await tab.evaluate(() => window.bcs.sceneState());
      assert.equal(s.mesh.name, 'torus', 'the default scene is shown');
      assert.equal(s.cover.checks.riemannHurwitz, true);
      assert.deepEqual(await tab.evaluate(() => window.__problems), []);
    }
    // The explorer's own file input ("Open a mesh"), with every file of the corpus.
    for (const c of corpus) {
      const buffer = fs.readFileSync(path.join(BAD, c.file));
      await expectRefused(tab, `file input ${c.file}`, () => tab.locator('#mesh-file').setInputFiles({ name: c.file, mimeType: 'application/octet-stream', buffer }),
        [new RegExp(`^${escape(c.file)}`), phraseOnPage(c)]);
    }
  } finally {
    await tab.close();
  }
});
