// The lesson format in Node (no browser): a malformed file is refused with its file, the
// line and what is wrong; expressions read only whitelisted state paths and an answer is never
// a bare literal; step scenes inherit and refuse unknown and not-yet keys; renamed state keys
// are followed through STATE_ALIASES.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { buildWeb } from '../../scripts/build_web.mjs';

let parseLesson, compileExpression, STATE_ALIASES, parseNumber;

before(async () => {
  await buildWeb({ quiet: true });
  ({ parseLesson } = await import('../../public/js/lessons/lesson_format.js'));
  ({ compileExpression, STATE_ALIASES } = await import('../../public/js/lessons/expressions.js'));
  ({ parseNumber } = await import('../../public/js/lessons/lesson_runner.js'));
});

const HEADER = '---\nid: t\ntitle: T\nsummary: S\nminutes: 3\nprerequisites: []\nlanguage: en\n---\n';
const fence = (kind, body) => `\`\`\`${kind}\n${body}\n\`\`\`\n`;
const lesson = (...steps) => HEADER + steps.join('\n---\n\n');
const error = (text) => {
  try {
    parseLesson(text, 'lessons/t.en.md');
  } catch (e) {
    return e.message;
  }
  return null;
};

test('a good lesson: steps, titles, scenes folded from step to step, tasks', () => {
  const l = parseLesson(lesson(
    `## One\n\nText $x^2$.\n\n${fence('scene', 'surface: icosphere\nN: 2\nsingularities: [[1, 1], [2, 1], [3, 1], [4, 1]]')}${fence('predict', 'id: g\nquestion: Genus?\nanswer: scene.cover.genus')}`,
    `## Two\n\n${fence('scene', 'N: 2\nlayers: stacked\noverlays: {directions: true}')}${fence('do', 'id: e\nprompt: Explode.\ndone: scene.explode >= 1\ncontrols: [explode]\nsolution:\n  - setRealization: {explode: 1}')}`,
  ), 'lessons/t.en.md');
  assert.deepEqual(l.steps.map((s) => s.title), ['One', 'Two']);
  assert.match(l.steps[0].html, /class="katex"/);
  assert.equal(l.steps[1].scene.surface, 'icosphere', 'inherited');
  assert.deepEqual(l.steps[1].scene.singularities, [[1, 1], [2, 1], [3, 1], [4, 1]]);
  assert.deepEqual(l.steps[1].scene.overlays, { cutGraph: false, essential: true, loops: true, glyphs: true, directions: true });
  assert.deepEqual(l.tasks.map((t) => [t.id, t.kind, t.step]), [['g', 'predict', 0], ['e', 'do', 1]]);
  assert.deepEqual(l.tasks[1].solution, [{ method: 'setRealization', args: [{ explode: 1 }] }]);
});

