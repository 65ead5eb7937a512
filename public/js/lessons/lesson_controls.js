// HTML controls a do-task offers beside the 3D view (`controls:` in a lesson), so that every
// task can be done without the ImGui panels, with the keyboard, a screen reader or touch,
// and without dragging (WCAG 2.5.7). Each control calls the same bridge methods the panels
// and the solution use; `act(fn)` runs one and reports a failure next to the control.
import { el } from './dom.js';
import { t } from './ui_strings.js';

const row = (...children) => el('div', { class: 'control-row' }, ...children);
const labelled = (id, text, input) => [el('label', { for: id }, text), input];
const button = (id, text, onclick) => el('button', { type: 'button', id, onclick }, text);
const numberInput = (id, value, min, max) => el('input', { type: 'number', id, value: String(value), min: String(min), max: max === undefined ? null : String(max), step: '1', inputmode: 'numeric' });
const select = (id, options, value) => {
  const s = el('select', { id }, options.map(([v, text]) => el('option', { value: String(v) }, text)));
  if (value !== undefined) s.value = String(value);
  return s;
};
const intOf = (input) => Number.parseInt(input.value, 10);

// Base vertices that carry no singularity, spread over the mesh, for the pair suggestions.
function freeVertices(scene, count) {
  const V = scene.inputMesh.V;
  const used = new Set(scene.singularities.map((x) => x.vertex));
  const out = [];
  for (let i = 1; out.length < count && i < 4 * count + 8; ++i) {
    const v = Math.floor((V * ((i * 0.618034) % 1)));
    if (!used.has(v) && !out.includes(v)) out.push(v);
  }
  return out;
}

function pairsOf(scene) {
  const plus = scene.singularities.filter((x) => x.k > 0), minus = scene.singularities.filter((x) => x.k < 0);
  return plus.flatMap((p) => minus.filter((m) => m.k === -p.k).map((m) => [p, m]));
}

const sign = (k) => (k > 0 ? `+${k}` : `\u2212${-k}`);

