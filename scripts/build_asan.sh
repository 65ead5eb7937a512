#!/usr/bin/env bash
# Configure and build the native-asan preset (clang 14, AddressSanitizer + UBSan, every report
# fatal): the test suites and `bcs` it runs, and the libFuzzer targets. Usage:
#   scripts/build_asan.sh [TARGET...]     (default: core_tests core_slow_tests bcs fuzz_targets)
set -euo pipefail
cd "$(dirname "$0")/.."
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(core_tests core_slow_tests bcs fuzz_targets)
mkdir -p build
cmake --preset native-asan > build/asan-configure.log 2>&1 || { cat build/asan-configure.log; exit 1; }
cmake --build --preset native-asan --target "${targets[@]}"
