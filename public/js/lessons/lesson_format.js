// Reads a lesson file (lessons/README.md is the teachers' description of the format):
// Markdown with a YAML front-matter header, steps separated by `---` lines, and per step
// fenced blocks `scene`, `predict`, `do`, `facts`, `claims` and `precise`. markdown-it reads
// the Markdown (markdown-it-front-matter the header, @vscode/markdown-it-katex the math),
// the yaml package reads every header and block, jsep (expressions.js) every expression.
// parseLesson() returns plain data; a mistake throws a LessonError naming the file, the line
// and what is wrong. Its HTML (step text, tasks' texts) is rendered when first read, and is
// not sanitised: the page passes it through DOMPurify before showing it (dom.js).
import { MarkdownIt, markdownItFrontMatter, markdownItKatex, parseDocument, LineCounter } from '../../vendor/lesson_libs.js';
import { compileExpression, ExpressionError } from './expressions.js';
import { checkStepScene, resolveScene, SceneError, DEFAULT_SCENE, oneLine, quoted } from './step_scene.js';
import { FACTS } from './lesson_facts.js';

export class LessonError extends Error {
  constructor(file, line, message) {
    super(`${file}${line ? `:${line}` : ''}: ${oneLine(message)}`);
    this.file = file;
    this.line = line;
    this.reason = oneLine(message);
  }
}

const HEADER_KEYS = { id: 'string', title: 'string', summary: 'string', minutes: 'number', prerequisites: 'list', language: 'string', scene: 'map' };
const BLOCKS = ['scene', 'predict', 'do', 'facts', 'claims', 'precise'];
const PREDICT_KEYS = ['id', 'question', 'answer', 'choices', 'tolerance', 'hints', 'explanation', 'reveal'];
const DO_KEYS = ['id', 'prompt', 'done', 'controls', 'hints', 'explanation', 'solution'];
export const CONTROLS = ['N', 'addPair', 'removePair', 'moveSingularity', 'explode', 'layers', 'arrangement', 'step',
  'lic', 'fiber', 'cutEdit', 'holonomy', 'overlays', 'inflate', 'loop'];
// Bridge calls a solution may make (each entry `- method: args`; a list is the arguments).
export const SOLUTION_METHODS = ['setN', 'smoothest', 'prescribed', 'addPair', 'moveSingularity', 'removePair',
  'mergeSingularities', 'splitSingularity', 'setHolonomy', 'setSeedFace', 'undo', 'redo', 'setArrangement',
  'setRealization', 'setLayerTransform', 'resetLayerTransforms', 'setConstructionStep', 'setTool', 'editCutGraph',
  'clearCutEdits', 'setSceneOverlay', 'setLic', 'setCamera', 'resetCamera', 'fiberAt', 'clearFiber', 'setAnimation', 'setAnimationT', 'traceLoop'];

const ID = /^[a-z0-9][a-z0-9-]{0,63}$/;  // at most 64 characters: ids go into links and messages

function markdown() {
  const md = new MarkdownIt({ html: false, linkify: false, typographer: false });
  md.use(markdownItFrontMatter, () => {});
  md.use(markdownItKatex.default ?? markdownItKatex, { throwOnError: false });
  return md;
}
let md = null;
const mdi = () => (md ??= markdown());

export function renderMarkdown(text) {
  return mdi().render(String(text ?? ''));
}

// Sets obj[key] to a value made on first read, then kept: a lesson's Markdown and math are
// rendered when a step is first shown, not when the file is read (reading the whole prologue
// with its math rendered took about a third more; only the first step is needed at once).
export function lazyProperty(obj, key, make) {
  let made = false, value;
  Object.defineProperty(obj, key, {
    enumerable: true, configurable: true,
    get() {
      if (!made) { value = make(); made = true; }
      return value;
    },
  });
  return obj;
}
const lazyHtml = (obj, key, text) => lazyProperty(obj, key, () => renderMarkdown(text));

