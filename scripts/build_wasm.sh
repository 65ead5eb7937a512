#!/usr/bin/env bash
# Configure and build the wasm preset with Debian's Emscripten: public/app.js + app.wasm; then
# the site's other build outputs (public/vendor/ libraries, fonts, licences; public/lessons/).
set -euo pipefail
cd "$(dirname "$0")/.."
export NODE_PATH=/usr/share/nodejs   # Debian's emscripten needs it to find acorn
mkdir -p build
emcmake cmake --preset wasm > build/wasm-configure.log 2>&1 || { cat build/wasm-configure.log; exit 1; }
cmake --build --preset wasm
scripts/report_size.sh
node scripts/build_web.mjs
