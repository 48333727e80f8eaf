#!/usr/bin/env bash
# Fetches one dataset archive, checks it, unpacks it into the Washington layout. Used by
# Makefile.datasets, one call per instance (so `make -j` fetches in parallel and a finished
# instance is never fetched again).
#   scripts/fetch-archive.sh URL_OR_PATH BYTES SHA256 CATEGORY INSTANCE DEST_DIR [FORM]
# URL_OR_PATH: http(s):// or file:// URL, or a local file path (a mirror folder). BYTES and SHA256
# may be "-" when unknown; then the archive is only checked for being a readable tar.
# DEST_DIR/rgbd-dataset/CATEGORY/INSTANCE/ receives the .pcd files, or with FORM=crop the cropped
# release's four files per frame (_crop.png, _depthcrop.png, _maskcrop.png, _loc.txt).
set -euo pipefail
src=$1 bytes=$2 sha=$3 category=$4 instance=$5 dest=$6 form=${7:-pcd}
case $form in
  pcd) patterns=('*.pcd') unit=clouds ;;
  crop) patterns=('*_crop.png' '*_depthcrop.png' '*_maskcrop.png' '*_loc.txt') unit=files ;;
  *) echo "fetch-archive: FORM must be pcd or crop, not $form" >&2; exit 2 ;;
esac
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
found=0 frames=0
for pattern in "${patterns[@]}"; do
  while IFS= read -r -d '' f; do
    name=$(basename "$f")
    [[ "$name" == "${instance}_"* ]] || continue
    mv "$f" "$staging/$name"
    found=$((found + 1))
    [[ $pattern == "${patterns[0]}" ]] && frames=$((frames + 1))
  done < <(find "$work" -type f -name "$pattern" -print0)
done
[[ $frames -gt 0 ]] || { rm -rf "$staging"; echo "fetch-archive: $tarball: no ${instance}_${patterns[0]} inside" >&2; exit 2; }
rm -rf "$target"
mv "$staging" "$target"
echo "fetch-archive: $instance: $frames frames ($found $unit)" >&2
