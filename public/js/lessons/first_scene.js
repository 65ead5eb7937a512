// Which step the lesson page opens first, and that step's scene JSON from the build's
// public/lessons/step_scenes.json (scripts/build_web.mjs), read without the lesson code or its
// libraries: the app builds the scene while they load, instead of waiting for them (main.js).
// The scene is only taken from a lesson file whose SHA-256 is still the one the build read;
// an edited file, a preview, an assignment, a browser without Web Crypto give null, and the
// lesson page gives the scene once it has read the file. A wrong guess costs one more build,
// never a wrong scene: the lesson page compares what the app shows with its own step scene
// (apply_scene.js) and builds that when they differ.
import { createProgressStore } from './progress_store.js';

const lessonsUrl = new URL('../../lessons/', import.meta.url);

// The #lesson=ID&step=N of the address (N from 1), as {lesson, step from 0}, or null.
export function deepLink() {
  const h = new URLSearchParams(location.hash.slice(1));
  const lesson = h.get('lesson');
  if (!lesson) return null;
  const n = Number.parseInt(h.get('step') ?? '1', 10);
  return { lesson, step: Number.isInteger(n) && n >= 1 ? n - 1 : 0 };
}

async function sha256(text) {
  const digest = await crypto.subtle.digest('SHA-256', new TextEncoder().encode(text));
  return [...new Uint8Array(digest)].map((b) => b.toString(16).padStart(2, '0')).join('');
}

async function fetchOk(url) {
  const res = await fetch(url);
  if (!res.ok) throw new Error(`HTTP ${res.status}`);
  return res;
}

// Resolves with the scene JSON, or null; never rejects.
export async function guessFirstScene(params, base = lessonsUrl) {
  try {
    if (params.has('preview') || params.has('lessons') || !globalThis.crypto?.subtle) return null;
    const built = await (await fetchOk(new URL('step_scenes.json', base))).json();
    const open = deepLink() ?? createProgressStore().last ?? { lesson: built.lessons[0], step: 0 };
    const lang = params.get('lang') ?? 'en';
    const file = [`${open.lesson}.${lang}.md`, `${open.lesson}.en.md`].find((f) => built.files[f]);
    const scene = file && built.files[file].scenes[open.step];
    if (!scene) return null;
    const text = await (await fetchOk(new URL(file, base))).text();
    return (await sha256(text)) === built.files[file].sha256 ? scene : null;
  } catch {
    return null;
  }
}
