#!/usr/bin/env python3
"""Exploration by the robots' own protocol for several team sizes, DGM against its baseline.

For each N and each of two scenarios (Distributed Greedy Mapping, and the same robots sharing
the map but not their targets) it runs `mrp-sim SCENARIO --agents N` (or `mrp-run`, real
processes over DDS, with --processes) and prints, from the JSON report: whether every map is
true and complete, the exploration tick, the makespan, the sum of costs, the cells seen by
several robots, repeated visits, observation deltas and their bytes, and collisions.

  bench/explore_scaling.py --tool build/runner/mrp-sim --sizes 1,2,4,8 \\
      scenarios/explore-room-32.yaml scenarios/explore-room-32-uncoordinated.yaml
  bench/explore_scaling.py --tool build/runner/mrp-run --processes --sizes 4 \\
      scenarios/explore-room-32.yaml scenarios/explore-room-32-uncoordinated.yaml

Exit status 1 if a run failed (a wrong or incomplete map, a collision, a robot not home).
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--tool", required=True, help="mrp-sim, or mrp-run with --processes")
    ap.add_argument("--processes", action="store_true", help="the tool is mrp-run")
    ap.add_argument("--sizes", default="1,2,4,8", help="team sizes N, comma separated")
    ap.add_argument("scenarios", nargs="+", help="exploration scenarios (the first N robots)")
    args = ap.parse_args()
    out = tempfile.mkdtemp(prefix="mrp-explore-")
    keys = ["explored_tick", "makespan", "sum_of_costs", "cells_seen_by_several",
            "repeated_visits", "observations", "observation_bytes", "collisions"]
    print("| N | scenario | ok | " + " | ".join(keys) + " |")
    print("|---" * (len(keys) + 3) + "|")
    failed = 0
    for n in [int(x) for x in args.sizes.split(",")]:
        for scenario in args.scenarios:
            report = os.path.join(out, f"{os.path.basename(scenario)}-{n}.json")
            cmd = [args.tool, scenario, "--agents", str(n), "--quiet", "--report", report]
            code = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode
            if not os.path.exists(report):
                print(f"| {n} | {scenario} | no report (exit {code}) |")
                failed += 1
                continue
            r = json.load(open(report))
            e = r.get("exploration", {})
            row = {**e, "makespan": r["makespan"], "sum_of_costs": r["sum_of_costs"],
                   "collisions": r["collisions"]}
            ok = r["success"] and code == 0
            failed += 0 if ok else 1
            name = os.path.splitext(os.path.basename(scenario))[0]
            print(f"| {n} | {name} | {'yes' if ok else 'NO'} | " +
                  " | ".join(str(row.get(k, "")) for k in keys) + " |", flush=True)
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
