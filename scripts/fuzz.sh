#!/usr/bin/env bash
# Runs the libFuzzer targets (tests/fuzz/README.md) for SECONDS each on their seed corpora
# (made from tests/data and tests/bad_inputs; the scenes of tests/fuzz/seeds/scene), FUZZ_JOBS
# (default 2) at a time, after building them (scripts/build_asan.sh). A crash, a broken
# invariant, a hang (an input over 10 s) or an out-of-memory (over 2 GB) fails the run; the
# input is saved under build/asan/fuzz/findings/. The corpora grow in build/asan/fuzz/corpus/
# and are reused. Prints executions, coverage and the corpus size per target. Usage:
#   scripts/fuzz.sh [SECONDS] [TARGET...]    (default 20 s, every target)
# FUZZ_NICE=19 runs them politely, FUZZ_KEEP_GOING=1 goes on after a finding, FUZZ_OUT=DIR
# puts corpora, findings and logs elsewhere, FUZZ_BIN=DIR runs built targets copied there.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
shift || true
all=(obj off ply gltf glb rosy cover_map scene scene_url singularity_spec base64)
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=("${all[@]}")
# FUZZ_BIN: a folder of already built targets (and bcs) to run instead of building them.
bin=${FUZZ_BIN:-build/asan/tests/fuzz}
bcs=${FUZZ_BIN:+$FUZZ_BIN/bcs}
bcs=${bcs:-build/asan/cli/bcs}
[ -n "${FUZZ_BIN:-}" ] || scripts/build_asan.sh fuzz_targets bcs > /dev/null
source scripts/sanitizer_env.sh
out=${FUZZ_OUT:-build/asan/fuzz}
mkdir -p "$out/corpus" "$out/findings" "$out/logs"

# base64url of a file without padding, as the page writes ?scene=.
base64url() { basenc --base64url -w0 "$1" | tr -d '='; }

# Seeds the formats tests/data and tests/bad_inputs do not hold, written by `bcs` from the
# small meshes of tests/data: binary PLY and GLB meshes, .rosy fields and cover maps.
made_seeds() {
  local dir=$out/seeds/made d=tests/data
  [ -f "$dir/done" ] && return
  rm -rf "$dir" && mkdir -p "$dir"
  for n in 1 2 3 4; do "$bcs" field $d/genus0_tet.obj --n $n --smoothest --out "$dir/tet_n$n.rosy" > /dev/null; done
  "$bcs" field $d/genus1_bob_small.ply --n 4 --smoothest --out "$dir/bob_n4.rosy" > /dev/null
  "$bcs" field $d/genus0_tet.obj --n 2 --singularities 0:1,1:1,2:1,3:1 --out "$dir/tet_prescribed_n2.rosy" > /dev/null
  "$bcs" cover $d/genus0_tet.obj --n 2 --smoothest --out "$dir/tet_n2_cover.glb" --map "$dir/tet_n2.map" \
    --base-out "$dir/tet_n2_base.ply" --field-out "$dir/tet_n2_base.rosy" > /dev/null
  "$bcs" cover $d/genus0_tet.obj --n 3 --smoothest --out "$dir/tet_n3_cover.ply" --map "$dir/tet_n3.map" > /dev/null
  "$bcs" cover $d/genus0_box_khronos.gltf --n 4 --smoothest --out "$dir/box_n4_cover.glb" --map "$dir/box_n4.map" \
    --base-out "$dir/box_n4_base.glb" > /dev/null
  touch "$dir/done"
}

# The seed corpus of a target: files of tests/data and tests/bad_inputs by extension, those
# made from them above, and for the scene targets the scenes of tests/fuzz/seeds/scene.
seed() {
  local t=$1 dir=$out/seeds/$1 d=tests/data b=tests/bad_inputs m=$out/seeds/made s=tests/fuzz/seeds/scene
  rm -rf "$dir" && mkdir -p "$dir"
  case $t in
    obj|off|ply|gltf|glb) cp $d/*."$t" $b/*."$t" $m/*."$t" "$dir"/ 2>/dev/null || true ;;
    rosy) cp $m/*.rosy "$dir"/ ;;
    cover_map) cp $m/*.map "$dir"/ ;;
    scene) cp $s/* "$dir"/ ;;
    scene_url) for f in $s/*; do base64url "$f" > "$dir/$(basename "$f").txt"; done ;;
    base64) for f in $s/* $m/*.glb $m/*.rosy; do base64 -w0 "$f" > "$dir/$(basename "$f").b64"; done ;;
    singularity_spec)  # bytes 0-1: vertex count (little-endian), byte 2: generator count, then SPEC
      local i=0
      for spec in "0:1,5:-1" "12:1,873:-1" "" "0:1" "3:-2,4:2,7:0" "1:1,1:-1" "0:+1,-0:-1"; do
        printf '\x00\x04\x02%s' "$spec" > "$dir/spec_$i"; i=$((i + 1))
      done ;;
    *) echo "fuzz.sh: unknown target '$t' (targets: ${all[*]})" >&2; exit 2 ;;
  esac
}

run() {
  local t=$1 dict=tests/fuzz/dict/$1.dict max_len=8192 keep=()
  [ $t = glb ] && dict=tests/fuzz/dict/gltf.dict
  [ -f "$dict" ] || dict=""
  case $t in obj|off|ply|gltf|glb) max_len=65536 ;; scene*) max_len=16384 ;; esac
  # FUZZ_KEEP_GOING=1: one child process at a time that is restarted after a finding, so that
  # a long run reports every finding instead of stopping at the first.
  [ -n "${FUZZ_KEEP_GOING:-}" ] && keep=(-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)
  mkdir -p "$out/corpus/$t"
  rm -f "$out/findings/$t-"*
  nice -n "${FUZZ_NICE:-0}" "$bin/fuzz_$t" -max_total_time="$seconds" -max_len=$max_len -timeout=10 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$out/findings/$t-" ${dict:+-dict=$dict} "${keep[@]}" \
    "$out/corpus/$t" "$out/seeds/$t" > "$out/logs/$t.log" 2>&1 || return 1
  ! ls "$out/findings/$t-"* > /dev/null 2>&1
}

made_seeds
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
  last=$(grep -E '^#[0-9]+' "$log" | tail -1)
  execs=$(grep -o 'stat::number_executed_units: [0-9]*' "$log" | grep -o '[0-9]*$' || sed -n 's/^#\([0-9]*\).*/\1/p' <<< "$last")
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<< "$last"); ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<< "$last")
  result=$(cat "$out/logs/$t.status")
  printf '%-17s %12s %8s %8s %7s  %s\n' "$t" "$execs" "${cov:-?}" "${ft:-?}" "$(ls "$out/corpus/$t" | wc -l)" "$result"
  if [ "$result" != ok ]; then
    failed=1
    grep -E 'ERROR|invariant|SUMMARY|Test unit written|terminate|what\(\)' "$log" | head -8 | sed 's/^/    /'
    ls "$out/findings/$t-"* 2>/dev/null | sed 's/^/    finding: /'
  fi
done
exit $failed
