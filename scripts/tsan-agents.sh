#!/usr/bin/env bash
# robot_agent built with ThreadSanitizer (in build-tsan/, override with MRP_TSAN_BUILD_DIR), run
# as a fleet by the plain build's mrp-run on a scenario (default scenarios/late-joiner.yaml).
# Fails on any data race report (or a failed run). Fast DDS itself is not instrumented: its
# other reports (timed mutexes TSan does not follow, lock orders in its discovery) are counted
# and listed, not failed on; docs/reliability.md says what was found. Needs build/
# (scripts/build.sh). Not part of scripts/test.sh: it takes a separate build of the agent.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${MRP_TSAN_BUILD_DIR:-build-tsan}
scenario=${1:-scenarios/late-joiner.yaml}
logs=$(mktemp -d /tmp/mrp-tsan.XXXXXX)
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMRP_SANITIZE=thread >/dev/null
cmake --build "$build_dir" -j "${MRP_JOBS:-$(nproc)}" --target robot_agent
TSAN_OPTIONS="log_path=$logs/tsan halt_on_error=0" build/runner/mrp-run "$scenario" \
  --agent-exe "$build_dir/robot_agent/robot_agent" --step-ms 400 --quiet \
  --report "$logs/run.json" --log-dir "$logs/run"
reports=$(cat "$logs"/tsan.* 2>/dev/null | grep -c '^WARNING: ThreadSanitizer' || true)
races=$(cat "$logs"/tsan.* 2>/dev/null | grep -c '^WARNING: ThreadSanitizer: data race' || true)
echo "ThreadSanitizer: $reports reports in $(ls "$logs"/tsan.* 2>/dev/null | wc -l) agents," \
     "$races data races; reports by kind and place:"
cat "$logs"/tsan.* 2>/dev/null | grep '^SUMMARY' | sed -E 's/\(pid=[0-9]+\) //; s/\(\/[^)]*\) //' |
  cut -c1-150 | sort | uniq -c || true
echo "logs in $logs"
if [ "$races" -gt 0 ]; then exit 1; fi