// One YAML text (a header or a block) starting at file line `firstLine`.
function readYaml(file, text, firstLine, what) {
  const lineCounter = new LineCounter();
  const doc = parseDocument(text, { lineCounter, uniqueKeys: true });
  if (doc.errors.length) {
    const e = doc.errors[0];
    const line = firstLine + (e.linePos?.[0]?.line ?? 1) - 1;
    const tip = /Nested mappings|Implicit keys/.test(e.message) ? ' (a value with ": " or " #" in it needs quotes)' : '';
    throw new LessonError(file, line, `${what}: ${e.message.split('\n')[0].replace(/ at line \d+, column \d+:?$/, '')}${tip}`);
  }
  const lineOf = (path) => {
    const node = path.length ? doc.getIn(path, true) : doc.contents;
    const at = node?.range?.[0];
    return at === undefined ? firstLine : firstLine + lineCounter.linePos(at).line - 1;
  };
  let value;
  try {
    value = doc.toJS();
  } catch (e) {
    // Some mistakes (an alias before its anchor, too many aliases) show only when the values are built.
    throw new LessonError(file, firstLine, `${what}: ${e.message}`);
  }
  return { value, lineOf };
}

function expression(file, line, source, what, { needsState }) {
  let c;
  try {
    c = compileExpression(source);
  } catch (e) {
    if (e instanceof ExpressionError) throw new LessonError(file, line, `${what}: ${e.message}`);
    throw e;
  }
  if (needsState && c.paths.length === 0)
    throw new LessonError(file, line, `${what} '${c.source}' is a bare literal: write it as an expression over what the app computed (for example scene.cover.genus), so it is always right for the scene shown`);
  return c;
}

function checkHeader(file, header, lineOf) {
  for (const [key, type] of Object.entries(HEADER_KEYS)) {
    const v = header[key];
    if (v === undefined) {
      if (key === 'scene' || key === 'prerequisites') continue;
      throw new LessonError(file, 1, `the header has no '${key}'`);
    }
    const ok = type === 'list' ? Array.isArray(v) : type === 'map' ? v && typeof v === 'object' && !Array.isArray(v) : typeof v === type;
    if (!ok) throw new LessonError(file, lineOf([key]), `header '${key}' must be a ${type === 'list' ? 'list' : type === 'map' ? 'map of scene keys' : type}`);
  }
  for (const key of Object.keys(header))
    if (!HEADER_KEYS[key]) throw new LessonError(file, lineOf([key]), `unknown header key ${quoted(key)}: use ${Object.keys(HEADER_KEYS).join(', ')}`);
  if (!ID.test(header.id)) throw new LessonError(file, lineOf(['id']), `id ${quoted(header.id)} must be lower-case letters, digits and dashes (at most 64)`);
  if (!(header.minutes > 0)) throw new LessonError(file, lineOf(['minutes']), 'minutes must be a positive number');
  if (!/^[a-z]{2}(-[A-Z]{2})?$/.test(header.language)) throw new LessonError(file, lineOf(['language']), `language ${quoted(header.language)} must be a code such as en or pt-BR`);
  for (const p of header.prerequisites ?? [])
    if (typeof p !== 'string' || !ID.test(p)) throw new LessonError(file, lineOf(['prerequisites']), `prerequisite ${quoted(p)} is not a lesson id`);
}

// A scene block checked; an error names the line of the key that is wrong (lineOf and the
// block's path in its YAML), or `line`.
function scene(file, block, line, what, lineOf = null, path = []) {
  try {
    return checkStepScene(block);
  } catch (e) {
    if (e instanceof SceneError) throw new LessonError(file, e.key && lineOf ? lineOf([...path, e.key]) : line, `${what}: ${e.message}`);
    throw e;
  }
}

function checkHints(file, t, line) {
  const hints = t.hints ?? [];
  if (!Array.isArray(hints) || !hints.every((h) => typeof h === 'string')) throw new LessonError(file, line, `task '${t.id}': hints must be a list of texts`);
  return hints;
}

