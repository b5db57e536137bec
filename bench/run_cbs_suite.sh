#!/usr/bin/env bash
# CBS suite of docs/benchmarks.md: JSON lines on stdout, progress on stderr.
#   bench/run_cbs_suite.sh bench/data > cbs.jsonl
# For each map, scen and solver, K grows until the first unsolved run (larger K would fail too
# and each failure costs the full time limit).
set -euo pipefail
bench_root=${1:?usage: run_cbs_suite.sh MAPF_BENCHMARK_DIR}
exe=${MRP_BENCH:-$(dirname "$0")/../build/bench/mrp-bench}
maps=${MAPS:-"empty-8-8 random-32-32-10 maze-32-32-2 room-32-32-4 den312d warehouse-10-20-10-2-1"}
scens=${SCENS:-"1 2 3 4 5"}
agents=${AGENTS:-"10 20 30 40 50"}
solvers=${SOLVERS:-"cbs-all cbs-none ecbs"}
w=${W:-1.2}
limit=${TIME_LIMIT:-30}
off=${OFF:+--off $OFF}  # e.g. OFF=disjoint: an ablation of cbs-all
for map in $maps; do
  for s in $scens; do
    scen="$bench_root/scen/$map-random-$s.scen"
    available=$(($(wc -l < "$scen") - 1))  # first line is "version 1"
    for solver in $solvers; do
      for k in $agents; do
        if ((k > available)); then break; fi
        echo "cbs suite: $map random-$s $solver K=$k" >&2
        line=$("$exe" cbs --map "$bench_root/maps/$map.map" --scen "$scen" --agents "$k" \
          --solver "$solver" --w "$w" --time-limit "$limit" $off) || { echo "$line"; exit 1; }
        echo "$line"
        case "$line" in
          *'"solved":true'*) ;;
          *) break ;;
        esac
      done
    done
  done
done
