// A lesson step's scene: the readable subset of the app's scene JSON that lesson files use
// (lessons/README.md, "Scenes"). checkStepScene() validates one step's block (unknown keys,
// wrong types and keys that need features the app lacks yet are errors that say so);
// resolveScene() folds the blocks of steps 0..i into the whole scene of step i; sceneJson()
// gives the app's scene JSON (schema 1) of a resolved scene; the rest (overlays, LIC,
// construction step, surface mode, tool, fiber) are bridge calls (applyScene in
// lesson_runner.js).

// A message is one line for a person: line breaks in a value it quotes become spaces.
export const oneLine = (text) => String(text).replace(/\s*[\r\n\u2028\u2029]+\s*/g, ' ');
// A value from a lesson file or a host quoted in a message: in single quotes, at most `max`
// characters (then "..."), control characters as spaces, as core/common/quoted.h quotes
// (a host can send a million-character lesson id; the message stays a short line).
export const quoted = (value, max = 40) => {
  const text = String(value);
  // eslint-disable-next-line no-control-regex
  return `'${text.slice(0, max).replace(/[\u0000-\u001f\u007f\u2028\u2029]/g, ' ')}${text.length > max ? "...'" : "'"}`;
};

export class SceneError extends Error {
  constructor(message, key) { super(oneLine(message)); this.key = key; }
}

const PRIMITIVE_FACES = { torus: 1200, icosphere: 1280 };
const DEFAULT_THRESHOLD = 0.3;  // kDefaultConnectionThreshold (core/realize/laplacian_connection.h)
const PRIMITIVES = ['torus', 'icosphere', 'genus2', 'genus3', 'genus4', 'genus5', 'genus6', 'genus7', 'genus8'];
const OVERLAYS = ['cutGraph', 'essential', 'loops', 'glyphs', 'directions'];
const LIC_KEYS = ['on', 'animate', 'speed', 'length', 'contrast'];
const CAMERA_KEYS = ['yaw', 'pitch', 'distance', 'target'];
const REALIZATION_MODES = ['colocated', 'stacked', 'laplacian', 'tubes'];
const PRESETS = ['sphere-4', 'sphere-6', 'sphere-8', 'sphere-10', 'torus-2-pair', 'torus-2-two-pairs', 'torus-3-pair',
  'torus-3-two-pairs', 'torus-4-pair', 'torus-4-two-pairs', 'torus-cut-a', 'torus-cut-b'];
// The animation's keys per kind (core/scene/animation_json.h), as the scene JSON has them.
const ANIMATION_KEYS = {
  none: ['kind'],
  ramification: ['kind', 't', 'vertex', 'size', 'transition', 'radius', 'centre', 'axis', 'spin_deg'],
  handle: ['kind', 't', 'loop', 'width', 'transition', 'outer_radius', 'inner_radius', 'centre', 'axis', 'spin_deg'],
};

// What a step gets when no step before it said otherwise: the app's own defaults.
export const DEFAULT_SCENE = Object.freeze({
  surface: 'torus', faces: 1200, N: 2, field: 'prescribed', singularities: [], holonomy: [], seed: -1,
  cutEdits: [], layers: 'colocated', explode: 0, transforms: [], arrangement: 'side-by-side', camera: null,
  overlays: { cutGraph: false, essential: true, loops: true, glyphs: true, directions: false },
  realization: null, preset: null, animation: null,
  lic: { on: false, animate: false }, step: -1, surfaceMode: { mode: 'opaque' }, tool: 'fibers', fiber: null,
  loopTrace: null,
});


