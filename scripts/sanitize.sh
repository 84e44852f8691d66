#!/usr/bin/env bash
# The sanitizer pass of CI (.ci/run): the whole test suite built with
# clang-14 -fsanitize=address,undefined (in build-asan, apart from the
# release build), then a short fuzz pass over every target's corpus
# (SANITIZE_FUZZ_SECONDS each, default 20). Any sanitizer report fails it.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/sanitizer-env.sh
BUILD="${BUILD_ASAN:-build-asan}"
JOBS="${JOBS:-$(nproc)}"
CC=clang-14 CXX=clang++-14 cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVALGUS_FUZZ=ON > /dev/null
cmake --build "$BUILD" -j "$JOBS"
(cd "$BUILD" && ctest --output-on-failure -j "$JOBS")
FUZZ_SECONDS="${SANITIZE_FUZZ_SECONDS:-20}" FUZZ_NICE=0 BUILD_ASAN="$BUILD" bash scripts/fuzz.sh
