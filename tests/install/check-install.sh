#!/bin/bash
# `cmake --install` into a fresh prefix, then build a program outside the
# tree against it four ways: CMake with valgus::valgus (the shared library)
# and valgus::valgus_static, pkg-config with the shared library and with
# --static. Each must print sRGB white's Lab and illuminant A's white and
# exit 0, and the shared builds must load libvalgus.so from the prefix (not
# have linked the archive); the installed valgus must run from there, and its
# man page must be installed and readable by man.
# Usage: check-install.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1 source=$2
work=$(mktemp -d /tmp/valgus-install-XXXXXX)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > /dev/null
cp "$source/tests/install/consumer.cpp" "$source/tests/install/CMakeLists.txt" "$work/"
cmake -S "$work" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$work/build" -j 2 > /dev/null
lib=$(ls "$work"/prefix/lib*/libvalgus.so.* 2>/dev/null | head -1 || true)
if [ -z "$lib" ]; then echo "no libvalgus.so installed (configure with -DVALGUS_SHARED=ON, the default)"; exit 1; fi
libdir=$(dirname "$lib")
# The program needs libvalgus.so.N and resolves it to the installed file.
uses_shared() {
  readelf -d "$1" | grep -q 'NEEDED.*libvalgus\.so' || { echo "$1 does not link libvalgus.so"; exit 1; }
  LD_LIBRARY_PATH="$libdir" ldd "$1" | grep -q "libvalgus\.so.* => $libdir/" || { echo "$1 does not load $libdir/libvalgus.so"; exit 1; }
}
uses_shared "$work/build/consumer_shared"
LD_LIBRARY_PATH="$libdir" "$work/build/consumer_shared"
if readelf -d "$work/build/consumer_static" | grep -q 'NEEDED.*libvalgus'; then echo "consumer_static needs libvalgus.so"; exit 1; fi
"$work/build/consumer_static"
export PKG_CONFIG_PATH="$libdir/pkgconfig"
# shellcheck disable=SC2046
c++ -std=c++20 -O1 "$work/consumer.cpp" -o "$work/consumer_pc_shared" $(pkg-config --cflags --libs valgus)
uses_shared "$work/consumer_pc_shared"
LD_LIBRARY_PATH="$libdir" "$work/consumer_pc_shared"
# shellcheck disable=SC2046
c++ -std=c++20 -O1 "$work/consumer.cpp" -o "$work/consumer_pc" -Wl,-Bstatic -L"$libdir" -lvalgus -Wl,-Bdynamic \
  $(pkg-config --static --cflags --libs valgus | sed 's/-lvalgus//')
"$work/consumer_pc"
# The installed command finds its library through its RPATH, and its tables inside it.
cd "$work" && "$work/prefix/bin/valgus" color convert --to lab white
# The man page: installed, formats without a warning, and lists a
# subcommand's options (generated from --help).
page="$work/prefix/share/man/man1/valgus.1"
[ -f "$page" ] || { echo "no man page at $page"; exit 1; }
text=$(MANWIDTH=120 man -l "$page" 2>"$work/man.err")
[ ! -s "$work/man.err" ] || { echo "man warns:"; cat "$work/man.err"; exit 1; }
for want in "valgus color delta-e" "--crease" "--screenshot" "--kl" "EXIT STATUS"; do
  grep -qF -- "$want" <<<"$text" || { echo "man page lacks $want"; exit 1; }
done
echo "install check passed"