// A task's texts (question or prompt, hints, explanation) as HTML, rendered when first read.
function taskTexts(task, t, mainKey) {
  lazyHtml(task, mainKey, t[mainKey]);
  lazyHtml(task, 'explanation', t.explanation ?? '');
  const hints = t.hints ?? [];
  return lazyProperty(task, 'hints', () => hints.map(renderMarkdown));
}

function unknownKeys(file, obj, allowed, lineOf, what) {
  for (const k of Object.keys(obj)) if (!allowed.includes(k)) throw new LessonError(file, lineOf([k]), `${what} has no '${k}': use ${allowed.join(', ')}`);
}

function taskId(file, t, lineOf, ids, kind) {
  if (typeof t.id !== 'string' || !ID.test(t.id)) throw new LessonError(file, lineOf(['id']), `a ${kind} task needs an id of lower-case letters, digits and dashes (at most 64)`);
  if (ids.has(t.id)) throw new LessonError(file, lineOf(['id']), `task id '${t.id}' is used twice in this lesson`);
  ids.add(t.id);
}

function predictTask(file, t, lineOf, ids) {
  unknownKeys(file, t, PREDICT_KEYS, lineOf, 'a predict task');
  taskId(file, t, lineOf, ids, 'predict');
  if (typeof t.question !== 'string') throw new LessonError(file, lineOf([]), `task '${t.id}': a predict task needs a question`);
  if (t.answer === undefined) throw new LessonError(file, lineOf([]), `task '${t.id}': a predict task needs an answer (an expression over state)`);
  const answer = expression(file, lineOf(['answer']), t.answer, `task '${t.id}' answer`, { needsState: true });
  let choices = null;
  if (t.choices !== undefined) {
    if (!Array.isArray(t.choices) || t.choices.length < 2 || !t.choices.every((c) => typeof c === 'string' || typeof c === 'number'))
      throw new LessonError(file, lineOf(['choices']), `task '${t.id}': choices must be a list of at least two texts or numbers`);
    choices = t.choices.map(String);
  }
  if (t.tolerance !== undefined && !(typeof t.tolerance === 'number' && t.tolerance >= 0))
    throw new LessonError(file, lineOf(['tolerance']), `task '${t.id}': tolerance must be a number >= 0`);
  checkHints(file, t, lineOf(['hints']));
  return taskTexts({
    id: t.id, kind: 'predict', line: lineOf([]), answer, choices, tolerance: t.tolerance ?? 1e-6,
    reveal: t.reveal === undefined ? null : scene(file, t.reveal, lineOf(['reveal']), `task '${t.id}' reveal`, lineOf, ['reveal']),
  }, t, 'question');
}

function solutionOf(file, t, lineOf) {
  if (!Array.isArray(t.solution) || t.solution.length === 0)
    throw new LessonError(file, lineOf([]), `task '${t.id}': a do task needs a solution: a list of bridge calls (- method: arguments)`);
  return t.solution.map((entry, i) => {
    const line = lineOf(['solution', i]);
    const keys = entry && typeof entry === 'object' && !Array.isArray(entry) ? Object.keys(entry) : typeof entry === 'string' ? [entry] : [];
    if (keys.length !== 1) throw new LessonError(file, line, `task '${t.id}': each solution entry is one bridge call, such as - addPair: [12, 300]`);
    const method = keys[0];
    if (!SOLUTION_METHODS.includes(method)) throw new LessonError(file, line, `task '${t.id}': '${method}' is not a bridge call a solution may make: use ${SOLUTION_METHODS.join(', ')}`);
    const raw = typeof entry === 'string' ? [] : entry[method];
    return { method, args: raw === null || raw === undefined ? [] : Array.isArray(raw) ? raw : [raw] };
  });
}

