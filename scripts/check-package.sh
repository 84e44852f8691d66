#!/usr/bin/env bash
# Installs the Debian package from `make package` into a clean Debian 12
# root made with debootstrap, then runs the installed valgus there (a colour
# conversion using the compiled-in CIE tables, and a render of a mesh).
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
chroot "$root" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q "./tmp/$name"
chroot "$root" valgus --version
chroot "$root" valgus color convert --to lab rebeccapurple
chroot "$root" valgus color spectrum --help > /dev/null
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > "$root/tmp/tri.obj"
chroot "$root" sh -c 'cd /tmp && valgus render tri.obj -o tri.png && test -s tri.png'
echo "check-package: $name installs and runs in a clean Debian 12 root"
