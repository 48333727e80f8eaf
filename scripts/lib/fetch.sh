# Shared by the fetch scripts (sourced, not run): download or copy one archive and check it.
# fetch_checked SRC BYTES SHA256 TARBALL NAME
#   SRC: http(s):// or file:// URL, or a local path (a mirror folder). BYTES and SHA256 may be "-"
#   when unknown; then the archive is only checked for being a readable tar. NAME prefixes messages.
#   An archive already at TARBALL is not fetched again, only checked.
fetch_checked() {
  local src=$1 bytes=$2 sha=$3 tarball=$4 name=$5 got part
  mkdir -p "$(dirname "$tarball")"
  if [[ ! -s "$tarball" ]]; then
    part="$tarball.part.$$"
    trap 'rm -f "$part"' EXIT
    case "$src" in
      http://*|https://*)
        command -v curl >/dev/null || { echo "$name: curl is needed to download $src" >&2; exit 2; }
        curl -fsSL --retry 3 -o "$part" "$src" || { echo "$name: $src: download failed (set the mirror variable to a reachable mirror or folder)" >&2; exit 2; } ;;
      file://*) cp "${src#file://}" "$part" 2>/dev/null || { echo "$name: $src: not found in the mirror" >&2; exit 2; } ;;
      *) cp "$src" "$part" 2>/dev/null || { echo "$name: $src: not found in the mirror" >&2; exit 2; } ;;
    esac
    mv "$part" "$tarball"
    trap - EXIT
  fi
  if [[ "$bytes" != "-" ]]; then
    got=$(stat -c %s "$tarball")
    [[ "$got" == "$bytes" ]] || { echo "$name: $tarball: $got bytes, the manifest says $bytes (delete it and fetch again)" >&2; exit 2; }
  fi
  if [[ "$sha" != "-" ]]; then
    got=$(sha256sum "$tarball" | cut -d' ' -f1)
    [[ "$got" == "$sha" ]] || { echo "$name: $tarball: sha256 $got, the manifest says $sha (delete it and fetch again)" >&2; exit 2; }
  fi
  tar -tf "$tarball" >/dev/null 2>&1 || { echo "$name: $tarball: not a readable tar archive (delete it and fetch again)" >&2; exit 2; }
}
