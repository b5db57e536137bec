#!/usr/bin/env bash
# Multi-process benchmark of docs/benchmarks.md: N agent processes on a MovingAI map, in each
# network mode (docs/networking.md): loopback (unicast on 127.0.0.1), netns (one network
# namespace per process, multicast across a virtual LAN; root), server (the run's own Discovery
# Server), netns-server. One JSON line per run: the runner's report, the in-process reference
# cost, the wall time and the kernel's UDP datagram counters.
#   bench/run_agents_suite.sh bench/data > agents.jsonl
set -euo pipefail
bench_root=$(realpath "${1:?usage: run_agents_suite.sh MAPF_BENCHMARK_DIR}")
here=$(cd "$(dirname "$0")" && pwd)
build=${MRP_BUILD_DIR:-$here/../build}
map=${MAP:-random-32-32-10}
counts=${COUNTS:-"10 25 50 100"}
modes=${MODES:-"loopback netns server"}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
max=$(echo "$counts" | tr ' ' '\n' | sort -n | tail -1)
cat > "$work/bench.yaml" <<YAML
name: $map-random-1
map: {file: $bench_root/maps/$map.map}
scen: {file: $bench_root/scen/$map-random-1.scen, agents: $max}
step_ms: 250
YAML
# Kernel UDP counters of this network namespace (Udp: InDatagrams OutDatagrams RcvbufErrors).
udp_counters() { awk '/^Udp: [0-9]/ {print $2, $5, $6; exit}' /proc/net/snmp; }
for mode in $modes; do
  for n in $counts; do
    echo "agents suite: $mode discovery, N = $n" >&2
    case $mode in
      loopback) options=() ;;
      netns) options=(--hosts netns) ;;  # root: one network namespace per process, multicast
      server) options=(--start-discovery-server) ;;
      netns-server) options=(--hosts netns --start-discovery-server) ;;
      *) echo "unknown mode $mode" >&2; exit 2 ;;
    esac
    before=$(udp_counters)
    /usr/bin/time -f "%e" -o "$work/wall" "$build/runner/mrp-run" "$work/bench.yaml" --agents "$n" \
        --quiet --report "$work/report.json" --log-dir "$work/logs-$mode-$n" --start-timeout 240 \
        "${options[@]}" > "$work/out.txt" 2>&1 || true
    after=$(udp_counters)
    reference=$("$build/bench/mrp-bench" mapf --map "$bench_root/maps/$map.map" \
        --scen "$bench_root/scen/$map-random-1.scen" --agents "$n")
    python3 - "$work/report.json" "$mode" "$n" "$reference" "$before" "$after" "$(tail -1 "$work/wall")" <<'PY'
import json, sys
report = json.load(open(sys.argv[1]))
ref = json.loads(sys.argv[4])
keys = ["success", "failure", "robots_count", "discovery_s", "planned_s", "arrived", "collisions",
        "sum_of_costs", "planned_sum_of_costs", "makespan", "replans", "messages_sent",
        "messages_received", "rejected_samples", "planning_time_s", "agent_memory", "final_tick"]
line = {k: report.get(k) for k in keys}
line.update(discovery=sys.argv[2], N=int(sys.argv[3]), in_process_sum_of_costs=ref.get("sum_of_costs"),
            in_process_runtime_s=ref.get("runtime_s"), wall_s=float(sys.argv[7]))
hosts = report.get("test_hosts") or {}
if hosts.get("udp"):
    # Each robot host's own counters (the runner's host not included).
    udp = hosts["udp"].values()
    line["udp"] = {"in": sum(u["InDatagrams"] for u in udp), "out": sum(u["OutDatagrams"] for u in udp),
                   "rcvbuf_errors": sum(u["RcvbufErrors"] for u in udp), "scope": "robot hosts"}
else:
    b, a = [list(map(int, x.split())) for x in sys.argv[5:7]]
    line["udp"] = {"in": a[0] - b[0], "out": a[1] - b[1], "rcvbuf_errors": a[2] - b[2],
                   "scope": "this host, whole run"}
print(json.dumps(line))
PY
  done
done
