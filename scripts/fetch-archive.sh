#!/usr/bin/env bash
# Fetches one dataset archive, checks it, unpacks it into the Washington layout. Used by
# Makefile.datasets, one call per instance (so `make -j` fetches in parallel and a finished
# instance is never fetched again).
#   scripts/fetch-archive.sh URL_OR_PATH BYTES SHA256 CATEGORY INSTANCE DEST_DIR
# URL_OR_PATH: http(s):// or file:// URL, or a local file path (a mirror folder). BYTES and SHA256
# may be "-" when unknown; then the archive is only checked for being a readable tar.
# DEST_DIR/rgbd-dataset/CATEGORY/INSTANCE/ receives the .pcd files.
set -euo pipefail
src=$1 bytes=$2 sha=$3 category=$4 instance=$5 dest=$6
source "$(dirname "$0")/lib/fetch.sh"
tarball="$dest/downloads/$instance.tar"
fetch_checked "$src" "$bytes" "$sha" "$tarball" fetch-archive

# The release's tars hold <instance>/<files>; be lenient about extra leading folders
# (rgbd-dataset/<category>/<instance>/...) so that hand-made mirrors work as well.
work=$(mktemp -d "$dest/.unpack.XXXXXX")
trap 'rm -rf "$work"' EXIT
tar -xf "$tarball" -C "$work"
target="$dest/rgbd-dataset/$category/$instance"
staging="$dest/rgbd-dataset/$category/.$instance.staging"
rm -rf "$staging"
mkdir -p "$staging"
found=0
while IFS= read -r -d '' f; do
  name=$(basename "$f")
  [[ "$name" == "${instance}_"*.pcd ]] || continue
  mv "$f" "$staging/$name"
  found=$((found + 1))
done < <(find "$work" -type f -name '*.pcd' -print0)
[[ $found -gt 0 ]] || { rm -rf "$staging"; echo "fetch-archive: $tarball: no ${instance}_*.pcd clouds inside" >&2; exit 2; }
rm -rf "$target"
mv "$staging" "$target"
echo "fetch-archive: $instance: $found clouds" >&2