const isInt = (v) => Number.isInteger(v);
const isNum = (v) => typeof v === 'number' && Number.isFinite(v);
const isObj = (v) => v !== null && typeof v === 'object' && !Array.isArray(v);
const oneOf = (key, v, options) => {
  if (!options.includes(v)) throw new SceneError(`scene ${key} must be one of ${options.join(', ')}, got ${quoted(JSON.stringify(v))}`, key);
  return v;
};
const only = (key, obj, allowed) => {
  if (!isObj(obj)) throw new SceneError(`scene ${key} must be a map of ${allowed.join(', ')}`, key);
  for (const k of Object.keys(obj))
    if (!allowed.includes(k)) throw new SceneError(`scene ${key} has no ${quoted(k)}: use ${allowed.join(', ')}`, key);
  return obj;
};
const triple = (key, v) => {
  if (!Array.isArray(v) || v.length !== 3 || !v.every(isNum)) throw new SceneError(`scene ${key} must be [x, y, z] numbers`, key);
  return v;
};

// Each key's check: returns the value as stored (throws SceneError when it is wrong).
const CHECKS = {
  surface: (v) => {
    if (typeof v !== 'string') throw new SceneError('scene surface must be a name such as torus, icosphere, genus2 or sample:FILE', 'surface');
    if (v.startsWith('sample:')) {
      if (!/^sample:[A-Za-z0-9_.-]+$/.test(v)) throw new SceneError(`scene surface ${quoted(v)}: a sample is sample:FILE with a file name from public/samples`, 'surface');
      return v;
    }
    return oneOf('surface', v, PRIMITIVES);
  },
  faces: (v) => {
    if (!isInt(v) || v < 20 || v > 200000) throw new SceneError('scene faces must be a whole number of faces between 20 and 200000', 'faces');
    return v;
  },
  N: (v) => {
    if (!isInt(v) || v < 1 || v > 100) throw new SceneError('scene N must be a whole number from 1 to 100', 'N');
    return v;
  },
  field: (v) => oneOf('field', v, ['prescribed', 'smoothest']),
  singularities: (v) => {
    if (!Array.isArray(v) || !v.every((s) => Array.isArray(s) && s.length === 2 && isInt(s[0]) && s[0] >= 0 && isInt(s[1]) && s[1] !== 0))
      throw new SceneError('scene singularities must be a list of [vertex, k] pairs (vertex id >= 0, k a non-zero whole number: index k/N)', 'singularities');
    return v;
  },
  holonomy: (v) => {
    if (!Array.isArray(v) || !v.every((h) => h === null || isInt(h))) throw new SceneError('scene holonomy must be a list of whole numbers or null (one per generator)', 'holonomy');
    return v;
  },
  seed: (v) => {
    if (!isInt(v) || v < -1) throw new SceneError('scene seed must be a face id, or -1 for the automatic seed', 'seed');
    return v;
  },
  cutEdits: (v) => {
    if (!Array.isArray(v) || !v.every((e) => Array.isArray(e) && e.length === 3 && ['edge_by_two', 'two_by_third'].includes(e[0]) && isInt(e[1]) && isInt(e[2])))
      throw new SceneError('scene cutEdits must be a list of [edge_by_two or two_by_third, edge, face]', 'cutEdits');
    return v;
  },
  layers: (v) => oneOf('layers', v, ['colocated', 'stacked']),
  realization: (v) => {
    const r = typeof v === 'string' ? { mode: v } : v;
    only('realization', r, ['mode', 'threshold']);
    oneOf('realization mode', r.mode, REALIZATION_MODES);
    if (r.threshold !== undefined && !(isNum(r.threshold) && r.threshold >= 0))
      throw new SceneError('scene realization threshold must be a number >= 0 (in bounding radii of the surface)', 'realization');
    return r;
  },
  preset: (v) => oneOf('preset', v, PRESETS),
  animation: (v) => {
    if (v === null) return null;
    const a = typeof v === 'string' ? { kind: v } : v;
    if (!isObj(a) || !ANIMATION_KEYS[a.kind]) throw new SceneError('scene animation must be {kind: ramification or handle, ...} or null', 'animation');
    only(`animation (${a.kind})`, a, ANIMATION_KEYS[a.kind]);
    if (a.t !== undefined && !(isNum(a.t) && a.t >= 0 && a.t <= 1)) throw new SceneError('scene animation t must be a number from 0 to 1', 'animation');
    for (const k of ['vertex', 'loop']) if (a[k] !== undefined && !(isInt(a[k]) && a[k] >= -1)) throw new SceneError(`scene animation ${k} must be a whole number (-1: the first)`, 'animation');
    for (const k of ['size', 'transition', 'radius', 'width', 'outer_radius', 'inner_radius', 'spin_deg'])
      if (a[k] !== undefined && !isNum(a[k])) throw new SceneError(`scene animation ${k} must be a number`, 'animation');
    for (const k of ['centre', 'axis']) if (a[k] !== undefined) triple(`animation ${k}`, a[k]);
    return a.kind === 'none' ? null : a;
  },
  explode: (v) => {
    if (!isNum(v) || v < 0 || v > 4) throw new SceneError('scene explode must be a number from 0 (colocated) to 4', 'explode');
    return v;
  },
  transforms: (v) => {
    if (!Array.isArray(v)) throw new SceneError('scene transforms must be a list of {translate, rotate, scale}, one per layer', 'transforms');
    return v.map((t) => {
      only('transforms', t, ['translate', 'rotate', 'scale']);
      if (t.scale !== undefined && !(isNum(t.scale) && t.scale > 0)) throw new SceneError('scene transforms scale must be a positive number', 'transforms');
      return { translate: triple('transforms translate', t.translate ?? [0, 0, 0]), rotate: triple('transforms rotate', t.rotate ?? [0, 0, 0]), scale: t.scale ?? 1 };
    });
  },
  arrangement: (v) => oneOf('arrangement', v, ['side-by-side', 'overlaid', 'base', 'cover']),
  camera: (v) => {
    if (v === null) return null;
    only('camera', v, CAMERA_KEYS);
    for (const k of ['yaw', 'pitch', 'distance']) if (v[k] !== undefined && !isNum(v[k])) throw new SceneError(`scene camera ${k} must be a number (degrees, world units)`, 'camera');
    if (v.target !== undefined) triple('camera target', v.target);
    return v;
  },
  overlays: (v) => {
    only('overlays', v, OVERLAYS);
    for (const [k, x] of Object.entries(v)) if (typeof x !== 'boolean') throw new SceneError(`scene overlays ${k} must be true or false`, 'overlays');
    return v;
  },
  lic: (v) => {
    only('lic', v, LIC_KEYS);
    for (const k of ['on', 'animate']) if (v[k] !== undefined && typeof v[k] !== 'boolean') throw new SceneError(`scene lic ${k} must be true or false`, 'lic');
    for (const k of ['speed', 'length', 'contrast']) if (v[k] !== undefined && !isNum(v[k])) throw new SceneError(`scene lic ${k} must be a number`, 'lic');
    return v;
  },
  step: (v) => {
    if (v === 'cover') return -1;
    if (typeof v === 'string' && v.length > 0) return v;  // a step name, found in the app when shown
    if (!isInt(v) || v < -1) throw new SceneError('scene step must be -1 or cover (the finished cover), a step number, or a step name such as essential cut graph', 'step');
    return v;
  },
  surfaceMode: (v) => {
    const m = typeof v === 'string' ? { mode: v } : v;
    only('surfaceMode', m, ['mode', 'opacity', 'peels']);
    oneOf('surfaceMode mode', m.mode, ['opaque', 'peeling', 'blending']);
    if (m.opacity !== undefined && !(isNum(m.opacity) && m.opacity > 0 && m.opacity <= 1)) throw new SceneError('scene surfaceMode opacity must be in (0, 1]', 'surfaceMode');
    if (m.peels !== undefined && !(isInt(m.peels) && m.peels >= 1 && m.peels <= 16)) throw new SceneError('scene surfaceMode peels must be 1..16', 'surfaceMode');
    return m;
  },
  tool: (v) => oneOf('tool', v, ['fibers', 'placePair', 'removePair', 'merge', 'split', 'editCut', 'moveLayers', 'rerouteTube', 'selectHandles']),
  // How far round the loop of the inflated ramification point its marker is (0 .. 1), or null.
  loopTrace: (v) => {
    if (v !== null && !(isNum(v) && v >= 0 && v <= 1)) throw new SceneError('scene loopTrace must be a number from 0 to 1 (how far round the loop), or null', 'loopTrace');
    return v;
  },
  fiber: (v) => {
    if (v === null) return null;
    only('fiber', v, ['vertex', 'face']);
    if ((v.vertex === undefined) === (v.face === undefined) || ![v.vertex ?? v.face].every((x) => isInt(x) && x >= 0))
      throw new SceneError('scene fiber must be {vertex: id} or {face: id} (of the cover base), or null', 'fiber');
    return v;
  },
};

