#!/usr/bin/env bash
# The DDS-free tests (ctest labels unit and sim) built and run under AddressSanitizer (with
# LeakSanitizer) and UndefinedBehaviorSanitizer, in build-asan/ (override with
# MRP_ASAN_BUILD_DIR). Only the target mrp_unit_tests is built: mrp::common and the tests, no
# DDS code. Any sanitizer report fails its test. scripts/test.sh runs this after the main suite.
# Extra arguments go to ctest (e.g. -R Cbs, or -E to leave out a slow test).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${MRP_ASAN_BUILD_DIR:-build-asan}
jobs=${MRP_JOBS:-$(nproc)}
# Set before the build too: gtest_discover_tests runs each test executable after linking it.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1:check_initialization_order=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMRP_WERROR=ON \
  -DMRP_SANITIZE=address,undefined
cmake --build "$build_dir" -j "$jobs" --target mrp_unit_tests
# Two long randomized oracle checks are left out (the plain build runs them): sanitized, the
# CBS-against-joint-A* one alone took about 15 minutes on 2 cores; faster tests cover the same
# code under the sanitizers.
slow='^(Cbs\.MatchesJointAStarOnRandomTinyInstances|LacamStar\.ImprovesTheFirstSolution)$'
ctest --test-dir "$build_dir" --output-on-failure -j "$jobs" -L '^(unit|sim)$' -E "$slow" \
  --no-tests=error "$@"
