#!/bin/bash
# `cmake --install` into a fresh prefix, then build a program outside the
# tree against it three ways: CMake with valgus::valgus (shared) and
# valgus::valgus_static, and pkg-config (--static, which works whether or not
# libvalgus.so was built). Each must print sRGB white's Lab and
# illuminant A's white and exit 0; the installed valgus must run from there.
# Usage: check-install.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1 source=$2
work=$(mktemp -d /tmp/valgus-install-XXXXXX)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > /dev/null
cp "$source/tests/install/consumer.cpp" "$source/tests/install/CMakeLists.txt" "$work/"
cmake -S "$work" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$work/build" -j 2 > /dev/null
LD_LIBRARY_PATH="$work/prefix/lib" "$work/build/consumer_shared"
"$work/build/consumer_static"
export PKG_CONFIG_PATH="$work/prefix/lib/pkgconfig"
# shellcheck disable=SC2046
# CXX, CXXFLAGS and LDFLAGS: the sanitizer build's (CMakeLists.txt), which
# the consumer must share to link its instrumented library; CMake reads them too.
# shellcheck disable=SC2086
${CXX:-c++} -std=c++20 -O1 ${CXXFLAGS:-} "$work/consumer.cpp" -o "$work/consumer_pc" $(pkg-config --static --cflags --libs valgus) ${LDFLAGS:-}
LD_LIBRARY_PATH="$work/prefix/lib" "$work/consumer_pc"
# The installed command finds its library through its RPATH, and its tables inside it.
cd "$work" && "$work/prefix/bin/valgus" color convert --to lab white
echo "install check passed"
