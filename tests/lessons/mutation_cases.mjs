// The worker of lesson_mutation.test.mjs: runs seeded random mutations of lesson files
// (parseLesson, as the catalogue reads them) or of host messages (the embed API's message
// listener, with the real LessonRunner behind it and a recording stand-in for the app's bridge).
// Before each case it posts {index, input} so that the test can name a case that hangs;
// a case that breaks its rule posts {failure}; the end posts {done, counts}.
import { parentPort, workerData } from 'node:worker_threads';

const { kind, seed, count, files = [] } = workerData;
// KaTeX warns on the console about each odd character a mutation puts into math; not news.
const warn = console.warn;
console.warn = (...args) => { if (!/^(LaTeX-incompatible input|No character metrics)/.test(String(args[0]))) warn(...args); };

// mulberry32: a small seeded generator, the same sequence on every machine.
function random(seed0) {
  let a = seed0 >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
const rnd = random(seed);
const int = (n) => Math.floor(rnd() * n);
const pick = (list) => list[int(list.length)];

// ---- lesson files -------------------------------------------------------------------------

// Pieces that mean something to YAML, Markdown, KaTeX or the lesson format.
const TOKENS = ['---\n', '\n---\n\n', '```', '```scene\n', '```predict\n', '```do\n', '```facts\n', '```claims\n',
  '```precise\n', ':', ': ', '- ', '  ', '\n', '\t', '#', '"', "'", '{', '}', '[', ']', '&a ', '*a', '<<: *a\n',
  '!!str ', '!!binary ', '!!js/function ', '|', '>', '? ', '~', '$', '$$', '\\', '\\frac{', '\\href{x}{', '^{', '%',
  '`', '\0', '\r', '\u2028', '\ufeff', '\u{1F600}', '\ud800', 'null', 'true', '-1', '0', '1e999', '.nan', '.inf',
  '0x10', 'NaN', '__proto__', 'constructor', 'toString', 'scene.', 'scene.cover.genus', 'scene.N', '(', ')', '==',
  ' ? ', 'where(', 'id: x\n', 'N: 0\n', 'surface: sample:../x\n', 'step: 99\n', 'answer: ', 'solution:\n  - ',
  'controls: [', 'hints: ', 'reveal: ', 'faces: 20\n', '<script>', '](javascript:', '    '];
const EXTREMES = ['0', '-1', '1e999', '-0', '2147483648', '9007199254740993', '0.5', '100000', '1/0', '.inf'];

function mutateText(text) {
  let s = text;
  const ops = 1 + int(4);
  for (let k = 0; k < ops; ++k) {
    const at = int(s.length + 1);
    const lines = s.split('\n');
    const line = int(lines.length);
    switch (int(10)) {
      case 0: s = s.slice(0, at) + pick(TOKENS) + s.slice(at); break;
      case 1: s = s.slice(0, at) + s.slice(at + 1 + int(60)); break;
      case 2: lines.splice(line, 0, lines[int(lines.length)]); s = lines.join('\n'); break;
      case 3: { const j = int(lines.length); [lines[line], lines[j]] = [lines[j], lines[line]]; s = lines.join('\n'); break; }
      case 4: s = s.slice(0, at) + String.fromCharCode(int(0x3000)) + s.slice(at + 1); break;
      case 5: s = s.slice(0, at); break;
      case 6: s = s.replace(/\d+(\.\d+)?/g, (m) => (rnd() < 0.15 ? pick(EXTREMES) : m)); break;
      case 7: lines[line] = rnd() < 0.5 ? `  ${lines[line]}` : lines[line].replace(/^\s+/, ''); s = lines.join('\n'); break;
      case 8: lines.splice(line, 0, ...Array(20 + int(200)).fill(lines[int(lines.length)])); s = lines.join('\n'); break;
      default: { const from = int(s.length), len = int(80); s = s.slice(0, at) + s.slice(from, from + len) + s.slice(at); }
    }
  }
  return s;
}

async function lessonCases(post) {
  const { parseLesson, LessonError } = await import('../../public/js/lessons/lesson_format.js');
  const counts = { parsed: 0, refused: 0 };
  for (const { file, text } of files) {
    const oneLine = new RegExp(`^${file.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}:\\d+: [^\\n\\r]+$`);
    for (let i = 0; i < count; ++i) {
      const input = mutateText(text);
      post({ index: i, file, input });
      try {
        parseLesson(input, file);
        ++counts.parsed;
      } catch (e) {
        if (!(e instanceof LessonError)) return { failure: `${file}, mutation ${i}: threw ${e?.name}: ${e?.message}`, input };
        if (!oneLine.test(e.message)) return { failure: `${file}, mutation ${i}: the error is not one line naming the file and line: ${JSON.stringify(e.message)}`, input };
        ++counts.refused;
      }
    }
  }
  return { counts };
}

// ---- host messages ------------------------------------------------------------------------

const HOST = 'https://school.test';
const SAMPLES = [
  { type: 'bcs:goto', lesson: 'layers', step: 1 },
  { type: 'bcs:goto', lesson: 'prologue' },
  { type: 'bcs:set-scene', scene: { surface: 'torus', N: 3, singularities: [[0, 1], [10, -1]], overlays: { cutGraph: true } } },
  { type: 'bcs:set-scene', scene: { surface: 'genus2', faces: 2000, field: 'smoothest', layers: 'stacked', explode: 0.5,
    transforms: [{ translate: [0, 0, 1], rotate: [0, 90, 0], scale: 0.5 }], camera: { yaw: 10, pitch: -20, distance: 4, target: [0, 0, 0] } } },
  { type: 'bcs:set-scene', scene: { step: 'essential cut graph', surfaceMode: { mode: 'blending', opacity: 0.5 }, lic: { on: true, speed: 2 },
    tool: 'editCut', fiber: { vertex: 3 }, cutEdits: [['edge_by_two', 5, 2]], holonomy: [1, null], seed: 4, arrangement: 'overlaid' } },
  { type: 'bcs:set-scene', scene: { surface: 'sample:genus1_bob_small.ply', N: 4 } },
  { type: 'bcs:unknown', payload: 1 },
  // Found by this test: values quoted in a refusal must not break its line.
  { type: 'bcs:goto', lesson: 'no\nsuch lesson' },
  { type: 'bcs:set-scene', scene: { layers: { a: { b: 1 } }, surface: 'sample:\n' } },
  { type: 'not-ours', lesson: 'layers' },
];
const cyclic = () => { const o = { a: 1 }; o.self = o; return o; };
const nested = (depth) => { let v = 1; for (let i = 0; i < depth; ++i) v = [v]; return v; };
// Values a host could send (each survives structuredClone, as postMessage needs).
const VALUES = [null, undefined, NaN, Infinity, -Infinity, -0, 0, 1, -1, 1.5, 2 ** 31, 2 ** 53 + 2, 1e308, '', 'x',
  'torus', 'layers', 'bcs:goto', '__proto__', 'a'.repeat(100000), '\n', true, false, [], {}, [[]], [1, 2, 3], [[0, 1]],
  { yaw: 1 }, 10n, new Date(0), new Map([[1, 2]]), new Set([1]), /x/g, new ArrayBuffer(8), new Uint8Array(4),
  cyclic(), nested(5000), JSON.parse('{"__proto__": {"N": 5}}'), { constructor: 1, toString: 2 }];
const KEYS = ['type', 'lesson', 'step', 'scene', 'surface', 'N', 'faces', 'singularities', 'camera', 'overlays', 'lic',
  'transforms', 'fiber', 'explode', 'layers', 'step', 'tool', 'surfaceMode', '__proto__', 'constructor', 'realization'];

// A copy of one of VALUES (so that mutating a message never changes the pool).
const value = () => structuredClone(pick(VALUES));

// Replaces, deletes or adds one entry somewhere in the message (which is a fresh copy).
function mutateValue(v, depth = 0) {
  if (v === null || typeof v !== 'object' || depth > 6 || ArrayBuffer.isView(v) || v instanceof Date) return rnd() < 0.5 ? value() : v;
  const keys = Object.keys(v);
  const r = rnd();
  if (keys.length && r < 0.55) {
    const k = pick(keys);
    v[k] = rnd() < 0.6 ? mutateValue(v[k], depth + 1) : value();
  } else if (keys.length && r < 0.7) {
    delete v[pick(keys)];
  } else if (r < 0.9) {
    Object.defineProperty(v, Array.isArray(v) ? int(v.length + 2) : pick(KEYS), { value: value(), enumerable: true, writable: true, configurable: true });
  } else {
    return value();
  }
  return v;
}

function stepNames() {
  const names = ['seed face'];
  for (let i = 1; i <= 12; ++i) names.push(`region growing (${i}/12)`);
  names.push('cut graph', 'essential cut graph', 'cut open along the essential cut graph', 'replicate N layers');
  for (let i = 1; i <= 6; ++i) names.push(`stitch across the essential edges (${i}/6)`);
  return names;
}

// The app's bridge as far as the embed API and the runner use it; it records what it is asked.
function recordingBridge(calls) {
  const names = stepNames();
  let shown = '{"schema":1}';
  const record = (name, value) => (...args) => { calls.push(name); return typeof value === 'function' ? value(...args) : value; };
  return new Proxy({
    sceneJson: record('sceneJson', () => shown),
    loadSceneJson: record('loadSceneJson', async (text) => { JSON.parse(text); shown = text; }),
    sceneState: record('sceneState', () => ({ steps: names.length, arrangement: 'side-by-side' })),
    setStep: record('setStep', (i) => ({ stepName: names[i] ?? 'the verified cover' })),
    state: record('state', () => ({ scene: { N: 2, cover: { genus: 2 } } })),
    waitFrames: record('waitFrames', async () => {}),
  }, { get: (target, name) => target[name] ?? record(String(name), undefined) });
}

async function messageCases(post) {
  const { setupEmbed } = await import('../../public/js/lessons/embed_api.js');
  const { LessonRunner } = await import('../../public/js/lessons/lesson_runner.js');
  const { lessonEntry } = await import('../../public/js/lessons/lesson_catalogue.js');
  const { createProgressStore } = await import('../../public/js/lessons/progress_store.js');
  const posted = [];
  const parent = { postMessage: (message, origin) => posted.push({ message, origin }) };
  let listener = null;
  globalThis.window = { parent, addEventListener: (type, fn) => { if (type === 'message') listener = fn; } };
  const calls = [];
  const bcs = recordingBridge(calls);
  const catalogue = { entries: files.map(({ file, text }) => lessonEntry(text, file)) };
  const runner = new LessonRunner({ bcs, catalogue, store: createProgressStore(null), reducedMotion: true });
  setupEmbed({ runner, bcs, params: new URLSearchParams(`embed=1&origin=${HOST}`), reducedMotion: true });
  const counts = { acted: 0, refused: 0, ignored: 0 };
  for (let i = 0; i < count; ++i) {
    let data = structuredClone(pick(SAMPLES));
    for (let k = int(4); k > 0; --k) data = mutateValue(data);
    try { data = structuredClone(data); } catch { continue; }  // not something postMessage can carry
    const foreign = rnd() < 0.1, source = rnd() < 0.05 ? {} : parent, origin = foreign ? pick(['https://evil.test', 'null', '']) : HOST;
    post({ index: i, input: describe(data) });
    posted.length = 0;
    calls.length = 0;
    try {
      await listener({ source, origin, data });
      await runner.whenShown().catch(() => {});
    } catch (e) {
      return { failure: `message ${i}: the listener rejected with ${e?.name}: ${e?.message}`, input: describe(data) };
    }
    const ours = source === parent && !foreign && data && typeof data === 'object' && typeof data.type === 'string' && data.type.startsWith('bcs:');
    const errors = posted.filter((p) => p.message.type === 'bcs:error');
    if (posted.some((p) => p.origin !== HOST)) return { failure: `message ${i}: an event went to ${posted.find((p) => p.origin !== HOST).origin}`, input: describe(data) };
    if (!ours) {
      if (errors.length || calls.length) return { failure: `message ${i}: a message the page must ignore was acted on`, input: describe(data) };
      ++counts.ignored;
    } else if (errors.length) {
      const e = errors[0].message;
      if (errors.length !== 1 || e.command !== data.type || typeof e.message !== 'string' || !e.message || /[\n\r]/.test(e.message))
        return { failure: `message ${i}: the refusal is not one bcs:error line naming the command: ${describe(errors.map((x) => x.message))}`, input: describe(data) };
      ++counts.refused;
    } else {
      if (!calls.length) return { failure: `message ${i}: a command neither acted nor answered bcs:error`, input: describe(data) };
      ++counts.acted;
    }
  }
  return { counts };
}

// A message as text for a failure report (cycles, BigInts and long strings shortened).
function describe(v) {
  const seen = new WeakSet();
  return JSON.stringify(v, (k, x) => {
    if (typeof x === 'bigint') return `${x}n`;
    if (typeof x === 'string' && x.length > 200) return `${x.slice(0, 40)}... (${x.length} characters)`;
    if (x && typeof x === 'object') { if (seen.has(x)) return '[cycle]'; seen.add(x); }
    return x;
  })?.slice(0, 2000);
}

const post = (m) => parentPort.postMessage(m);
const result = await (kind === 'lessons' ? lessonCases(post) : messageCases(post));
post(result.failure ? result : { done: true, counts: result.counts });
