// Builds the site's git-ignored parts that are not the wasm app, in well under a second:
// - public/vendor/lesson_libs.js: the npm libraries of scripts/web_libs.mjs bundled by esbuild
//   (an ES module for browsers and Node alike);
// - public/vendor/katex/: KaTeX's stylesheet and fonts (served from the site, no CDN);
// - public/vendor/licences/: the licence of every package shipped, listed in LICENCES.md;
// - public/lessons/: a copy of lessons/ (the lesson files are data the page fetches), and
//   step_scenes.json: every lesson file's SHA-256 and the scene JSON of each of its steps, so
//   the page can build the first step's scene while the lesson code still loads
//   (public/js/lessons/first_scene.js; a file edited after the build no longer matches);
// - public/sw.js: the service worker (scripts/service_worker.js) with the build's VERSION, a
//   hash of every other file of public/ (app.wasm included), and the list of those files, so
//   that each build has a cache of its own and a new build replaces the old one's.
// Run by scripts/build_wasm.sh (so by serve.sh and test.sh) and by scripts/lint_lessons.mjs.
// Usage: node scripts/build_web.mjs
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import crypto from 'node:crypto';
import * as esbuild from 'esbuild';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const vendor = path.join(root, 'public/vendor');

function licenceFile(dir) {
  return fs.readdirSync(dir).find((f) => /^licen[cs]e/i.test(f));
}

// Every package esbuild put into the bundle (from the metafile's inputs), plus KaTeX (fonts, CSS).
function shippedPackages(metafile) {
  const names = new Set(['katex']);
  for (const input of Object.keys(metafile.inputs)) {
    const m = input.match(/node_modules\/((?:@[^/]+\/)?[^/]+)\//);
    if (m) names.add(m[1]);
  }
  return [...names].sort();
}

function writeLicences(packages) {
  const dir = path.join(vendor, 'licences');
  fs.rmSync(dir, { recursive: true, force: true });
  fs.mkdirSync(dir, { recursive: true });
  const rows = [];
  for (const name of packages) {
    const pkgDir = path.join(root, 'node_modules', name);
    const pkg = JSON.parse(fs.readFileSync(path.join(pkgDir, 'package.json'), 'utf8'));
    const file = licenceFile(pkgDir);
    if (!file) throw new Error(`build_web: ${name} ships no licence file; cannot publish it`);
    const out = `${name.replace('/', '__')}.txt`;
    fs.copyFileSync(path.join(pkgDir, file), path.join(dir, out));
    rows.push(`| ${name} | ${pkg.version} | ${pkg.license} | [${out}](licences/${out}) |`);
  }
  fs.writeFileSync(path.join(vendor, 'LICENCES.md'),
    '# Third-party software served with this site\n\n| package | version | licence | text |\n|---|---|---|---|\n' +
    rows.join('\n') + '\n');
}

function copyKatexAssets() {
  const src = path.join(root, 'node_modules/katex/dist');
  const dst = path.join(vendor, 'katex');
  fs.rmSync(dst, { recursive: true, force: true });
  fs.mkdirSync(path.join(dst, 'fonts'), { recursive: true });
  fs.copyFileSync(path.join(src, 'katex.min.css'), path.join(dst, 'katex.min.css'));
  for (const f of fs.readdirSync(path.join(src, 'fonts'))) fs.copyFileSync(path.join(src, 'fonts', f), path.join(dst, 'fonts', f));
}

function copyLessons() {
  const dst = path.join(root, 'public/lessons');
  fs.rmSync(dst, { recursive: true, force: true });
  fs.cpSync(path.join(root, 'lessons'), dst, { recursive: true, filter: (f) => !f.endsWith('README.md') });
}

// A lesson that does not parse is left out: the page reads it as usual and shows its error.
async function writeStepScenes() {
  const dir = path.join(root, 'public/lessons');
  const at = (f) => pathToFileURL(path.join(root, f)).href;
  const { parseDocument } = await import(at('public/vendor/lesson_libs.js'));
  const { parseLesson } = await import(at('public/js/lessons/lesson_format.js'));
  const { sceneJson } = await import(at('public/js/lessons/step_scene.js'));
  const index = parseDocument(fs.readFileSync(path.join(dir, 'index.yaml'), 'utf8')).toJS() ?? {};
  const files = {};
  for (const f of fs.readdirSync(dir).filter((n) => n.endsWith('.md')).sort()) {
    const text = fs.readFileSync(path.join(dir, f), 'utf8');
    let lesson;
    try { lesson = parseLesson(text, `lessons/${f}`); } catch { continue; }
    files[f] = { sha256: crypto.createHash('sha256').update(text).digest('hex'), scenes: lesson.steps.map((st) => sceneJson(st.scene)) };
  }
  const out = { lessons: Array.isArray(index.lessons) ? index.lessons.map(String) : [], files };
  fs.writeFileSync(path.join(dir, 'step_scenes.json'), `${JSON.stringify(out)}\n`);
}

// Every file under the site folder `dir` but the worker itself, as URLs relative to its root.
function siteFiles(dir, prefix = '') {
  return fs.readdirSync(dir, { withFileTypes: true }).sort((a, b) => (a.name < b.name ? -1 : 1)).flatMap((e) => {
    const rel = prefix + e.name;
    if (e.isDirectory()) return siteFiles(path.join(dir, e.name), `${rel}/`);
    return rel === 'sw.js' ? [] : [rel];
  });
}

// Writes `site`/sw.js for the files now in `site` (public/ by default; the offline test
// rebuilds a copy of the site with it) and returns the build's VERSION.
export function writeServiceWorker(site = path.join(root, 'public')) {
  const files = siteFiles(site);
  const hash = crypto.createHash('sha256');
  for (const f of files) hash.update(`${f}\0`).update(fs.readFileSync(path.join(site, f)));
  const version = hash.digest('hex').slice(0, 16);
  const header = `// Generated by scripts/build_web.mjs from scripts/service_worker.js: do not edit.\n` +
    `const VERSION = '${version}';\nconst FILES = ${JSON.stringify(['./', ...files])};\n`;
  fs.writeFileSync(path.join(site, 'sw.js'), header + fs.readFileSync(path.join(root, 'scripts/service_worker.js'), 'utf8'));
  return version;
}

export async function buildWeb({ quiet = false } = {}) {
  const t0 = performance.now();
  fs.mkdirSync(vendor, { recursive: true });
  const result = await esbuild.build({
    entryPoints: [path.join(root, 'scripts/web_libs.mjs')],
    outfile: path.join(vendor, 'lesson_libs.js'),
    bundle: true, format: 'esm', platform: 'neutral', mainFields: ['module', 'main'],
    target: 'es2020', minify: true, legalComments: 'none', metafile: true, logLevel: 'error',
  });
  writeLicences(shippedPackages(result.metafile));
  copyKatexAssets();
  copyLessons();
  await writeStepScenes();
  const version = writeServiceWorker();  // last: it lists and hashes every other file
  if (!quiet) console.log(`build_web: public/vendor, public/lessons and public/sw.js (build ${version}) in ${Math.round(performance.now() - t0)} ms`);
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) await buildWeb();
