#!/usr/bin/env bash
# Multi-process benchmark of docs/benchmarks.md: N agent processes on a MovingAI map, default
# discovery and the Fast DDS Discovery Server. One JSON line per run (the runner's report plus
# the in-process reference cost).
#   bench/run_agents_suite.sh bench/data > agents.jsonl
set -euo pipefail
bench_root=$(realpath "${1:?usage: run_agents_suite.sh MAPF_BENCHMARK_DIR}")
here=$(cd "$(dirname "$0")" && pwd)
build=${MRP_BUILD_DIR:-$here/../build}
map=${MAP:-random-32-32-10}
counts=${COUNTS:-"10 25 50 100"}
modes=${MODES:-"simple server"}
work=$(mktemp -d)
trap 'rm -rf "$work"; [ -n "${server_pid:-}" ] && kill "$server_pid" 2>/dev/null || true' EXIT
max=$(echo "$counts" | tr ' ' '\n' | sort -n | tail -1)
cat > "$work/bench.yaml" <<YAML
name: $map-random-1
map: {file: $bench_root/maps/$map.map}
scen: {file: $bench_root/scen/$map-random-1.scen, agents: $max}
step_ms: 250
YAML
for mode in $modes; do
  for n in $counts; do
    echo "agents suite: $mode discovery, N = $n" >&2
    if [ "$mode" = server ]; then
      ls /dev/shm | sort > "$work/shm-before"
      fast-discovery-server -i 0 -l 127.0.0.1 -p 11811 > "$work/server.log" 2>&1 &
      server_pid=$!
      sleep 1
      export ROS_DISCOVERY_SERVER=127.0.0.1:11811
    fi
    "$build/runner/mrp-run" "$work/bench.yaml" --agents "$n" --quiet --report "$work/report.json" \
        --log-dir "$work/logs-$mode-$n" --start-timeout 240 > "$work/out.txt" 2>&1 || true
    reference=$("$build/bench/mrp-bench" mapf --map "$bench_root/maps/$map.map" \
        --scen "$bench_root/scen/$map-random-1.scen" --agents "$n")
    python3 - "$work/report.json" "$mode" "$n" "$reference" <<'PY'
import json, sys
report = json.load(open(sys.argv[1]))
ref = json.loads(sys.argv[4])
keys = ["success", "failure", "robots_count", "discovery_s", "planned_s", "arrived", "collisions",
        "sum_of_costs", "planned_sum_of_costs", "makespan", "replans", "messages_sent",
        "messages_received", "rejected_samples", "planning_time_s", "agent_memory", "final_tick"]
line = {k: report.get(k) for k in keys}
line.update(discovery=sys.argv[2], N=int(sys.argv[3]), in_process_sum_of_costs=ref.get("sum_of_costs"),
            in_process_runtime_s=ref.get("runtime_s"))
print(json.dumps(line))
PY
    if [ "$mode" = server ]; then
      kill "$server_pid"; wait "$server_pid" 2>/dev/null || true; server_pid=
      unset ROS_DISCOVERY_SERVER
      # The server uses Fast DDS's default transports, shared memory included: drop its files.
      comm -13 "$work/shm-before" <(ls /dev/shm | sort) | sed 's|^|/dev/shm/|' | xargs -r rm -f
    fi
  done
done
