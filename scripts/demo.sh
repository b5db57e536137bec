#!/usr/bin/env bash
# One command for a new user: install the dependencies, build, and run the demo scenario.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
build_dir=${MRP_BUILD_DIR:-build}
mkdir -p out
"$build_dir"/runner/mrp-plan scenarios/warehouse-demo.yaml \
  --report out/demo-report.json --svg out/demo.svg
