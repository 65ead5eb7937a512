#!/usr/bin/env bash
# Runs the native test suites (labels fast and slow, the `bcs` tool they call included) built
# with AddressSanitizer + UBSan by scripts/build_asan.sh; a sanitizer report fails its test.
# Extra arguments go to ctest (e.g. -L fast, -R BadInput).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/sanitizer_env.sh
ctest --test-dir build/asan --output-on-failure -j2 --timeout 3600 "$@"