const BUILDERS = {
  N: (id, { state, bcs, act }) => {
    const input = numberInput(`${id}-value`, state.scene.N, 1, 12);
    return row(...labelled(input.id, t('controls.N'), input), button(`${id}-apply`, t('controls.apply'), () => act(() => bcs.setN(intOf(input)))));
  },
  addPair: (id, { state, bcs, act }) => {
    const [a, b] = freeVertices(state.scene, 2);
    const plus = numberInput(`${id}-plus`, a, 0, state.scene.inputMesh.V - 1);
    const minus = numberInput(`${id}-minus`, b, 0, state.scene.inputMesh.V - 1);
    return row(...labelled(plus.id, t('controls.plus'), plus), ...labelled(minus.id, t('controls.minus'), minus),
      button(`${id}-apply`, t('controls.addPair'), () => act(() => bcs.addPair(intOf(plus), intOf(minus)))));
  },
  removePair: (id, { state, bcs, act }) => {
    const pairs = pairsOf(state.scene);
    const s = select(`${id}-pair`, pairs.map(([p, m], i) => [i, `${p.vertex} (${sign(p.k)}/${state.scene.N}) + ${m.vertex} (${sign(m.k)}/${state.scene.N})`]));
    return row(...labelled(s.id, t('controls.removePair'), s), button(`${id}-apply`, t('controls.removePair'), () => act(() => {
      const [p, m] = pairs[intOf(s)] ?? [];
      if (p) bcs.removePair(p.vertex, m.vertex);
    })));
  },
  moveSingularity: (id, { state, bcs, act }) => {
    const from = select(`${id}-from`, state.scene.singularities.map((x) => [x.vertex, `${x.vertex} (${sign(x.k)}/${state.scene.N})`]));
    const to = numberInput(`${id}-to`, freeVertices(state.scene, 1)[0] ?? 0, 0, state.scene.inputMesh.V - 1);
    return row(...labelled(from.id, t('controls.moveFrom'), from), ...labelled(to.id, t('controls.moveTo'), to),
      button(`${id}-apply`, t('controls.move'), () => act(() => bcs.moveSingularity(intOf(from), intOf(to)))));
  },
  explode: (id, { state, bcs, act }) => {
    const out = el('output', { for: `${id}-value` }, state.scene.explode.toFixed(2));
    const input = el('input', { type: 'range', id: `${id}-value`, min: '0', max: '1', step: '0.05', value: String(state.scene.explode) });
    input.addEventListener('input', () => act(() => {
      out.textContent = Number(input.value).toFixed(2);
      return bcs.setRealization({ explode: Number(input.value) });
    }));
    return row(...labelled(input.id, t('controls.explode'), input), out);
  },
  layers: (id, { state, bcs, act }) => {
    const s = select(`${id}-value`, [['colocated', t('controls.colocated')], ['stacked', t('controls.stacked')]], state.scene.realization.mode);
    s.addEventListener('change', () => act(() => bcs.setRealization({ mode: s.value })));
    return row(...labelled(s.id, t('controls.layers'), s));
  },
  // The inflation's t without dragging: a slider (keyboard: arrows) and buttons for 0 and 1.
  inflate: (id, { state, bcs, act }) => {
    const now = state.scene.realization.animation.t;
    const out = el('output', { for: `${id}-value` }, now.toFixed(2));
    const input = el('input', { type: 'range', id: `${id}-value`, min: '0', max: '1', step: '0.25', value: String(now) });
    const set = (t) => act(() => { out.textContent = t.toFixed(2); input.value = String(t); return bcs.setAnimationT(t); });
    input.addEventListener('change', () => set(Number(input.value)));
    return row(...labelled(input.id, t('controls.inflate'), input), out,
      button(`${id}-rest`, t('controls.inflateRest'), () => set(0)), button(`${id}-full`, t('controls.inflateFull'), () => set(1)));
  },
  // The loop round the inflated ramification point: how far round (a slider) and play, with
  // what the shadow has done so far; reduced motion plays it in quarter turns.
  loop: (id, { state, bcs, act, reducedMotion }) => {
    const trace = state.scene.loopTrace;
    const said = (tr) => (tr ? t('controls.loopTurns', { turns: tr.turnsSoFar.toFixed(2), of: tr.turns }) : '');
    const out = el('output', { for: `${id}-value` }, said(trace));
    const input = el('input', { type: 'range', id: `${id}-value`, min: '0', max: '1', step: '0.05', value: String(trace ? trace.at : 0) });
    const shown = (s) => { out.textContent = said(s.loopTrace); input.value = String(s.loopTrace ? s.loopTrace.at : 0); return s; };
    input.addEventListener('change', () => act(() => shown(bcs.traceLoop(Number(input.value)))));
    return row(...labelled(input.id, t('controls.loop'), input), out,
      button(`${id}-play`, t('controls.loopPlay'), () => act(async () => shown(await bcs.playLoopTrace({ reducedMotion })))));
  },
  arrangement: (id, { state, bcs, act }) => {
    const s = select(`${id}-value`, ['side-by-side', 'overlaid', 'base', 'cover'].map((a) => [a, t(`controls.${a}`)]), state.scene.arrangement);
    s.addEventListener('change', () => act(() => bcs.setArrangement(s.value)));
    return row(...labelled(s.id, t('controls.arrangement'), s));
  },
  step: (id, { state, bcs, act }) => {
    const n = state.scene.constructionSteps;  // slider n means the finished cover (step -1)
    const pos = state.scene.constructionStep < 0 ? n : state.scene.constructionStep;
    const out = el('output', { for: `${id}-value` }, state.scene.constructionStepName);
    const input = el('input', { type: 'range', id: `${id}-value`, min: '0', max: String(n), step: '1', value: String(pos) });
    const go = (p) => act(() => {
      const clamped = Math.max(0, Math.min(n, p));
      input.value = String(clamped);
      const s = bcs.setConstructionStep(clamped === n ? -1 : clamped);
      out.textContent = s.constructionStepName;
      return s;
    });
    input.addEventListener('input', () => go(intOf(input)));
    return row(button(`${id}-back`, '\u2039', () => go(intOf(input) - 1)), ...labelled(input.id, t('controls.step'), input),
      button(`${id}-next`, '\u203a', () => go(intOf(input) + 1)), out);
  },
  lic: (id, { state, bcs, act, reducedMotion }) => {
    const on = el('input', { type: 'checkbox', id: `${id}-on`, checked: state.lic.on });
    const anim = el('input', { type: 'checkbox', id: `${id}-animate`, checked: state.lic.animate });
    const apply = () => act(() => bcs.setLic({ on: on.checked, animate: anim.checked && !reducedMotion }));
    on.addEventListener('change', apply);
    anim.addEventListener('change', apply);
    return row(el('label', {}, on, ' ', t('controls.lic')), el('label', {}, anim, ' ', t('controls.licAnimate')));
  },
  fiber: (id, { state, bcs, act }) => {
    const options = [['face', t('controls.fiberRegular')],
      ...state.scene.singularities.map((x) => [x.vertex, t('controls.fiberVertex', { vertex: x.vertex, k: sign(x.k), N: state.scene.N })])];
    const s = select(`${id}-where`, options);
    return row(...labelled(s.id, t('controls.fiber'), s), button(`${id}-apply`, t('controls.fiberShow'), () => act(() => {
      if (s.value === 'face') return bcs.fiberAt({ face: Math.floor(state.scene.coverBase.F / 3) });
      return bcs.fiberAt({ vertex: intOf(s) });
    })));
  },
  cutEdit: (id, { bcs, act }) => {
    const edges = bcs.cutGraph().essential;
    const s = select(`${id}-edge`, edges.map((e, i) => [i, `${e.vertices[0]}\u2013${e.vertices[1]} (gap ${e.gap})`]));
    return row(...labelled(s.id, t('controls.cutEdge'), s),
      button(`${id}-apply`, t('controls.cutApply'), () => act(() => {
        const e = edges[intOf(s)];
        if (e) bcs.editCutGraph(e.faces[0], e.edge, 'edge_by_two');
      })),
      button(`${id}-clear`, t('controls.cutClear'), () => act(() => bcs.clearCutEdits())));
  },
  holonomy: (id, { state, bcs, act }) => {
    const g = select(`${id}-generator`, Array.from({ length: state.scene.generators }, (_, i) => [i, String(i + 1)]));
    const k = numberInput(`${id}-value`, state.scene.holonomy[0] ?? 0, -state.scene.N, state.scene.N);
    return row(...labelled(g.id, t('controls.holonomy'), g), ...labelled(k.id, t('controls.holonomyValue'), k),
      button(`${id}-apply`, t('controls.apply'), () => act(() => bcs.setHolonomy(intOf(g), intOf(k)))));
  },
  overlays: (id, { state, bcs, act }) => row(...['essential', 'cutGraph', 'loops', 'directions'].map((key) => {
    const box = el('input', { type: 'checkbox', id: `${id}-${key}`, checked: state.scene.overlay[key] });
    box.addEventListener('change', () => act(() => bcs.setSceneOverlay({ [key]: box.checked })));
    return el('label', {}, box, ' ', t(`controls.overlay.${key}`));
  })),
};

// The controls of `task` as one fieldset; `act(fn)` runs an edit (see lesson_view.js).
export function buildControls(task, context) {
  if (!task.controls.length) return null;
  const box = el('fieldset', { class: 'task-controls' }, el('legend', { class: 'visually-hidden' }, task.id));
  for (const name of task.controls) box.append(BUILDERS[name](`control-${task.id}-${name}`, context));
  return box;
}
