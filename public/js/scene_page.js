// The app page's scene controls beside the view: sample meshes, opening or dropping a mesh
// file, downloads (PNG, cover .glb/.obj, scene JSON), opening a scene file, the scene link;
// and opening the scene of a ?scene= link. Messages go to the page's message area.
const SAMPLES = [
  ['genus1_bob_small.ply', 'Bob (genus 1)'],
  ['genus0_box_khronos.gltf', 'Box (genus 0)'],
  ['genus2_eight.off', 'Eight (genus 2)'],
  ['genus1_torus.obj', 'Torus (genus 1)'],
];

function download(name, data, type) {
  const url = URL.createObjectURL(new Blob([data], { type }));
  const a = Object.assign(document.createElement('a'), { href: url, download: name });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

function button(parent, label, id, onClick) {
  const b = Object.assign(document.createElement('button'), { type: 'button', textContent: label, id });
  b.addEventListener('click', onClick);
  parent.append(b);
  return b;
}

// `controls`: build the explorer's scene controls beside the view (the lesson mode has its own).
// `firstScene`: a promise of the scene JSON to build first instead of the default scene (the
// lesson page's first step), or of null; `bcs.firstSceneOpened` then holds that JSON once it is
// shown (null when it failed and the default scene shows).
export function setupScenePage(bcs, showMessage, params, { controls = true, firstScene = null } = {}) {
  const guard = (fn) => async (...args) => {
    try { return await fn(...args); } catch (e) { showMessage(e.message); }
  };
  const openFile = guard(async (file) => bcs.loadMeshFile(file.name, new Uint8Array(await file.arrayBuffer())));
  const openSceneFile = guard(async (file) => bcs.loadSceneJson(await file.text()));

  const side = document.querySelector('.side');
  const box = Object.assign(document.createElement('section'), { id: 'scene-controls', className: 'scene-controls' });
  box.setAttribute('aria-label', 'Scene files');
  box.innerHTML = '<h2>Surface</h2>';
  const samples = document.createElement('p');
  for (const [file, label] of SAMPLES) button(samples, label, `sample-${file.split('.')[0]}`, guard(() => bcs.loadSample(file)));
  box.append(samples);
  const meshInput = Object.assign(document.createElement('input'), { type: 'file', id: 'mesh-file', accept: '.obj,.off,.ply,.gltf,.glb' });
  meshInput.addEventListener('change', () => meshInput.files[0] && openFile(meshInput.files[0]));
  const meshLabel = Object.assign(document.createElement('label'), { textContent: 'Open a mesh (OBJ, OFF, PLY, glTF) or drop it on the view: ' });
  meshLabel.append(meshInput);
  box.append(meshLabel);
  const credits = Object.assign(document.createElement('p'), { innerHTML: '<a href="samples/CREDITS.md">Sample credits</a>' });
  box.append(credits);

  const out = document.createElement('p');
  out.innerHTML = '<b>Save</b> ';
  button(out, 'PNG', 'save-png', guard(async () => {
    const url = await bcs.screenshot();
    download('bcs.png', Uint8Array.from(atob(url.split(',')[1]), (c) => c.charCodeAt(0)), 'image/png');
  }));
  button(out, 'cover .glb', 'save-glb', guard(() => download('cover.glb', bcs.coverGlb(), 'model/gltf-binary')));
  // The cover .obj as shown on screen (the layer layout's positions) by default; the exact
  // one keeps every lift at its base vertex (the topology over the base's geometry).
  const obj = button(out, 'cover .obj', 'save-obj', guard(() => download('cover.obj', bcs.coverObj('as-shown'), 'text/plain')));
  obj.title = 'The cover as shown: its layers where the view puts them';
  const exact = button(out, 'cover .obj (exact, colocated)', 'save-obj-exact',
    guard(() => download('cover_exact.obj', bcs.coverObj('exact'), 'text/plain')));
  exact.title = 'The cover with every lift at its base vertex: the exact topology over the base';
  button(out, 'scene .json', 'save-json', guard(() => download('scene.json', bcs.sceneJson(true), 'application/json')));
  button(out, 'link', 'scene-link', guard(async () => {
    const url = bcs.sceneUrl();
    history.replaceState(null, '', url);
    await navigator.clipboard?.writeText(url).catch(() => {});
    showMessage('The address bar now holds a link to this scene.', { note: true });
  }));
  box.append(out);
  const sceneInput = Object.assign(document.createElement('input'), { type: 'file', id: 'scene-file', accept: '.json' });
  sceneInput.addEventListener('change', () => sceneInput.files[0] && openSceneFile(sceneInput.files[0]));
  const sceneLabel = Object.assign(document.createElement('label'), { textContent: 'Open a scene file: ' });
  sceneLabel.append(sceneInput);
  box.append(sceneLabel);
  if (controls) side?.append(box);

  const view = document.querySelector('.viewport');
  view?.addEventListener('dragover', (e) => e.preventDefault());
  view?.addEventListener('drop', (e) => {
    e.preventDefault();
    const file = e.dataTransfer?.files?.[0];
    if (!file) return;
    if (file.name.toLowerCase().endsWith('.json')) openSceneFile(file);
    else openFile(file);
  });

  // A ?scene= value opened as the page opens its own link: a broken one is shown in the
  // message area and the scene shown is kept. Resolves with true when it opened.
  bcs.openSceneLink = async (value) => {
    try {
      await bcs.openSceneParam(value);
      return true;
    } catch (e) {
      showMessage(e.message);
      return false;
    }
  };

  // The scene is computed after the app's first frame (a surface on screen first), while
  // `ready` waits for its frames; those frames then already show it.
  bcs.sceneReady = bcs.started.then(async () => {
    if (params.get('shell') === '1') return bcs.ready;  // the bare rendering shell (no scene)
    await bcs.waitFrames(1);
    const first = firstScene ? await firstScene : null;
    let opened = false;
    if (first) {
      try { await bcs.loadSceneJson(first); opened = true; } catch { /* the app showed why (a lesson step's or a saved scene) */ }
    }
    if (!opened) bcs.showScene(true);
    bcs.firstSceneOpened = opened ? first : null;  // the lesson page need not build it again
    const shownAt = bcs.state().frames;
    const s = params.get('scene');
    if (s !== null) await bcs.openSceneLink(s);
    await bcs.ready;
    if (bcs.state().frames <= shownAt || s !== null) await bcs.waitFrames(1);
    performance.mark('bcs-scene-shown');  // for the benchmarks: the explorer's scene is drawn
  });
}
