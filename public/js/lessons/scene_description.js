// One sentence saying what the 3D view shows, for screen readers and for everyone: "4-fold
// cover of a torus: 2 ramification points, connected, genus 4." Built from state() only.
import { t } from './ui_strings.js';

function surfaceName(chi) {
  if (chi === 2) return t('scene.surfaceSphere');
  if (chi === 0) return t('scene.surfaceTorus');
  return t('scene.surfaceGenus', { g: (2 - chi) / 2 });
}

export function describeScene(state) {
  const s = state.scene;
  if (!s?.visible) return '';
  const points = (s.ramification ?? []).filter((r) => r.e > 1).reduce((n, r) => n + r.preimages, 0);
  const text = t('scene.description', {
    N: s.N,
    surface: surfaceName(s.inputMesh.chi),
    ramification: points === 1 ? t('scene.ramificationOne') : t('scene.ramification', { n: points }),
    connected: s.cover.components === 1 ? t('scene.connected') : t('scene.pieces', { n: s.cover.components }),
    genus: s.cover.genus === null ? '' : t('scene.genus', { g: s.cover.genus }),
  });
  const step = s.constructionStep >= 0 ? t('scene.step', { step: s.constructionStepName }) : '';
  const fiber = s.fiber ? t('scene.fiber', { n: s.fiber.count }) : '';
  return text + step + fiber;
}