function doTask(file, t, lineOf, ids) {
  unknownKeys(file, t, DO_KEYS, lineOf, 'a do task');
  taskId(file, t, lineOf, ids, 'do');
  if (typeof t.prompt !== 'string') throw new LessonError(file, lineOf([]), `task '${t.id}': a do task needs a prompt`);
  if (t.done === undefined) throw new LessonError(file, lineOf([]), `task '${t.id}': a do task needs done: an expression over state that is true once it is done`);
  const done = expression(file, lineOf(['done']), t.done, `task '${t.id}' done`, { needsState: true });
  const controls = t.controls ?? [];
  if (!Array.isArray(controls)) throw new LessonError(file, lineOf(['controls']), `task '${t.id}': controls must be a list`);
  for (const c of controls)
    if (!CONTROLS.includes(c)) throw new LessonError(file, lineOf(['controls']), `task '${t.id}': unknown control '${c}': use ${CONTROLS.join(', ')}`);
  checkHints(file, t, lineOf(['hints']));
  return taskTexts({ id: t.id, kind: 'do', line: lineOf([]), done, controls, solution: solutionOf(file, t, lineOf) }, t, 'prompt');
}

function factsOf(file, value, lineOf) {
  if (!Array.isArray(value)) throw new LessonError(file, lineOf([]), 'facts must be a list of fact names or {label, value, term}');
  return value.map((f, i) => {
    const line = lineOf([i]);
    if (typeof f === 'string') {
      if (!FACTS[f]) throw new LessonError(file, line, `unknown fact '${f}': use ${Object.keys(FACTS).join(', ')}, or {label, value}`);
      return { key: f, line };
    }
    if (!f || typeof f !== 'object' || typeof f.label !== 'string' || f.value === undefined)
      throw new LessonError(file, line, 'a fact of your own needs a label and a value (an expression over state)');
    for (const k of Object.keys(f)) if (!['label', 'value', 'term', 'after'].includes(k)) throw new LessonError(file, line, `a fact has no '${k}': use label, value, term, after`);
    return { label: f.label, value: expression(file, line, f.value, 'fact value', { needsState: true }), term: f.term ?? null, after: f.after ?? null, line };
  });
}

// Splits the Markdown tokens into steps at `---` lines (Markdown's thematic break).
function splitSteps(file, tokens) {
  const steps = [[]];
  for (const t of tokens) {
    if (t.type === 'front_matter') continue;
    if (t.type === 'heading_open' && t.markup === '-')
      throw new LessonError(file, t.map[1], "this '---' is right under a line of text, which makes that line a heading: leave a blank line before a step separator");
    if (t.type === 'hr' && t.level === 0 && /^-+$/.test(t.markup)) { steps.push([]); continue; }
    steps.at(-1).push(t);
  }
  return steps.filter((s, i) => i > 0 || s.length > 0).map((s) => s);
}

function closeKind(info) {
  const dist = (a, b) => {
    const d = Array.from({ length: a.length + 1 }, (_, i) => [i, ...Array(b.length).fill(0)]);
    for (let j = 1; j <= b.length; ++j) d[0][j] = j;
    for (let i = 1; i <= a.length; ++i)
      for (let j = 1; j <= b.length; ++j) d[i][j] = Math.min(d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] !== b[j - 1]));
    return d[a.length][b.length];
  };
  return BLOCKS.find((k) => dist(info, k) <= 2 && info !== k);
}

