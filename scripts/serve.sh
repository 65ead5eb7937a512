#!/usr/bin/env bash
# Quick start 1: install what is missing, build the app, serve public/ on 127.0.0.1.
# Usage: scripts/serve.sh [PORT]   (default 8080; Ctrl-C stops the server)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build_wasm.sh
port="${1:-8080}"
echo "Serving http://127.0.0.1:$port/  (Ctrl-C stops)"
exec node scripts/static_server.mjs public "$port"
