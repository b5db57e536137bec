#!/usr/bin/env bash
# One command for the whole test suite: install the dependencies, build, run every test.
# Extra arguments go to ctest (e.g. -L unit, -R Sipp).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
build_dir=${MRP_BUILD_DIR:-build}
ctest --test-dir "$build_dir" --output-on-failure -j "${MRP_JOBS:-$(nproc)}" "$@"
