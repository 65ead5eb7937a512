#!/usr/bin/env bash
# Install whatever is missing on a Debian 12 machine (run as root), then the npm packages
# and the Dear ImGui sources. Fast (< 10 s) when nothing is missing.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

# clang-14 with libclang-rt-14-dev (ASan, UBSan and libFuzzer runtimes) for the native-asan build.
pkgs=(g++ cmake make xz-utils libgtest-dev libbenchmark-dev emscripten libeigen3-dev libglm-dev
      libtinygltf-dev nlohmann-json3-dev chromium clang-14 libclang-rt-14-dev llvm-14)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
command -v node >/dev/null || missing+=(nodejs)
command -v npm >/dev/null || missing+=(npm)
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# npm packages, locked by package-lock.json; reinstall only when the lock changed.
stamp=node_modules/.lock-stamp
if [ ! -f "$stamp" ] || ! cmp -s package-lock.json "$stamp"; then
  echo "setup: npm ci"
  npm ci --no-audit --no-fund --loglevel=error
  cp package-lock.json "$stamp"
fi

scripts/fetch_imgui.sh
