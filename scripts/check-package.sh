#!/usr/bin/env bash
# Installs the Debian package from `make package` into a clean Debian 12
# root made with debootstrap, then runs the installed valgus there (a colour
# conversion using the compiled-in CIE tables, and a render of a mesh), its
# man page and the Python package. The .deb is installed without its
# Recommends (the -dev packages for linking), which shows that its Depends
# suffice to run it; python3-numpy and man-db are added for those checks.
# Needs root (chroot) and a reachable Debian mirror; not part of `make test`.
# Usage: scripts/check-package.sh [path/to/valgus_*.deb] [root folder]
set -euo pipefail
deb=${1:-$(ls build/valgus_*.deb | head -1)}
root=${2:-/tmp/valgus-package-root}
mirror=${DEBIAN_MIRROR:-http://deb.debian.org/debian}
[[ -f "$deb" ]] || { echo "check-package: no .deb (run make package)" >&2; exit 1; }
command -v debootstrap > /dev/null || bash "$(dirname "$0")/install-deps.sh" --package-check
if [[ ! -x "$root/usr/bin/apt" ]]; then
  rm -rf "$root"
  debootstrap --variant=minbase bookworm "$root" "$mirror"
fi
cp "$deb" "$root/tmp/"
name=$(basename "$deb")
mount --bind /proc "$root/proc"
trap 'umount "$root/proc"' EXIT
chroot "$root" apt-get update -q
chroot "$root" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "./tmp/$name" \
  python3-numpy man-db
chroot "$root" valgus --version
chroot "$root" valgus color convert --to lab rebeccapurple
chroot "$root" valgus color spectrum --help > /dev/null
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > "$root/tmp/tri.obj"
chroot "$root" sh -c 'cd /tmp && valgus render tri.obj -o tri.png && test -s tri.png'
chroot "$root" sh -c 'MANWIDTH=100 man -l /usr/share/man/man1/valgus.1 | grep -q "valgus color delta-e"'
chroot "$root" python3 -c 'import numpy as np, valgus, valgus.color
assert valgus.__file__.startswith("/usr/lib/python3/dist-packages/"), valgus.__file__
print("python:", valgus.color.convert(np.array([1.0, 1.0, 1.0]), "srgb", "lab"))'
echo "check-package: $name installs and runs in a clean Debian 12 root"
