#!/usr/bin/env bash
# Print the gzip size of what a browser downloads (budget: 1.5 MB gzip for the whole app).
set -euo pipefail
cd "$(dirname "$0")/../public"
total=0
printf '%-34s %10s %10s\n' file bytes gzip
while IFS= read -r f; do
  raw=$(stat -c %s "$f"); gz=$(gzip -9 -c "$f" | wc -c); total=$((total + gz))
  printf '%-34s %10d %10d\n' "$f" "$raw" "$gz"
done < <(find . -type f \( -name '*.js' -o -name '*.wasm' -o -name '*.html' -o -name '*.css' -o -name '*.woff2' \) \
           ! -path './samples/*' | sort)
awk -v t="$total" 'BEGIN { printf "total download (gzip): %d bytes = %.2f MB (budget 1.50 MB)\n", t, t / 1e6 }'
