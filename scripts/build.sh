#!/usr/bin/env bash
# Configures and builds mrp into build/ (override with MRP_BUILD_DIR).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${MRP_BUILD_DIR:-build}
jobs=${MRP_JOBS:-$(nproc)}
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMRP_WERROR=ON
cmake --build "$build_dir" -j "$jobs"
