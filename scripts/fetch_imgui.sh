#!/usr/bin/env bash
# Fetch Dear ImGui 1.86 sources from Debian's *source* package into build/_deps/imgui
# without touching the system's apt configuration: the system's own sources entry is
# reused as a deb-src entry in a private folder (see README "Building by hand").
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
d="$root/build/_deps/imgui"
if [ -f "$d/src/imgui.cpp" ]; then exit 0; fi
mkdir -p "$d/parts" "$d/lists/partial"
src=""
for f in /etc/apt/sources.list.d/*.sources; do
  [ -f "$f" ] && grep -q '^Types: deb$' "$f" && src="$f" && break
done
if [ -n "$src" ]; then
  sed 's/^Types: deb$/Types: deb-src/' "$src" > "$d/parts/src.sources"
elif [ -f /etc/apt/sources.list ]; then
  grep -E '^deb ' /etc/apt/sources.list | sed 's/^deb /deb-src /' > "$d/parts/src.list"
else
  echo "fetch_imgui: no apt sources entry found to derive a deb-src entry from" >&2; exit 1
fi
O=(-o Dir::Etc::SourceList=/dev/null -o "Dir::Etc::SourceParts=$d/parts" -o "Dir::State::Lists=$d/lists")
apt-get "${O[@]}" -qq update
(cd "$d" && apt-get "${O[@]}" -qq source --download-only imgui)
tarball=$(ls "$d"/imgui_*.orig.tar.* | head -1)
rm -rf "$d/extract" && mkdir -p "$d/extract"
tar -C "$d/extract" -xf "$tarball"
top=$(ls -d "$d"/extract/*/ | head -1)
rm -rf "$d/src" && mv "$top" "$d/src"
test -f "$d/src/imgui.cpp"
echo "Dear ImGui sources in $d/src"
