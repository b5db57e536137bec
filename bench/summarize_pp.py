#!/usr/bin/env python3
"""Turns mrp-bench mapf JSON lines into the markdown tables of docs/benchmarks.md."""
import json
import statistics
import sys
from collections import defaultdict


def label(run):
    name = run["solver"]
    if run.get("max_restarts"):
        name += f" +restarts({run['max_restarts']})"
    if run.get("rpp"):
        name += " +rpp"
    return name


def main(path):
    runs = [json.loads(line) for line in open(path) if line.strip()]
    groups = defaultdict(list)
    for r in runs:
        groups[(r["map"].removesuffix(".map"), r["K"], label(r))].append(r)
    print("| map | K | solver | solved | runtime s (median) | runtime s (max) | sum of costs (mean, solved) | restarts (mean) |")
    print("|---|---|---|---|---|---|---|---|")
    for (m, k, solver), rs in sorted(groups.items(), key=lambda x: (x[0][0], x[0][1], x[0][2])):
        solved = [r for r in rs if r["solved"]]
        assert all(r.get("valid", True) for r in solved), "an invalid solution was reported"
        times = [r["runtime_s"] for r in rs]
        soc = f"{statistics.mean(r['sum_of_costs'] for r in solved):.0f}" if solved else "-"
        restarts = statistics.mean(r.get("restarts", 0) for r in rs)
        print(f"| {m} | {k} | {solver} | {len(solved)}/{len(rs)} | {statistics.median(times):.4f} | "
              f"{max(times):.4f} | {soc} | {restarts:.1f} |")
    # Same-run ratio of the reference planner against SIPP, on instances both solved.
    by_instance = defaultdict(dict)
    for r in runs:
        if not r.get("max_restarts") and r["solved"]:
            by_instance[(r["map"], r["scen"], r["K"])][r["solver"]] = r["runtime_s"]
    ratios = [v["pp-astar"] / v["pp-sipp"] for v in by_instance.values()
              if "pp-astar" in v and "pp-sipp" in v and v["pp-sipp"] > 0]
    if ratios:
        print()
        print(f"pp-astar / pp-sipp runtime on {len(ratios)} instances both solved: median "
              f"{statistics.median(ratios):.1f}x, min {min(ratios):.1f}x, max {max(ratios):.1f}x")


if __name__ == "__main__":
    main(sys.argv[1])