export const SCENE_KEYS = Object.keys(CHECKS);

// Validates one step's scene block (a parsed YAML map); returns a checked copy.
export function checkStepScene(block) {
  if (!isObj(block)) throw new SceneError('a scene block must be a map of keys (surface, N, singularities, ...)');
  const out = {};
  for (const [key, value] of Object.entries(block)) {
    const check = CHECKS[key];
    if (!check) throw new SceneError(`unknown scene key ${quoted(key)}: use ${SCENE_KEYS.join(', ')}`, key);
    out[key] = check(value);
  }
  if (out.surface && out.faces === undefined && !out.surface.startsWith('sample:')) out.faces = PRIMITIVE_FACES[out.surface] ?? 2000;
  return out;
}

// The whole scene of a step: the one before it with this step's keys on top (overlays and
// lic are merged key by key; every other key is replaced). A new surface drops the
// singularities, holonomy, seed and cut edits (their vertex, edge and face ids were of the old
// mesh) unless the block gives them again.
export function resolveScene(previous, block) {
  const s = { ...previous };
  const fresh = ['surface', 'faces'].some((k) => k in block);
  if (fresh) Object.assign(s, { singularities: [], holonomy: [], seed: -1, cutEdits: [], preset: null });
  if ('preset' in block) Object.assign(s, { singularities: [], holonomy: [], seed: -1, cutEdits: [] });
  // A step that gives the surface or the field leaves the preset (for the surface of the step before it).
  else if (['surface', 'faces', 'N', 'field', 'singularities', 'holonomy', 'seed', 'cutEdits'].some((k) => k in block)) s.preset = null;
  if ('layers' in block && !('realization' in block)) s.realization = null;  // the older key for colocated / stacked
  for (const [k, v] of Object.entries(block)) s[k] = k === 'overlays' || k === 'lic' ? { ...previous[k], ...v } : v;
  return s;
}

