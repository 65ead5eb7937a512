// Lesson expressions (task predicates, predict answers, facts, claims): parsed by jsep and
// interpreted here over a whitelist of state() paths. No eval, no new Function: the page may
// run under a strict Content-Security-Policy. lessons/README.md lists the paths and functions.
import { jsep } from '../../vendor/lesson_libs.js';

// The state() paths a lesson may read, with `[]` for "any element of this list". A path
// that is not here is refused when the lesson is read, so a lesson cannot depend on an
// internal detail. Every list also has `.length`.
export const STATE_PATHS = [
  'panelsVisible',
  'camera.yaw', 'camera.pitch', 'camera.distance',
  'lic.on', 'lic.animate', 'lic.N',
  'scene.visible', 'scene.revision', 'scene.mesh.kind', 'scene.mesh.name', 'scene.mesh.faces',
  'scene.N', 'scene.fieldMode',
  'scene.inputMesh.V', 'scene.inputMesh.E', 'scene.inputMesh.F', 'scene.inputMesh.chi',
  'scene.fieldMesh.V', 'scene.fieldMesh.E', 'scene.fieldMesh.F', 'scene.fieldMesh.chi',
  'scene.coverBase.V', 'scene.coverBase.E', 'scene.coverBase.F', 'scene.coverBase.chi',
  'scene.cover.V', 'scene.cover.E', 'scene.cover.F', 'scene.cover.chi', 'scene.cover.components',
  'scene.cover.genus', 'scene.cover.componentsGenus', 'scene.cover.componentsGenus[]',
  'scene.cover.riemannHurwitz.lhs', 'scene.cover.riemannHurwitz.rhs', 'scene.cover.riemannHurwitz.holds',
  'scene.cover.checks.closed', 'scene.cover.checks.manifold', 'scene.cover.checks.orientable',
  'scene.cover.checks.coveringMap', 'scene.cover.checks.riemannHurwitz', 'scene.cover.checks.preimages',
  'scene.cover.checks.liftedIndices',
  'scene.singularities', 'scene.singularities[]', 'scene.singularities[].vertex', 'scene.singularities[].k',
  'scene.singularities[].index',
  'scene.ramification', 'scene.ramification[]', 'scene.ramification[].vertex', 'scene.ramification[].k',
  'scene.ramification[].preimages', 'scene.ramification[].e', 'scene.ramification[].coverVertices',
  'scene.ramification[].coverVertices[]', 'scene.ramification[].lifted', 'scene.ramification[].lifted[]',
  'scene.ramification[].expectedLifted', 'scene.ramification[].coneAngle', 'scene.ramification[].coneAngle[]',
  'scene.ramification[].baseAngle',
  'scene.poincareHopf.sumK', 'scene.poincareHopf.Nchi', 'scene.poincareHopf.holds',
  'scene.holonomy', 'scene.holonomy[]', 'scene.generators',
  'scene.realization.mode', 'scene.explode', 'scene.arrangement',
  'scene.realization.measured', 'scene.realization.chi', 'scene.realization.components', 'scene.realization.genus',
  'scene.realization.ok', 'scene.realization.selfIntersections', 'scene.realization.coverFaces',
  'scene.realization.stations', 'scene.realization.tubes', 'scene.realization.threshold', 'scene.realization.handles',
  'scene.realization.animation', 'scene.realization.animation.kind', 'scene.realization.animation.t',
  'scene.realization.animation.vertex', 'scene.realization.animation.baseVertex', 'scene.realization.animation.e',
  'scene.realization.animation.loop', 'scene.realization.animation.loops',
  'scene.constructionStep', 'scene.constructionSteps', 'scene.constructionStepName',
  'scene.fiber', 'scene.fiber.from', 'scene.fiber.baseFace', 'scene.fiber.baseVertex', 'scene.fiber.k',
  'scene.fiber.count', 'scene.fiber.points', 'scene.fiber.points[]', 'scene.fiber.points[].layer',
  'scene.fiber.points[].face', 'scene.fiber.points[].coverVertex', 'scene.fiber.points[].direction',
  'scene.hover', 'scene.hover.kind', 'scene.hover.vertex', 'scene.hover.k', 'scene.hover.e',
  'scene.hover.lifted', 'scene.hover.coverVertex', 'scene.hover.gap', 'scene.hoverFiberCount',
  'scene.hover.part', 'scene.hover.component',
  'scene.partDrag.kind', 'scene.partDrag.moves', 'scene.partDrag.index', 'scene.handleSelection', 'scene.handleSelection[]',
  'scene.activeHandle', 'scene.deformation.handles', 'scene.deformation.handles[]', 'scene.deformation.motions',
  'scene.deformation.motions[]', 'scene.deformation.motions[].translate', 'scene.deformation.motions[].rotate',
  'scene.tool', 'scene.cutEdits', 'scene.essentialEdges',
  'scene.overlay.cutGraph', 'scene.overlay.essential', 'scene.overlay.loops', 'scene.overlay.glyphs',
  'scene.overlay.directions',
  'scene.loopTrace.at', 'scene.loopTrace.e', 'scene.loopTrace.turns', 'scene.loopTrace.turnsSoFar',
  'scene.loopTrace.layer', 'scene.loopTrace.layersPassed',
];

