#!/usr/bin/env bash
# scripts/fetch-benchmarks.sh --from DIR on a made-up benchmark: it copies the listed files into
# DEST/maps and DEST/scen, keeps good files on a second run, and fails (leaving no bad file)
# when a file is missing from the source or differs from its checksum.
set -euo pipefail
fetch=${1:?usage: check_fetch_benchmarks.sh REPO_ROOT}/scripts/fetch-benchmarks.sh
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "check_fetch_benchmarks: $*" >&2; exit 1; }

mkdir -p "$work/src/nested/maps" "$work/src/other"
printf 'type octile\nheight 1\nwidth 2\nmap\n..\n' > "$work/src/nested/maps/tiny.map"
printf 'version 1\n0\ttiny.map\t2\t1\t0\t0\t1\t0\t1\n' > "$work/src/other/tiny-random-1.scen"
(cd "$work/src/nested" && sha256sum maps/tiny.map) > "$work/manifest"
(cd "$work/src/other" && sha256sum tiny-random-1.scen | sed 's|  |  scen/|') >> "$work/manifest"
export MRP_BENCH_MANIFEST=$work/manifest

"$fetch" --from "$work/src" "$work/dest" > "$work/out" || fail "a good source was refused: $(cat "$work/out")"
cmp "$work/src/nested/maps/tiny.map" "$work/dest/maps/tiny.map" || fail "maps/tiny.map not copied"
cmp "$work/src/other/tiny-random-1.scen" "$work/dest/scen/tiny-random-1.scen" || fail "scen not copied"
"$fetch" --from "$work/src" "$work/dest" > "$work/out" || fail "the second run failed: $(cat "$work/out")"
grep -q "all 2 files present" "$work/out" || fail "second run fetched again"

# A source file that differs from its checksum is refused, and not left in DEST.
echo "@" >> "$work/src/nested/maps/tiny.map"
rm "$work/dest/maps/tiny.map"
if "$fetch" --from "$work/src" "$work/dest" 2> "$work/err"; then fail "a corrupt map was accepted"; fi
grep -q "maps/tiny.map" "$work/err" || fail "the corrupt file was not named: $(cat "$work/err")"
[ ! -e "$work/dest/maps/tiny.map" ] || fail "the corrupt map was left in DEST"

# A file the source does not hold is an error too.
rm "$work/src/other/tiny-random-1.scen" "$work/dest/scen/tiny-random-1.scen"
if "$fetch" --from "$work/src" "$work/dest2" 2> "$work/err"; then fail "a missing file was accepted"; fi
grep -q "scen/tiny-random-1.scen" "$work/err" || fail "the missing file was not named"
echo "check_fetch_benchmarks: ok"
