#!/usr/bin/env bash
# Installs every Debian 12 package valgus needs to build, test and benchmark.
# Idempotent: packages already present are skipped, so `make` stays quick.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libglm-dev libassimp-dev nlohmann-json3-dev libcli11-dev
  libpng-dev libopenexr-dev libtbb-dev
  libgtest-dev libgmock-dev libbenchmark-dev libhwy-dev
  libfreetype-dev fonts-dejavu-core
  # rays and BVHs (src/trace), texture decoding, the viewer and its tests
  libembree-dev libstb-dev libjpeg62-turbo-dev libsdl2-dev xvfb xdotool
  # the Python module and its tests
  pybind11-dev python3-dev python3-numpy python3-pytest
  # fuzzing and the sanitizer build (make fuzz, .ci/run)
  clang-14 libfuzzer-14-dev libclang-rt-14-dev
  # make package (CPack's DEB generator runs dpkg-shlibdeps)
  dpkg-dev
  # the install test formats the installed man page with man -l
  man-db
)
if [[ "${1:-}" == "--package-check" ]]; then
  # scripts/check-package.sh: a clean Debian 12 root to install the .deb in.
  packages+=(debootstrap)
fi
if [[ "${1:-}" == "--bench" ]]; then
  # The llvmpipe reference renderer and the plots of docs/performance.md.
  packages+=(libegl-dev libgles-dev libgl-dev libgl1-mesa-dri libgbm-dev gnuplot-nox povray)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

echo "install-deps: installing ${missing[*]}"
SUDO=""
[[ $(id -u) -ne 0 ]] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