// Renamed state keys: lesson path prefix -> where state() keeps it now (both when a lesson is
// checked and when it is evaluated). When a state key is renamed, add one line here and every
// lesson keeps working. Empty: the renames of the vocabulary (web/README.md) came with the
// lessons updated, so the old keys are gone.
export const STATE_ALIASES = {};

// `path` ("scene.base.chi") with a renamed prefix replaced by its new place.
function aliased(path) {
  for (const [from, to] of Object.entries(STATE_ALIASES))
    if (path === from || path.startsWith(from + '.') || path.startsWith(from + '[')) return to + path.slice(from.length);
  return path;
}

const ROOTS = new Set(STATE_PATHS.map((p) => p.split(/[.[]/)[0]));
// Field names a function's result may be read at (where(...)[0].k): those of the state paths.
const KEYS = new Set(['length', ...STATE_PATHS.flatMap((p) => p.replace(/\[\]/g, '').split('.'))]);
const ALLOWED = new Set(STATE_PATHS);
const LISTS = new Set(STATE_PATHS.filter((p) => p.endsWith('[]')).map((p) => p.slice(0, -2)));

const gcd = (a, b) => {
  a = Math.abs(Math.trunc(a)); b = Math.abs(Math.trunc(b));
  while (b) [a, b] = [b, a % b];
  return a;
};
const COMPARE = { '==': (a, b) => a === b, '!=': (a, b) => a !== b, '<': (a, b) => a < b, '>': (a, b) => a > b, '<=': (a, b) => a <= b, '>=': (a, b) => a >= b };
const list = (x) => (Array.isArray(x) ? x : []);
const pick = (x, key) => (key === undefined ? x : x?.[key]);

// Functions an expression may call (a fixed table: no access to anything else).
export const FUNCTIONS = {
  gcd, abs: Math.abs, min: Math.min, max: Math.max, floor: Math.floor, ceil: Math.ceil, round: Math.round,
  count: (xs) => list(xs).length,
  sum: (xs, key) => list(xs).reduce((s, x) => s + Number(pick(x, key)), 0),
  pluck: (xs, key) => list(xs).map((x) => x?.[key]),
  where: (xs, key, value) => list(xs).filter((x) => x?.[key] === value),
  filter: (xs, key, op, value) => {
    if (!COMPARE[op]) throw new ExpressionError(`filter: compare with one of ${Object.keys(COMPARE).join(' ')}`);
    return list(xs).filter((x) => COMPARE[op](x?.[key], value));
  },
  any: (xs, key) => list(xs).some((x) => Boolean(pick(x, key))),
  all: (xs, key) => list(xs).every((x) => Boolean(pick(x, key))),
  includes: (xs, value) => list(xs).includes(value),
  genusOf: (chi) => (2 - chi) / 2,
};
const CONSTANTS = { pi: Math.PI };

export class ExpressionError extends Error {}

// The static path of a member chain ("scene.singularities[].k") or null when it does not start
// at a state root. Collects the computed parts for evaluation.
function memberParts(node) {
  const parts = [];
  let n = node;
  while (n.type === 'MemberExpression') {
    if (n.computed) parts.unshift({ index: n.property });
    else parts.unshift({ key: n.property.name });
    n = n.object;
  }
  return { root: n, parts };
}

function memberPath(node) {
  const { root, parts } = memberParts(node);
  if (root.type !== 'Identifier' || !ROOTS.has(root.name)) return null;
  return [{ key: root.name }, ...parts];
}

// A field of a function's result, such as where(scene.ramification, "k", 1)[0].lifted[0].
function checkResultMember(node, refs) {
  const { root, parts } = memberParts(node);
  if (root.type !== 'CallExpression') throw new ExpressionError('a field can only be read from a state path (scene..., lic..., camera...) or from a function\'s result');
  checkNode(root, refs);
  for (const p of parts) {
    if (p.index !== undefined) checkNode(p.index, refs);
    else if (!KEYS.has(p.key)) throw new ExpressionError(`'${p.key}' is not a field of anything in the state`);
  }
}

function readResult(node, evaluate) {
  const { root, parts } = memberParts(node);
  let value = evaluate(root);
  for (const p of parts) {
    if (value == null) return null;
    if (p.index !== undefined) {
      const at = evaluate(p.index);
      value = Array.isArray(value) && Number.isInteger(at) ? (value[at < 0 ? value.length + at : at] ?? null) : null;
    } else if (p.key === 'length' && Array.isArray(value)) value = value.length;
    else value = Object.hasOwn(value, p.key) ? value[p.key] : null;
  }
  return value;
}

function pathText(parts) {
  return parts.map((p, i) => (p.key !== undefined ? (i ? '.' : '') + p.key : '[]')).join('');
}

function checkNode(node, refs) {
  switch (node.type) {
    case 'Literal': return;
    case 'Identifier':
      if (node.name in CONSTANTS) return;
      if (ROOTS.has(node.name)) throw new ExpressionError(`'${node.name}' alone is not a value: name a field of it (for example ${STATE_PATHS.find((p) => p.startsWith(node.name + '.'))})`);
      throw new ExpressionError(`unknown name '${node.name}': expressions read state paths (scene..., lic..., camera...) and call ${Object.keys(FUNCTIONS).join(', ')}`);
    case 'MemberExpression': {
      const parts = memberPath(node);
      if (!parts) return checkResultMember(node, refs);
      let prefix = [];
      for (let i = 0; i < parts.length; ++i) {
        const p = parts[i];
        const here = aliased(pathText(prefix));
        if (p.index !== undefined) {
          if (!LISTS.has(here)) throw new ExpressionError(`'${here}' is not a list, so it has no [index]`);
          checkNode(p.index, refs);
        } else if (p.key === 'length' && i === parts.length - 1 && LISTS.has(here)) {
          break;
        }
        prefix = [...prefix, p];
        const text = aliased(pathText(prefix));
        if (i > 0 && !ALLOWED.has(text) && !STATE_PATHS.some((s) => s.startsWith(text + '.') || s.startsWith(text + '[')))
          throw new ExpressionError(`'${text}' is not a state path a lesson may read (lessons/README.md lists them)`);
      }
      const full = aliased(pathText(prefix));
      if (!ALLOWED.has(full)) throw new ExpressionError(`'${full}' is not a value a lesson may read; use one of its fields`);
      refs.add(full);
      return;
    }
    case 'CallExpression':
      if (node.callee.type !== 'Identifier' || !(node.callee.name in FUNCTIONS))
        throw new ExpressionError(`unknown function: use one of ${Object.keys(FUNCTIONS).join(', ')}`);
      node.arguments.forEach((a) => checkNode(a, refs));
      return;
    case 'UnaryExpression':
      if (!['-', '+', '!'].includes(node.operator)) throw new ExpressionError(`operator '${node.operator}' is not allowed`);
      checkNode(node.argument, refs);
      return;
    case 'BinaryExpression':
    case 'LogicalExpression':
      if (!(node.operator in BINARY)) throw new ExpressionError(`operator '${node.operator}' is not allowed`);
      checkNode(node.left, refs); checkNode(node.right, refs);
      return;
    case 'ConditionalExpression':
      checkNode(node.test, refs); checkNode(node.consequent, refs); checkNode(node.alternate, refs);
      return;
    case 'ArrayExpression':
      node.elements.forEach((e) => checkNode(e, refs));
      return;
    default:
      throw new ExpressionError(`${node.type} is not allowed in a lesson expression`);
  }
}

const BINARY = {
  '+': (a, b) => a + b, '-': (a, b) => a - b, '*': (a, b) => a * b, '/': (a, b) => a / b, '%': (a, b) => a % b,
  '**': (a, b) => a ** b,
  '==': (a, b) => a === b, '!=': (a, b) => a !== b, '===': (a, b) => a === b, '!==': (a, b) => a !== b,
  '<': (a, b) => a < b, '>': (a, b) => a > b, '<=': (a, b) => a <= b, '>=': (a, b) => a >= b,
  '&&': null, '||': null,  // short-circuit: evaluated in place
};

// Reads a state path, following STATE_ALIASES for renamed keys; a missing part gives null.
function readPath(state, parts, evaluate) {
  const keys = [];
  let i = 0;
  for (; i < parts.length && parts[i].key !== undefined; ++i) keys.push(parts[i].key);
  const lead = aliased(keys.join('.'));
  let value = state;
  for (const k of lead.split('.')) value = value == null ? null : Object.hasOwn(value, k) ? value[k] : null;
  for (; i < parts.length; ++i) {
    if (value == null) return null;
    const p = parts[i];
    if (p.index !== undefined) {
      const at = evaluate(p.index);
      value = Array.isArray(value) && Number.isInteger(at) ? (value[at < 0 ? value.length + at : at] ?? null) : null;
    } else if (p.key === 'length' && Array.isArray(value)) {
      value = value.length;
    } else {
      value = Object.hasOwn(value, p.key) ? value[p.key] : null;
    }
  }
  return value;
}

function evaluateNode(node, state) {
  const ev = (n) => evaluateNode(n, state);
  switch (node.type) {
    case 'Literal': return node.value;
    case 'Identifier': return CONSTANTS[node.name];
    case 'MemberExpression': return memberPath(node) ? readPath(state, memberPath(node), ev) : readResult(node, ev);
    case 'CallExpression': return FUNCTIONS[node.callee.name](...node.arguments.map(ev));
    case 'UnaryExpression': {
      const v = ev(node.argument);
      return node.operator === '-' ? -v : node.operator === '+' ? +v : !v;
    }
    case 'BinaryExpression':
    case 'LogicalExpression':
      if (node.operator === '&&') return ev(node.left) && ev(node.right);
      if (node.operator === '||') return ev(node.left) || ev(node.right);
      return BINARY[node.operator](ev(node.left), ev(node.right));
    case 'ConditionalExpression': return ev(node.test) ? ev(node.consequent) : ev(node.alternate);
    case 'ArrayExpression': return node.elements.map(ev);
    default: throw new ExpressionError(`${node.type} cannot be evaluated`);
  }
}

// Parses and checks `source`; throws ExpressionError with what is wrong. The result evaluates
// over a state() object: `compiled.evaluate(state)`; `compiled.paths` are the state paths it
// reads (empty for a bare literal such as `3`).
export function compileExpression(source) {
  if (typeof source !== 'string' && typeof source !== 'number' && typeof source !== 'boolean')
    throw new ExpressionError('an expression must be written as text, for example scene.cover.genus');
  const text = String(source).trim();
  let ast;
  try {
    ast = jsep(text);
  } catch (e) {
    throw new ExpressionError(`cannot read the expression '${text}': ${e.description || e.message}`);
  }
  const refs = new Set();
  checkNode(ast, refs);
  return {
    source: text,
    paths: [...refs],
    evaluate: (state) => evaluateNode(ast, state),
  };
}
