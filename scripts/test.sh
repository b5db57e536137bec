#!/usr/bin/env bash
# One command for the whole test suite: install the dependencies, build, run every test, then
# run the DDS-free tests again under AddressSanitizer and UndefinedBehaviorSanitizer
# (scripts/test-sanitizers.sh; MRP_SKIP_SANITIZERS=1 skips that part). Both parts run even if
# the first fails; the exit code is non-zero if either failed.
# Extra arguments go to the first ctest (e.g. -L unit, -R Sipp).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
build_dir=${MRP_BUILD_DIR:-build}
status=0
ctest --test-dir "$build_dir" --output-on-failure -j "${MRP_JOBS:-$(nproc)}" "$@" || status=$?
if [ "${MRP_SKIP_SANITIZERS:-0}" != 1 ]; then
  scripts/test-sanitizers.sh || status=$?
fi
exit "$status"
