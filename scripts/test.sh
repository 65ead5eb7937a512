#!/usr/bin/env bash
# Quick start 2: install what is missing, build native + wasm, run every test:
# native GoogleTest suites (fast and `slow` labels), the wasm core tests in Node, the lesson
# format tests, their seeded mutations and checks, the browser tests in headless Chromium, then
# the fast native suite again under ASan + UBSan (clang 14) and every fuzz target for 20 s
# (tests/fuzz/README.md). Exits non-zero when any test fails.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build_native.sh
ctest --preset native -j2 --timeout 1800
scripts/build_wasm.sh
node tests/wasm/run_core_tests.mjs
node --test tests/lessons/*.test.mjs
node scripts/lint_lessons.mjs
# Test files, not a folder: which files a folder stands for differs between Node releases.
node --test --test-concurrency=1 tests/browser/*.test.mjs
scripts/build_asan.sh core_tests bcs fuzz_targets  # not core_slow_tests: its label runs on request (below)
scripts/test_asan.sh -L fast  # the slow label under the sanitizers: scripts/test_asan.sh -L slow (README)
scripts/fuzz.sh 20