for (const [what, text, expected] of [
  ['no header', '## Hi\n', /^lessons\/t\.en\.md:1: a lesson starts with a header/],
  ['a header key missing', HEADER.replace('minutes: 3\n', '') + '## A\n', /:1: the header has no 'minutes'/],
  ['an unknown header key', HEADER.replace('language: en\n', 'language: en\nauthor: me\n') + '## A\n', /:8: unknown header key 'author'/],
  ['a bare literal answer', lesson(`## A\n\n${fence('predict', 'id: g\nquestion: Q?\nanswer: 3')}`), /:14: task 'g' answer '3' is a bare literal/],
  ['a bare literal done', lesson(`## A\n\n${fence('do', 'id: d\nprompt: P\ndone: true\nsolution: [setN: 3]')}`), /task 'd' done 'true' is a bare literal/],
  ['a path not whitelisted', lesson(`## A\n\n${fence('predict', 'id: g\nquestion: Q?\nanswer: scene.secret')}`), /'scene\.secret' is not a state path a lesson may read/],
  ['an unknown scene key', lesson(`## A\n\n${fence('scene', 'surface: torus\nwormholes: 3')}`), /:13: scene: unknown scene key 'wormholes'/],
  ['a realization mode that does not exist', lesson(`## A\n\n${fence('scene', 'realization: wormholes')}`), /scene realization mode must be one of colocated, stacked, laplacian, tubes/],
  ['an animation key of the other kind', lesson(`## A\n\n${fence('scene', 'animation: {kind: ramification, loop: 2}')}`), /scene animation \(ramification\) has no 'loop'/],
  ['a wrong scene value', lesson(`## A\n\n${fence('scene', 'N: 0')}`), /scene N must be a whole number from 1 to 100/],
  ['a YAML mistake', lesson(`## A\n\n${fence('predict', 'id: g\nquestion: Q?\nanswer: scene.N\nexplanation: Two: one per sheet.')}`), /:15: predict block: .*needs quotes/],
  ['a separator under text', lesson('## A\n\nSome text\n---\n\n## B\n'), /:12: this '---' is right under a line of text/],
  ['a misspelt block', lesson(`## A\n\n${fence('predcit', 'id: g')}`), /:11: unknown block 'predcit': did you mean predict\?/],
  ['a solution call not allowed', lesson(`## A\n\n${fence('do', 'id: d\nprompt: P\ndone: scene.N == 3\nsolution: [deleteEverything: 1]')}`), /'deleteEverything' is not a bridge call a solution may make/],
  ['a task id twice', lesson(`## A\n\n${fence('predict', 'id: g\nquestion: Q?\nanswer: scene.N')}${fence('predict', 'id: g\nquestion: R?\nanswer: scene.N')}`), /task id 'g' is used twice/],
  ['an unknown control', lesson(`## A\n\n${fence('do', 'id: d\nprompt: P\ndone: scene.N == 3\ncontrols: [teleport]\nsolution: [setN: 3]')}`), /unknown control 'teleport'/],
]) {
  test(`a malformed lesson is refused with file, line and reason: ${what}`, () => {
    const message = error(text);
    assert.ok(message, 'refused');
    assert.match(message, /^lessons\/t\.en\.md(:\d+)?: /);
    assert.match(message, expected);
  });
}

test('expressions: whitelisted paths, functions over results, nulls, no way out of the state', () => {
  const st = { scene: { N: 4, cover: { genus: 5 }, fiber: null, ramification: [{ k: 1, e: 4, preimages: 1, lifted: [-2] }, { k: -1, e: 4, preimages: 1, lifted: [-4] }] } };
  const ev = (src) => compileExpression(src).evaluate(st);
  assert.equal(ev('scene.cover.genus + 1'), 6);
  assert.equal(ev('where(scene.ramification, "k", -1)[0].lifted[0]'), -4);
  assert.equal(ev('sum(filter(scene.ramification, "e", ">", 1), "preimages")'), 2);
  assert.equal(ev('scene.fiber.count == 4'), false, 'a missing value is null, not an error');
  assert.equal(ev('scene.N > 2 ? "many" : "few"'), 'many');
  for (const bad of ['window.alert(1)', 'scene.N.constructor', 'where(scene.ramification, "k", 1)[0].__proto__', 'x = 3', 'this.scene', 'scene["N"]'])
    assert.throws(() => compileExpression(bad), undefined, bad);
});

test('a renamed state key is followed through STATE_ALIASES', () => {
  STATE_ALIASES['scene.base'] = 'scene.coverBase';
  try {
    assert.equal(compileExpression('scene.base.chi').evaluate({ scene: { coverBase: { chi: -2 } } }), -2);
  } finally {
    delete STATE_ALIASES['scene.base'];
  }
});

test('typed answers: integers, fractions, decimals, a Unicode minus', () => {
  assert.deepEqual(['3', '-1/2', '0.5', '\u22122', ' 4 ', 'two', '1/0', ''].map(parseNumber), [3, -0.5, 0.5, -2, 4, null, null, null]);
});
