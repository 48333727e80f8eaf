#!/usr/bin/env bash
# The fresh-machine figure of issue 16: `time scripts/reproduce.sh` in a new clone on a Debian 12
# that has none of the packages, here a minimal debootstrap chroot on this machine (root, network
# to Debian's archive). Prints reproduce.sh's own lines: packages ready, tools built, done.
#   bench/fresh-machine.sh [WORK_DIR]     (default /tmp/ccvfh-fresh; removed afterwards unless KEEP=1)
# The clone is of this repository's HEAD; SCALE and the other reproduce.sh settings pass through.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
work=${1:-/tmp/ccvfh-fresh}
root=$work/root
[[ $(id -u) -eq 0 ]] || { echo "fresh-machine: needs root (debootstrap, chroot, mount)" >&2; exit 2; }
command -v debootstrap >/dev/null || apt-get install -y -qq debootstrap >/dev/null
[[ ! -e $work ]] || { echo "fresh-machine: $work exists; remove it or name another folder" >&2; exit 2; }
mkdir -p "$work"
cleanup() {
  umount -R "$root/proc" "$root/sys" "$root/dev" 2>/dev/null || true
  [[ ${KEEP:-0} == 1 ]] || rm -rf "$work"
}
trap cleanup EXIT
debootstrap --variant=minbase --include=ca-certificates,git,sudo bookworm "$root" http://deb.debian.org/debian \
  > "$work/debootstrap.log" 2>&1 || { echo "fresh-machine: debootstrap failed, see $work/debootstrap.log" >&2; KEEP=1; exit 1; }
# The archive as this machine sees it (updates and security included), and its name resolution.
[[ -f /etc/apt/sources.list.d/debian.sources ]] && cp /etc/apt/sources.list.d/debian.sources "$root/etc/apt/sources.list.d/" &&
  : > "$root/etc/apt/sources.list"
cp /etc/resolv.conf "$root/etc/resolv.conf"
mount -t proc proc "$root/proc"
mount --rbind /sys "$root/sys"
mount --rbind /dev "$root/dev"
git clone -q "$repo" "$root/work/ccvfh"
chroot "$root" /usr/bin/env -i HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin SCALE="${SCALE:-}" \
  /bin/bash -c 'cd /work/ccvfh && time scripts/reproduce.sh' 2>&1 | grep --line-buffered -E '^reproduce:|^real'
