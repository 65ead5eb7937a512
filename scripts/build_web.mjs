// Builds the site's git-ignored parts that are not the wasm app, in well under a second:
// - public/vendor/lesson_libs.js: the npm libraries of scripts/web_libs.mjs bundled by esbuild
//   (an ES module for browsers and Node alike);
// - public/vendor/katex/: KaTeX's stylesheet and fonts (served from the site, no CDN);
// - public/vendor/licences/: the licence of every package shipped, listed in LICENCES.md;
// - public/lessons/: a copy of lessons/ (the lesson files are data the page fetches).
// Run by scripts/build_wasm.sh (so by serve.sh and test.sh) and by scripts/lint_lessons.mjs.
// Usage: node scripts/build_web.mjs
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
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
  if (!quiet) console.log(`build_web: public/vendor and public/lessons in ${Math.round(performance.now() - t0)} ms`);
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) await buildWeb();