// The app's scene JSON (schema 1, core/scene/scene_params.h) without the view.
export function sceneParams(s) {
  const mesh = s.surface.startsWith('sample:')
    ? { kind: 'sample', name: s.surface.slice('sample:'.length) }
    : { kind: 'primitive', name: s.surface, faces: s.faces };
  const realization = {
    mode: s.realization?.mode ?? s.layers, explode: s.explode,
    transforms: s.transforms.map((t) => ({ t: t.translate, r: t.rotate, s: t.scale })),
    threshold: s.realization?.threshold ?? DEFAULT_THRESHOLD,
  };
  if (s.animation) realization.animation = { t: 0, ...s.animation };
  // A preset (core/scene/preset_scene.h) brings its surface, N, singularities, holonomies and
  // grouping; the realization beside it is the step's.
  if (s.preset) return { schema: 1, preset: s.preset, realization };
  return {
    schema: 1, mesh, N: s.N,
    field: { mode: s.field, singularities: s.singularities, holonomy: s.holonomy },
    seed_face: s.seed,
    cut_edits: s.cutEdits,
    realization,
  };
}

export function sceneJson(s) {
  const p = sceneParams(s);
  const view = { arrangement: s.arrangement };
  if (s.camera) view.camera = s.camera;
  return JSON.stringify({ ...p, view });
}
