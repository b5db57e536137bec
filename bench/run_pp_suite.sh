#!/usr/bin/env bash
# Prioritized-planning suite of docs/benchmarks.md: JSON lines on stdout, progress on stderr.
#   bench/run_pp_suite.sh bench/data > pp.jsonl
set -euo pipefail
bench_root=${1:?usage: run_pp_suite.sh MAPF_BENCHMARK_DIR}
exe=${MRP_BENCH:-$(dirname "$0")/../build/bench/mrp-bench}
maps=${MAPS:-"random-32-32-10 room-32-32-4 warehouse-10-20-10-2-1"}
agents=${AGENTS:-10,50,100,200}
limit=${TIME_LIMIT:-30}
for map in $maps; do
  for s in 1 2 3 4 5; do
    scen="$bench_root/scen/$map-random-$s.scen"
    echo "pp suite: $map random-$s" >&2
    "$exe" mapf --map "$bench_root/maps/$map.map" --scen "$scen" --agents "$agents" --time-limit "$limit"
    "$exe" mapf --map "$bench_root/maps/$map.map" --scen "$scen" --agents "$agents" --time-limit "$limit" --restarts 100
    "$exe" mapf --map "$bench_root/maps/$map.map" --scen "$scen" --agents "$agents" --time-limit "$limit" --solver pp-astar
  done
done