function parseStep(file, tokens, index, previousScene, ids) {
  const line = (tokens[0]?.map?.[0] ?? 0) + 1;
  const step = { index, line, title: null, scene: null, sceneBlock: {}, facts: [], claims: [], tasks: [] };
  let precise = null;
  const text = [];
  let sawScene = false;
  for (let i = 0; i < tokens.length; ++i) {
    const t = tokens[i];
    if (t.type === 'heading_open' && step.title === null) step.title = tokens[i + 1]?.content ?? null;
    if (t.type !== 'fence' || !BLOCKS.includes(t.info.trim())) {
      if (t.type === 'fence' && closeKind(t.info.trim()))
        throw new LessonError(file, t.map[0] + 1, `unknown block '${t.info.trim()}': did you mean ${closeKind(t.info.trim())}? (blocks: ${BLOCKS.join(', ')})`);
      text.push(t);
      continue;
    }
    const kind = t.info.trim();
    const first = t.map[0] + 2;  // the block's first line in the file
    if (kind === 'precise') {
      if (precise !== null) throw new LessonError(file, t.map[0] + 1, 'a step has at most one precise block');
      precise = t.content;
      continue;
    }
    const { value, lineOf } = readYaml(file, t.content, first, `${kind} block`);
    if (kind === 'scene') {
      if (sawScene) throw new LessonError(file, t.map[0] + 1, 'a step has at most one scene block');
      sawScene = true;
      step.sceneBlock = scene(file, value ?? {}, first, 'scene', lineOf);
    } else if (kind === 'predict' || kind === 'do') {
      if (!value || typeof value !== 'object' || Array.isArray(value)) throw new LessonError(file, first, `a ${kind} block is a map (id, ${kind === 'do' ? 'prompt, done, solution' : 'question, answer'}, ...)`);
      const task = kind === 'predict' ? predictTask(file, value, lineOf, ids) : doTask(file, value, lineOf, ids);
      task.step = index;
      step.tasks.push(task);
    } else if (kind === 'facts') {
      step.facts.push(...factsOf(file, value, lineOf));
    } else if (kind === 'claims') {
      if (!Array.isArray(value)) throw new LessonError(file, first, 'claims must be a list of expressions that hold on this step\'s scene');
      value.forEach((c, i) => step.claims.push({ line: lineOf([i]), check: expression(file, lineOf([i]), c, 'claim', { needsState: true }) }));
    }
  }
  step.scene = resolveScene(previousScene, step.sceneBlock);
  lazyProperty(step, 'html', () => mdi().renderer.render(text, mdi().options, {}));
  lazyProperty(step, 'precise', () => (precise === null ? null : renderMarkdown(precise)));
  step.title ??= `Step ${index + 1}`;
  return step;
}

function checkFactsAfter(file, steps) {
  for (const s of steps)
    for (const f of s.facts)
      if (f.after && !s.tasks.some((t) => t.id === f.after))
        throw new LessonError(file, f.line, `fact '${f.label ?? f.key}' is shown after task '${f.after}', which is not on this step`);
}

// Parses a lesson file's text. `file` names it in errors (for example lessons/layers.en.md).
export function parseLesson(text, file = 'lesson') {
  if (typeof text !== 'string' || !text.trim()) throw new LessonError(file, 1, 'the file is empty');
  const tokens = mdi().parse(text.replace(/\r\n?/g, '\n'), {});
  const fm = tokens.find((t) => t.type === 'front_matter');
  if (!fm || fm.map[0] !== 0) throw new LessonError(file, 1, 'a lesson starts with a header between two --- lines (id, title, summary, minutes, prerequisites, language)');
  const { value: header, lineOf } = readYaml(file, fm.meta, 2, 'header');
  if (!header || typeof header !== 'object') throw new LessonError(file, 2, 'the header must be key: value lines');
  checkHeader(file, header, lineOf);
  let current = resolveScene(DEFAULT_SCENE, header.scene ? scene(file, header.scene, lineOf(['scene']), 'header scene', lineOf, ['scene']) : {});
  const ids = new Set();
  const steps = splitSteps(file, tokens).map((toks, i) => {
    const s = parseStep(file, toks, i, current, ids);
    current = s.scene;
    return s;
  });
  if (steps.length === 0) throw new LessonError(file, fm.map[1] + 1, 'the lesson has no steps after its header');
  checkFactsAfter(file, steps);
  return {
    file, id: header.id, title: header.title, summary: header.summary, minutes: header.minutes,
    prerequisites: header.prerequisites ?? [], language: header.language,
    steps, tasks: steps.flatMap((s) => s.tasks),
  };
}
