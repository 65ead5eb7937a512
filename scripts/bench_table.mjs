#!/usr/bin/env node
// Issue 14's table in one command: runs bench/timings/pipeline_timings natively and in wasm
// (Node), and a fresh `bcs cover` process, and prints every figure side by side with the
// wasm / native ratios and the goals. Needs the native build (`pipeline_timings`, `bcs`) and,
// unless --no-wasm, the wasm build's `pipeline_timings` (bench/README.md).
//
//   node scripts/bench_table.mjs [--native DIR] [--wasm DIR] [--full] [--no-wasm]
//
// DIR: a build folder (default build/native, build/wasm); --full: 7 runs per figure instead
// of 3. Figures are medians of wall-clock times; the load average is printed first because
// figures taken while other work runs are unreliable (say "under load" when quoting them).
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, rmSync } from 'node:fs';
import { loadavg, tmpdir } from 'node:os';
import { join, resolve } from 'node:path';

const root = resolve(new URL('..', import.meta.url).pathname);
const args = process.argv.slice(2);
const option = (name, fallback) => {
  const i = args.indexOf(name);
  return i >= 0 && i + 1 < args.length ? resolve(args[i + 1]) : fallback;
};
const nativeDir = option('--native', join(root, 'build/native'));
const wasmDir = option('--wasm', join(root, 'build/wasm'));
const passes = args.includes('--full') ? [] : ['--quick'];
const withWasm = !args.includes('--no-wasm');

// Lines of pipeline_timings: "<what> faces <F>  <ms> ms wall[  <ms> ms cpu]",
// and after each scene move "cover build <ms> ms, verification <ms> ms (medians)".
function parseTimings(text) {
  const rows = new Map();
  let last = null;
  for (const line of text.split('\n')) {
    const m = /^(.+?)\s+faces\s+(\d+)\s+([\d.]+) ms wall(?:\s+([\d.]+) ms cpu)?/.exec(line);
    if (m) {
      last = m[1].trim();
      rows.set(last, { faces: Number(m[2]), wall: Number(m[3]), cpu: m[4] === undefined ? null : Number(m[4]) });
      continue;
    }
    const parts = /cover build ([\d.]+) ms, verification ([\d.]+) ms/.exec(line);
    if (parts && last) {
      rows.set(`${last} / cover build`, { faces: rows.get(last).faces, wall: Number(parts[1]), cpu: null });
      rows.set(`${last} / verification`, { faces: rows.get(last).faces, wall: Number(parts[2]), cpu: null });
    }
  }
  return rows;
}

function run(file, argv) {
  process.stderr.write(`running ${file} ${argv.join(' ')}\n`);
  return execFileSync(file, argv, { encoding: 'utf8', maxBuffer: 1 << 26, stdio: ['ignore', 'pipe', 'inherit'] });
}

const nativeProgram = join(nativeDir, 'bench/timings/pipeline_timings');
const wasmProgram = join(wasmDir, 'bench/timings/pipeline_timings.js');
const bcs = join(nativeDir, 'cli/bcs');
for (const f of [nativeProgram, bcs, ...(withWasm ? [wasmProgram] : [])])
  if (!existsSync(f)) throw new Error(`${f} is missing: build it first (bench/README.md)`);

const load = loadavg().map((x) => x.toFixed(2)).join(', ');
// --quick must come first: older builds of pipeline_timings read only their first argument.
const native = parseTimings(run(nativeProgram, [...passes, '--table']));
const wasm = withWasm ? parseTimings(run('node', ['--no-experimental-fetch', wasmProgram, ...passes, '--table'])) : new Map();

// A fresh process: its own construction and verification timings (JSON report).
const scratch = mkdtempSync(join(tmpdir(), 'bench-table-'));
let fresh = null;
try {
  const mesh = join(root, 'tests/data/genus2_eight.off');
  fresh = JSON.parse(run(bcs, ['cover', mesh, '--n', '100', '--smoothest', '--json', '--out', join(scratch, 'cover.ply')]));
} finally {
  rmSync(scratch, { recursive: true, force: true });
}

// The scene moves are named by their face counts (about 10k and 40k): the first and the second.
const sceneMoves = [...native.keys(), ...wasm.keys()].filter((k) => /^scene move.*faces$/.test(k));
const [torus10, torus40] = [...new Set(sceneMoves)];
const large = '100-fold cover of genus2_eight.off';
const table = [
  ['smoothest 4-RoSy field', 'smoothest 4-RoSy', '<= 300 ms native, <= 390 ms wasm'],
  ['prescribed 4-RoSy, first solve (factorisation)', 'prescribed first solve', ''],
  ['prescribed re-solve after moving one singularity', 're-solve after a move', ''],
  [torus10, 'scene move, N = 4', ''],
  [`${torus10} / verification`, '... of which verification', ''],
  [torus40, 'scene move, N = 4', '<= 33 ms native, <= 45 ms wasm'],
  [`${torus40} / verification`, '... of which verification', ''],
  [`${large}: construction`, '100-fold cover, construction (warm)', ''],
  [`${large}: verification`, '100-fold cover, verification', '<= 100 ns per cover triangle native'],
];

const ms = (x) => (x === undefined || x === null ? '-' : x.toFixed(x < 10 ? 2 : 1));
const lines = [
  `load average ${load} (figures under load are unreliable)`,
  '',
  '| what | faces | native ms | native cpu ms | wasm ms | wasm / native | goal |',
  '|---|---|---|---|---|---|---|',
];
for (const [key, label, goal] of table) {
  const n = native.get(key), w = wasm.get(key);
  const faces = (n ?? w)?.faces;
  const ratio = n && w ? (w.wall / n.wall).toFixed(2) : '-';
  lines.push(`| ${label} | ${faces ?? '-'} | ${ms(n?.wall)} | ${ms(n?.cpu)} | ${ms(w?.wall)} | ${ratio} | ${goal} |`);
}
const per = (row) => (row ? `${((1e6 * row.wall) / row.faces).toFixed(0)} ns` : '-');
lines.push(`| ... verification per cover triangle | | ${per(native.get(`${large}: verification`))} | | ${per(wasm.get(`${large}: verification`))} | | <= 100 ns native |`);
if (fresh) {
  const warm = native.get(`${large}: construction`);
  const c = fresh.timings_ms.construction;
  lines.push(`| fresh \`bcs cover\` process, construction | ${fresh.cover_faces} | ${ms(c)} | | | ${warm ? `${(c / warm.wall).toFixed(2)} x warm` : '-'} | within 2x of warm |`);
  lines.push(`| fresh \`bcs cover\` process, verification | ${fresh.cover_faces} | ${ms(fresh.timings_ms.verification)} | | | | |`);
}
console.log(lines.join('\n'));
