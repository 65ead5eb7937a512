#!/usr/bin/env bash
# Configure and build the native preset: core, the `bcs` tool, tests, benchmarks.
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p build   # for the configure log, on a clean clone
cmake --preset native > build/native-configure.log 2>&1 || { cat build/native-configure.log; exit 1; }
cmake --build --preset native
