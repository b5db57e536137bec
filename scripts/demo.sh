#!/usr/bin/env bash
# One command for a new user: install the dependencies, build, and run the demo scenario.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
build_dir=${MRP_BUILD_DIR:-build}
mkdir -p out
# 20 robot_agent processes coordinate over DDS; the runner checks their executed trajectories.
"$build_dir"/runner/mrp-run scenarios/warehouse-demo.yaml \
  --report out/demo-report.json --svg out/demo.svg --log-dir out/demo-logs
