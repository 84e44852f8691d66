#!/bin/bash
# `cmake --install` into a fresh prefix, then build a program outside the
# tree against it four ways: CMake with valgus::valgus (the shared library)
# and valgus::valgus_static, pkg-config with the shared library and with
# --static. Each must print sRGB white's Lab and illuminant A's white and
# exit 0, and the shared builds must load libvalgus.so from the prefix (not
# have linked the archive); the installed valgus must run from there, and its
# man page must be installed and readable by man.
# Usage: check-install.sh BUILD_DIR SOURCE_DIR [PYTHON]
set -euo pipefail
build=$1 source=$2
# A sanitizer build's library needs the sanitizer runtime in whatever links
# it, which an outside program built the ordinary way does not have: that is
# not what this test is about. Exit 77 is ctest's "skipped" here.
if grep -Eq '^VALGUS_(SANITIZE|FUZZ):BOOL=ON' "$build/CMakeCache.txt"; then
  echo "install check skipped: sanitizer build"
  exit 77
fi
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
# (Outputs are captured first: grep -q stopping early would fail the pipe.)
uses_shared() {
  local dynamic loads
  dynamic=$(readelf -d "$1") loads=$(LD_LIBRARY_PATH="$libdir" ldd "$1")
  grep -q 'NEEDED.*libvalgus\.so' <<<"$dynamic" || { echo "$1 does not link libvalgus.so"; exit 1; }
  grep -q "libvalgus\.so.* => $libdir/" <<<"$loads" || { echo "$1 does not load $libdir/libvalgus.so"; exit 1; }
}
uses_shared "$work/build/consumer_shared"
LD_LIBRARY_PATH="$libdir" "$work/build/consumer_shared"
if grep -q 'NEEDED.*libvalgus' <<<"$(readelf -d "$work/build/consumer_static")"; then echo "consumer_static needs libvalgus.so"; exit 1; fi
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
# The Python package, imported from the install (not the build tree) by the
# interpreter it was built for (a module built with a sanitizer by other
# means than VALGUS_SANITIZE would need its runtime preloaded: not imported).
module=$(ls "$work"/prefix/lib/python3*/dist-packages/valgus/_valgus*.so 2>/dev/null | head -1 || true)
[ -n "$module" ] || { echo "the Python package is not installed under lib/python3.X/dist-packages"; exit 1; }
python=${3:-/usr/bin/python3}
if grep -q __asan_ <<<"$(nm -D --undefined-only "$module")"; then
  echo "Python import from the install skipped: sanitizer build"
else
  PYTHONPATH=$(dirname "$(dirname "$module")") "$python" -c '
import sys, numpy as np, valgus, valgus.color
assert valgus.__file__.startswith(sys.argv[1]), valgus.__file__
lab = valgus.color.convert(np.array([1.0, 1.0, 1.0]), "srgb", "lab")
assert abs(lab[0] - 100) < 1e-9 and abs(lab[1]) < 1e-9 and abs(lab[2]) < 1e-9, lab
scene = valgus.Scene({"image": {"width": 8, "height": 6, "background": [0.25, 0.5, 1.0]}})
image = valgus.render(scene)
assert image.shape == (6, 8, 3) and np.allclose(image, [0.25, 0.5, 1.0]), image[0, 0]
print("import valgus from", valgus.__file__)' "$work/prefix"
fi
echo "install check passed"
