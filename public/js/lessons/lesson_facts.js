// The facts a step can show by name (`facts: [N, coverGenus]` in a lesson): a label from the
// UI catalogue, the expression over state() that gives the number, the glossary term that
// explains it, and how the value is written.
import { compileExpression } from './expressions.js';

const fact = (label, expr, term, format = 'number') => ({ label, value: compileExpression(expr), term, format });

export const FACTS = {
  N: fact('fact.N', 'scene.N', 'sheet'),
  baseChi: fact('fact.baseChi', 'scene.coverBase.chi', 'chi'),
  baseGenus: fact('fact.baseGenus', 'genusOf(scene.coverBase.chi)', 'genus'),
  coverChi: fact('fact.coverChi', 'scene.cover.chi', 'chi'),
  coverGenus: fact('fact.coverGenus', 'scene.cover.genus', 'genus'),
  components: fact('fact.components', 'scene.cover.components', 'component'),
  singularities: fact('fact.singularities', 'scene.singularities.length', 'singularity'),
  indices: fact('fact.indices', 'pluck(scene.singularities, "k")', 'index', 'indices'),
  ramificationPoints: fact('fact.ramificationPoints', 'sum(filter(scene.ramification, "e", ">", 1), "preimages")', 'ramification-point'),
  liftedIndices: fact('fact.liftedIndices', 'scene.ramification', 'lifted-index', 'lifted'),
  coneAngles: fact('fact.coneAngles', 'scene.ramification', 'cone-angle', 'cone'),
  fiberCount: fact('fact.fiberCount', 'scene.fiber.count', 'fiber'),
  fiberIndex: fact('fact.fiberIndex', 'scene.fiber.k', 'index', 'fiberIndex'),
  step: fact('fact.step', 'scene.constructionStepName', 'construction', 'text'),
  essentialEdges: fact('fact.essentialEdges', 'scene.essentialEdges', 'essential-cut-graph'),
  cutEdits: fact('fact.cutEdits', 'scene.cutEdits', 'cut-graph'),
  holonomy: fact('fact.holonomy', 'scene.holonomy', 'holonomy', 'list'),
  riemannHurwitz: fact('fact.riemannHurwitz', 'scene.cover.riemannHurwitz.holds', 'riemann-hurwitz', 'rh'),
  poincareHopf: fact('fact.poincareHopf', 'scene.poincareHopf.holds', 'poincare-hopf', 'ph'),
};

const minus = (n) => String(n).replace('-', '\u2212');
const signed = (n) => (n > 0 ? `+${n}` : minus(n));

// The text of a fact's value on `state` (t: the UI catalogue's lookup).
export function formatFact(f, state, t) {
  const v = f.value.evaluate(state);
  const s = state.scene;
  switch (f.format) {
    case 'text': return String(v ?? '\u2014');
    case 'list': return Array.isArray(v) && v.length ? v.map((x) => (x === null ? t('fact.free') : minus(x))).join(', ') : '\u2014';
    case 'indices': return Array.isArray(v) && v.length ? v.map((k) => `${signed(k)}/${s.N}`).join(', ') : t('fact.none');
    case 'fiberIndex': return v === null || s.fiber?.baseVertex < 0 ? t('fact.regularPoint') : `${signed(v)}/${s.N}`;
    case 'lifted': return Array.isArray(v) && v.length ? v.map((r) => `${signed(r.k)}/${s.N} \u2192 ${r.lifted.map(minus).join(', ')}`).join('; ') : t('fact.none');
    case 'cone': {
      const pi = (a) => `${(a / Math.PI).toFixed(2)}\u03c0`;
      const list = (v ?? []).filter((r) => r.e > 1);
      return list.length ? list.map((r) => `${pi(r.coneAngle[0])} = ${r.e} \u00d7 ${pi(r.baseAngle)}`).join('; ') : t('fact.none');
    }
    case 'rh': {
      const rh = s.cover.riemannHurwitz;
      const sum = rh.rhs === s.N * s.coverBase.chi ? '0' : minus(s.N * s.coverBase.chi - rh.rhs);
      return `${minus(rh.lhs)} = ${s.N} \u00b7 ${minus(s.coverBase.chi)} \u2212 ${sum} ${rh.holds ? '\u2713' : '\u2717'}`;
    }
    case 'ph': return `${minus(s.poincareHopf.sumK)} = ${s.N} \u00b7 ${minus(s.inputMesh.chi)} ${v ? '\u2713' : '\u2717'}`;
    default: return v === null || v === undefined ? '\u2014' : minus(Math.round(v * 1e6) / 1e6);
  }
}
