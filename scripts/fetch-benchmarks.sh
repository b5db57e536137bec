#!/usr/bin/env bash
# Fetches the MovingAI MAPF benchmark files that docs/benchmarks.md uses (Stern et al., SoCS
# 2019, https://movingai.com/benchmarks/mapf/): 11 maps and their 25 "random" and 25 "even"
# scenarios each, as listed with their sha256 in scripts/mapf-benchmarks.sha256.
#
#   scripts/fetch-benchmarks.sh [DEST]              download the three zip files of the site
#   scripts/fetch-benchmarks.sh --from DIR [DEST]   copy from a local copy instead (DIR holds the
#                                                   files anywhere below it, e.g. DIR/maps/*.map)
#
# DEST (default bench/data, which git ignores) gets DEST/maps/*.map and DEST/scen/*.scen, the
# layout the bench/ scripts take. Files already there with the right checksum are kept; every
# file is checked against its checksum, and the script fails, naming the files, if one is
# missing or differs. MRP_BENCH_MANIFEST overrides the list (for the script's own test).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
manifest=${MRP_BENCH_MANIFEST:-$here/mapf-benchmarks.sha256}
from=""
if [ "${1:-}" = "--from" ]; then
  from=${2:?usage: fetch-benchmarks.sh [--from DIR] [DEST]}
  [ -d "$from" ] || { echo "fetch-benchmarks: $from: no such directory" >&2; exit 2; }
  shift 2
fi
dest=${1:-$(dirname "$here")/bench/data}
base_url=${MRP_BENCH_URL:-https://movingai.com/benchmarks/mapf}
zips=(mapf-map.zip mapf-scen-random.zip mapf-scen-even.zip)
mkdir -p "$dest"
manifest=$(realpath "$manifest")
cd "$dest"

# The listed files that are missing here or differ from their checksum.
needed() {
  { sha256sum --check "$manifest" 2> /dev/null || true; } | sed -n 's/: FAILED.*$//p'
}

missing=$(needed)
if [ -z "$missing" ]; then
  echo "fetch-benchmarks: all $(wc -l < "$manifest") files present in $dest"
  exit 0
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if [ -n "$from" ]; then
  source_dir=$(realpath "$from")
else
  source_dir=$work/unpacked
  mkdir -p "$source_dir"
  for zip in "${zips[@]}"; do
    echo "fetch-benchmarks: downloading $base_url/$zip"
    if command -v curl > /dev/null; then
      curl -fsSL -o "$work/$zip" "$base_url/$zip"
    elif command -v wget > /dev/null; then
      wget -q -O "$work/$zip" "$base_url/$zip"
    else
      python3 -c 'import sys, urllib.request; urllib.request.urlretrieve(sys.argv[1], sys.argv[2])' \
        "$base_url/$zip" "$work/$zip"
    fi
    python3 -m zipfile -e "$work/$zip" "$source_dir"
  done
fi

# Each needed file, found by name anywhere below the source (the zips nest them in folders).
declare -A found
while IFS= read -r file; do
  name=${file##*/}
  [ -n "${found[$name]:-}" ] || found[$name]=$file
done < <(find "$source_dir" -type f \( -name '*.map' -o -name '*.scen' \))
declare -A made
for rel in $missing; do
  src=${found[${rel##*/}]:-}
  [ -n "$src" ] || continue
  dir=${rel%/*}
  [ -n "${made[$dir]:-}" ] || { mkdir -p "$dir"; made[$dir]=1; }
  cp "$src" "$rel"
done

bad=$(needed)
if [ -n "$bad" ]; then
  echo "fetch-benchmarks: missing, or not matching $manifest, in $dest:" >&2
  for rel in $bad; do
    echo "  $rel" >&2
    rm -f "$rel"
  done
  exit 1
fi
echo "fetch-benchmarks: $(wc -l < "$manifest") files in $dest, checksums verified"
