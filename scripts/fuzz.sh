#!/usr/bin/env bash
# Runs the libFuzzer targets (tests/fuzz/README.md) for SECONDS each on their seed corpora
# (from tests/data, tests/bad_inputs and tests/fuzz/seeds), FUZZ_JOBS (default 2) at a time,
# after building them (scripts/build_asan.sh). A crash, a broken invariant, a hang (an input
# over 10 s) or an out-of-memory (over 2 GB) fails the run; the input is saved under
# build/asan/fuzz/findings/. The corpora grow in build/asan/fuzz/corpus/ and are reused.
# Prints executions, coverage and the corpus size per target. Usage:
#   scripts/fuzz.sh [SECONDS] [TARGET...]    (default 20 s, every target; FUZZ_NICE=10 to be nice)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
shift || true
all=(obj off ply_ascii ply_binary gltf glb rosy cover_map scene scene_url singularity_spec base64)
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=("${all[@]}")
scripts/build_asan.sh fuzz_targets > /dev/null
source scripts/sanitizer_env.sh
out=build/asan/fuzz
mkdir -p "$out/corpus" "$out/findings" "$out/logs"

# Which mesh files of a folder are PLY with the given format line (ascii or binary).
ply_with() { grep -las -m1 "^format $1" "${@:2}" || true; }
# base64url of a file without padding, as the page writes ?scene=.
base64url() { basenc --base64url -w0 "$1" | tr -d '='; }

seed() {
  local t=$1 dir=$out/seeds/$1 d=tests/data b=tests/bad_inputs s=tests/fuzz/seeds
  rm -rf "$dir" && mkdir -p "$dir"
  case $t in
    obj|off|gltf|glb) cp $d/*."$t" $b/"$t"_* $s/"$t"/* "$dir"/ 2>/dev/null || true ;;
    ply_ascii) cp $(ply_with ascii $d/*.ply $b/*.ply $s/ply/*) $b/ply_no_format.ply $b/ply_empty.ply "$dir"/ ;;
    ply_binary) cp $(ply_with binary $d/*.ply $b/*.ply $s/ply/*) $b/ply_no_format.ply "$dir"/ ;;
    rosy|cover_map|scene) cp $s/"$t"/* "$dir"/ ;;
    scene_url) for f in $s/scene/*; do base64url "$f" > "$dir/$(basename "$f").txt"; done ;;
    base64) for f in $s/scene/* $s/glb/*; do base64 -w0 "$f" > "$dir/$(basename "$f").b64"; done ;;
    singularity_spec)  # bytes 0-1: vertex count (little-endian), byte 2: generator count, then SPEC
      local i=0
      for spec in "0:1,5:-1" "12:1,873:-1" "" "0:1" "3:-2,4:2,7:0" "1:1,1:-1" "0:+1,-0:-1"; do
        printf '\x00\x04\x02%s' "$spec" > "$dir/spec_$i"; i=$((i + 1))
      done ;;
    *) echo "fuzz.sh: unknown target '$t' (targets: ${all[*]})" >&2; exit 2 ;;
  esac
}

run() {
  local t=$1 bin=fuzz_$1 dict=tests/fuzz/dict/$1.dict max_len=8192
  case $t in
    ply_*) bin=fuzz_ply dict=tests/fuzz/dict/ply.dict ;;
    glb) dict=tests/fuzz/dict/gltf.dict ;;
  esac
  [ -f "$dict" ] || dict=""
  case $t in obj|off|ply_*|gltf|glb) max_len=65536 ;; scene*) max_len=16384 ;; esac
  mkdir -p "$out/corpus/$t"
  nice -n "${FUZZ_NICE:-0}" "build/asan/tests/fuzz/$bin" -max_total_time="$seconds" -max_len=$max_len -timeout=10 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$out/findings/$t-" ${dict:+-dict=$dict} \
    "$out/corpus/$t" "$out/seeds/$t" > "$out/logs/$t.log" 2>&1
}

for t in "${targets[@]}"; do seed "$t"; done
running=0
for t in "${targets[@]}"; do
  if [ $running -ge "${FUZZ_JOBS:-2}" ]; then wait -n || true; running=$((running - 1)); fi
  ( run "$t" && echo ok > "$out/logs/$t.status" || echo "failed (rc $?)" > "$out/logs/$t.status" ) &
  running=$((running + 1))
done
wait

failed=0
printf '%-17s %12s %8s %8s %7s  %s\n' target executions cov ft corpus result
for t in "${targets[@]}"; do
  log=$out/logs/$t.log
  execs=$(grep -o 'stat::number_executed_units: [0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  last=$(grep -E '^#[0-9]+' "$log" | tail -1)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<< "$last"); ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<< "$last")
  result=$(cat "$out/logs/$t.status")
  printf '%-17s %12s %8s %8s %7s  %s\n' "$t" "$execs" "${cov:-?}" "${ft:-?}" "$(ls "$out/corpus/$t" | wc -l)" "$result"
  if [ "$result" != ok ]; then
    failed=1
    grep -E 'ERROR|invariant|SUMMARY|Test unit written|terminate|what\(\)' "$log" | head -8 | sed 's/^/    /'
  fi
done
exit $failed
