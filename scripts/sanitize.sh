#!/usr/bin/env bash
# The sanitizer pass of CI (.ci/run, `make sanitize`): the whole test suite
# built with clang-14 -fsanitize=address,undefined (in build-asan, apart
# from the release build), then a short fuzz pass over every target's corpus
# (SANITIZE_FUZZ_SECONDS each, default 20). Any sanitizer report fails it.
# Prints how long each stage took (docs/robustness.md has the figures).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/sanitizer-env.sh
BUILD="${BUILD_ASAN:-build-asan}"
JOBS="${JOBS:-$(nproc)}"
start=$SECONDS
CC=clang-14 CXX=clang++-14 cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVALGUS_FUZZ=ON > /dev/null
cmake --build "$BUILD" -j "$JOBS"
built=$SECONDS
(cd "$BUILD" && ctest --output-on-failure -j "$JOBS")
tested=$SECONDS
FUZZ_SECONDS="${SANITIZE_FUZZ_SECONDS:-20}" FUZZ_NICE=0 BUILD_ASAN="$BUILD" bash scripts/fuzz.sh
echo "sanitize: build $((built - start)) s, tests $((tested - built)) s, fuzz $((SECONDS - tested)) s"
