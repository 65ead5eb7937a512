// Seeded random mutations (a fixed seed: every run tries the same cases) of every shipped
// lesson file and of sample host messages, run in workers by mutation_cases.mjs. A mutated
// lesson parses or is refused with one LessonError line naming the file and the line; a
// mutated message is ignored (not from the host, not a bcs: command), acted on, or refused
// with one bcs:error line naming the command; nothing else is thrown or rejected, and nothing
// hangs (a case that gets no answer for 60 s fails, named). A failing case's input is saved in
// tests/artifacts/. LESSON_MUTATIONS (per file) and MESSAGE_MUTATIONS change the counts.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { Worker } from 'node:worker_threads';
import { buildWeb } from '../../scripts/build_web.mjs';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const LESSON_MUTATIONS = Number(process.env.LESSON_MUTATIONS ?? 1000);
const MESSAGE_MUTATIONS = Number(process.env.MESSAGE_MUTATIONS ?? 5000);
const HANG_MS = 60000;

const lessonFiles = fs.readdirSync(path.join(root, 'lessons')).filter((f) => f.endsWith('.md') && f !== 'README.md').sort()
  .map((f) => ({ file: `lessons/${f}`, text: fs.readFileSync(path.join(root, 'lessons', f), 'utf8') }));

before(() => buildWeb({ quiet: true }));

function saveInput(name, input) {
  const dir = path.join(root, 'tests/artifacts');
  fs.mkdirSync(dir, { recursive: true });
  const file = path.join(dir, name);
  fs.writeFileSync(file, input);
  return path.relative(root, file);
}

// Runs one worker; resolves with its counts, rejects naming the failing or hanging case.
function runCases(workerData) {
  return new Promise((resolve, reject) => {
    const worker = new Worker(new URL('./mutation_cases.mjs', import.meta.url), { workerData });
    let last = null, timer = null, settled = false;
    const finish = (fn, value) => { if (settled) return; settled = true; clearTimeout(timer); worker.terminate(); fn(value); };
    const watch = () => {
      clearTimeout(timer);
      timer = setTimeout(() => {
        const saved = saveInput(`${workerData.kind}_mutation_hang.txt`, last?.input ?? '');
        finish(reject, new Error(`${last?.file ?? 'message'} case ${last?.index}: no answer for ${HANG_MS / 1000} s (input in ${saved})`));
      }, HANG_MS);
    };
    worker.on('message', (m) => {
      if (m.index !== undefined) { last = m; watch(); return; }
      if (m.failure) finish(reject, new Error(`${m.failure} (input in ${saveInput(`${workerData.kind}_mutation_failure.txt`, m.input)})`));
      else if (m.done) finish(resolve, m.counts);
    });
    worker.on('error', (e) => finish(reject, e));
    worker.on('exit', (code) => finish(reject, new Error(`the mutation worker stopped (exit code ${code}) after ${last?.file ?? ''} case ${last?.index}`)));
    watch();
  });
}

test(`${LESSON_MUTATIONS} mutations of each shipped lesson file parse or give one line naming the file and line`, async (t) => {
  assert.ok(lessonFiles.length >= 9, 'the shipped lessons are found');
  const halves = [lessonFiles.filter((_, i) => i % 2 === 0), lessonFiles.filter((_, i) => i % 2 === 1)];
  const counts = await Promise.all(halves.map((files, i) => runCases({ kind: 'lessons', seed: 1201 + i, count: LESSON_MUTATIONS, files })));
  const parsed = counts.reduce((s, c) => s + c.parsed, 0), refused = counts.reduce((s, c) => s + c.refused, 0);
  t.diagnostic(`${lessonFiles.length} files: ${parsed} mutations parsed, ${refused} refused`);
  assert.equal(parsed + refused, LESSON_MUTATIONS * lessonFiles.length);
  // Both outcomes occur: the mutations reach past the header, and they do break files.
  assert.ok(parsed > 0.05 * (parsed + refused) && refused > 0.2 * (parsed + refused), `parsed ${parsed}, refused ${refused}`);
});

test(`${MESSAGE_MUTATIONS} mutated host messages are ignored, acted on or refused with one bcs:error line`, async (t) => {
  const counts = await runCases({ kind: 'messages', seed: 1212, count: MESSAGE_MUTATIONS, files: lessonFiles });
  const total = counts.acted + counts.refused + counts.ignored;
  t.diagnostic(`${counts.acted} acted on, ${counts.refused} refused, ${counts.ignored} ignored`);
  assert.ok(total > 0.9 * MESSAGE_MUTATIONS, `only ${total} messages could be sent`);
  for (const outcome of ['acted', 'refused', 'ignored']) assert.ok(counts[outcome] > 0.05 * total, `${outcome}: ${counts[outcome]} of ${total}`);
});

// Cases the mutations found, kept whatever the generator does later.
test('found by mutation: a quoted value with a line break, an alias before its anchor', async () => {
  const { parseLesson } = await import('../../public/js/lessons/lesson_format.js');
  const header = '---\nid: t\ntitle: T\nsummary: S\nminutes: 3\nlanguage: en\n---\n\n## A\n\n';
  const message = (text) => { try { parseLesson(text, 'lessons/t.en.md'); } catch (e) { return e.message; } return null; };
  assert.equal(message(`${header}\`\`\`facts\n["one\\ntwo"]\n\`\`\`\n`).split(':').slice(0, 3).join(':'), 'lessons/t.en.md:12: unknown fact \'one two\'');
  assert.match(message(`${header}\`\`\`scene\nN: *a\n\`\`\`\n`), /^lessons\/t\.en\.md:12: scene block: Unresolved alias/);
});
