#!/usr/bin/env bash
# `make fuzz`: builds the libFuzzer targets (clang-14, AddressSanitizer +
# UBSan, in build-asan) and runs each for FUZZ_SECONDS (default 60) over its
# corpus: seeds from examples/, tests/data/ and fuzz/seeds/, plus what
# earlier runs found (kept in build-asan/fuzz-corpus). Fails on any crash,
# sanitizer report, input slower than 1 s or bigger than 1 GiB of memory.
# FUZZ_RUNS=N stops each target after N executions instead (FUZZ_SECONDS
# stays a bound); FUZZ_MAX_LEN caps the input size (default: libFuzzer's,
# the largest seed). Usage: scripts/fuzz.sh [target ...]   (default: all)
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/sanitizer-env.sh
BUILD="${BUILD_ASAN:-build-asan}"
SECONDS_EACH="${FUZZ_SECONDS:-60}"
ALL=(scene_json ply obj stl gltf spectrum_csv color_convert texture)
TARGETS=("$@")
[ $# -eq 0 ] && TARGETS=("${ALL[@]}")

if [ ! -f "$BUILD/CMakeCache.txt" ]; then
  CC=clang-14 CXX=clang++-14 cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVALGUS_FUZZ=ON > /dev/null
fi
cmake --build "$BUILD" -j "${JOBS:-$(nproc)}" --target $(printf 'fuzz_%s ' "${TARGETS[@]}") > /dev/null

seeds_of() {
  case "$1" in
    scene_json) ls examples/*.json tests/data/*.json ;;
    ply) ls tests/data/cli/square.ply ;;
    obj) ls examples/meshes/sphere.obj tests/data/cli/square.obj ;;
    stl) ls tests/data/cli/square.stl ;;
    gltf) ls tests/data/cli/square.glb tests/data/gltf/Box/Box.gltf ;;
    spectrum_csv) ls data/spectra/cie_illuminant_A_1nm.csv data/spectra/cie_daylight_components_S0_S1_S2_5nm.csv ;;
    color_convert | texture) ;;
  esac
  ls fuzz/seeds/"$1"/* 2> /dev/null || true
}

printf '%-14s %12s %8s %8s %8s\n' target executions exec/s cov ft
status=0
for t in "${TARGETS[@]}"; do
  corpus="$BUILD/fuzz-corpus/$t"
  mkdir -p "$corpus" "$BUILD/fuzz-artifacts"
  for s in $(seeds_of "$t"); do cp -n "$s" "$corpus/seed-$(basename "$s")"; done
  runs=()
  [ -n "${FUZZ_RUNS:-}" ] && runs=(-runs="$FUZZ_RUNS")
  [ -n "${FUZZ_MAX_LEN:-}" ] && runs+=(-max_len="$FUZZ_MAX_LEN")
  dict=()
  [ -f "fuzz/dict/$t.dict" ] && dict=(-dict="fuzz/dict/$t.dict")
  log="$BUILD/fuzz-$t.log"
  if ! nice -n "${FUZZ_NICE:-10}" "$BUILD/fuzz/fuzz_$t" "$corpus" "${dict[@]}" "${runs[@]}" -max_total_time="$SECONDS_EACH" \
      -timeout=1 -rss_limit_mb=1024 -malloc_limit_mb=1024 -print_final_stats=1 -close_fd_mask=1 \
      -artifact_prefix="$BUILD/fuzz-artifacts/$t-" > "$log" 2>&1; then
    echo "fuzz_$t FAILED (log: $log):"
    grep -E "ERROR|SUMMARY|Test unit written" "$log" | head -5
    status=1
  fi
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log")
  cov=$(grep -oE 'cov: [0-9]+' "$log" | tail -1 | cut -d' ' -f2)
  ft=$(grep -oE 'ft: [0-9]+' "$log" | tail -1 | cut -d' ' -f2)
  printf '%-14s %12s %8s %8s %8s\n' "$t" "${execs:-?}" "${rate:-?}" "${cov:-?}" "${ft:-?}"
done
exit $status
