#!/usr/bin/env bash
# Fetches the Washington RGB-D Scenes v1 archive, checks it and unpacks it (Makefile.datasets
# wrgbd-scenes).  scripts/fetch-scenes-archive.sh URL_OR_PATH BYTES SHA256 DEST_DIR
# BYTES and SHA256 may be "-" when unknown (then the archive is only checked for being a
# readable tar). DEST_DIR/rgbd-scenes/<place>/<place>_<n>/ receives the frames.
set -euo pipefail
src=$1 bytes=$2 sha=$3 dest=$4
source "$(dirname "$0")/lib/fetch.sh"
tarball="$dest/downloads/$(basename "$src")"
fetch_checked "$src" "$bytes" "$sha" "$tarball" fetch-scenes-archive
work=$(mktemp -d "$dest/.unpack.XXXXXX")
trap 'rm -rf "$work"' EXIT
tar -xf "$tarball" -C "$work"
# The release holds rgbd-scenes/<place>/...; accept the places at the top as well.
root=$(find "$work" -maxdepth 2 -type d -name rgbd-scenes | head -1)
[[ -n "$root" ]] || root=$work
ls "$root"/*/*.mat >/dev/null 2>&1 || { echo "fetch-scenes-archive: $tarball: no <place>/<place>_<n>.mat label files inside" >&2; exit 2; }
rm -rf "$dest/rgbd-scenes"
mv "$root" "$dest/rgbd-scenes"
echo "fetch-scenes-archive: $(ls "$dest"/rgbd-scenes/*/*.mat | wc -l) videos in $dest/rgbd-scenes" >&2
