// Runs the core's GoogleTest suites compiled to wasm (tests/wasm/CMakeLists.txt) in Node.
// Usage: node tests/wasm/run_core_tests.mjs [--gtest_filter=...]
// Exits with gtest's status (non-zero when a test fails or the program is missing).
// Node 20's global fetch breaks Emscripten 3.1.6's wasm loading from a file path, hence
// --no-experimental-fetch.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const program = path.join(root, 'build/wasm/tests/wasm/core_tests_wasm.js');
if (!fs.existsSync(program)) {
  console.error(`run_core_tests: ${program} is missing: build the wasm preset first (scripts/build_wasm.sh)`);
  process.exit(2);
}
const started = Date.now();
const run = spawnSync(process.execPath, ['--no-experimental-fetch', program, '--gtest_brief=1', ...process.argv.slice(2)],
                      { cwd: root, stdio: 'inherit' });
const seconds = ((Date.now() - started) / 1000).toFixed(1);
if (run.error) {
  console.error(`run_core_tests: cannot start node: ${run.error.message}`);
  process.exit(2);
}
const status = run.status ?? 1;
console.log(`wasm core tests: ${status === 0 ? 'passed' : 'FAILED'} in ${seconds} s (exit status ${status})`);
process.exit(status);
