#!/usr/bin/env python3
"""Task market over DDS (docs/benchmarks.md "Market over DDS"): for each N and M, writes
a scenario with N robots and M goal tasks at random distinct cells of one connected region of a
MovingAI map, runs it with mrp-run (one robot_agent process per robot, no faults) and prints one
JSON line per run: the runner's report "market" section (allocation cost against the in-process
market and, for M = N, the Hungarian optimum; trades, rounds, messages, time to go quiet) plus
the run's outcome.

    bench/run_market_dds.py --map bench/data/maps/random-32-32-10.map \\
        --mrp-run build/runner/mrp-run > market-dds.jsonl
"""

import argparse
import collections
import json
import pathlib
import random
import subprocess
import sys
import tempfile
import time


def free_region(map_file):
    """The largest 4-connected set of free cells of a MovingAI map, as (x, y) pairs."""
    lines = pathlib.Path(map_file).read_text().splitlines()
    rows = lines[lines.index("map") + 1:]
    free = {(x, y) for y, row in enumerate(rows) for x, ch in enumerate(row) if ch in ".GS"}
    best, seen = [], set()
    for cell in free:
        if cell in seen:
            continue
        region, queue = [], collections.deque([cell])
        seen.add(cell)
        while queue:
            x, y = queue.popleft()
            region.append((x, y))
            for n in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
                if n in free and n not in seen:
                    seen.add(n)
                    queue.append(n)
        best = max(best, region, key=len)
    return sorted(best)


def scenario_text(map_file, region, n, m, seed, step_ms):
    rng = random.Random(seed)
    cells = rng.sample(region, 2 * n + m)  # starts, parking goals and task cells all distinct
    out = ["name: market-{}-{}-{}".format(n, m, seed), "map:",
           "  file: {}".format(pathlib.Path(map_file).resolve()), "step_ms: {}".format(step_ms),
           "robots:"]
    for r in range(n):
        out.append("  - {{id: {}, start: [{}, {}], goal: [{}, {}]}}".format(
            r + 1, *cells[r], *cells[n + r]))
    out.append("tasks:")
    for t in range(m):
        out.append("  - {{id: {}, goal: [{}, {}]}}".format(t, *cells[2 * n + t]))
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--map", required=True, help="MovingAI .map file")
    ap.add_argument("--mrp-run", required=True)
    ap.add_argument("--robots", default="10,25,50")
    ap.add_argument("--tasks-per-robot", default="1,3")
    ap.add_argument("--seeds", type=int, default=1)
    ap.add_argument("--step-ms", type=int, default=250)
    ap.add_argument("--timeout", type=int, default=900, help="seconds per run")
    args = ap.parse_args()
    region = free_region(args.map)
    with tempfile.TemporaryDirectory(prefix="mrp-market-dds-") as tmp:
        work = pathlib.Path(tmp)
        for n in map(int, args.robots.split(",")):
            for k in map(int, args.tasks_per_robot.split(",")):
                for seed in range(1, args.seeds + 1):
                    m = k * n
                    scen = work / "market-{}-{}-{}.yaml".format(n, m, seed)
                    scen.write_text(scenario_text(args.map, region, n, m, seed, args.step_ms))
                    report = work / "report-{}-{}-{}.json".format(n, m, seed)
                    print("market over DDS: N = {}, M = {}, seed {}".format(n, m, seed),
                          file=sys.stderr, flush=True)
                    started = time.monotonic()
                    proc = subprocess.run(
                        [args.mrp_run, str(scen), "--quiet", "--report", str(report),
                         "--start-timeout", "300", "--log-dir", str(work / "logs-{}-{}-{}".format(
                             n, m, seed))],
                        capture_output=True, text=True, timeout=args.timeout)
                    row = {"map": pathlib.Path(args.map).stem, "robots": n, "tasks": m,
                           "seed": seed, "exit_code": proc.returncode,
                           "wall_s": round(time.monotonic() - started, 1)}
                    if report.exists():
                        r = json.loads(report.read_text())
                        row.update({key: r.get(key) for key in (
                            "success", "failure", "collisions", "tasks_done", "tasks_lost",
                            "tasks_doubled", "discovery_s", "planned_s", "makespan")})
                        row.update(r.get("market", {}))
                    else:
                        row["error"] = proc.stderr.strip()[-300:]
                    print(json.dumps(row), flush=True)


if __name__ == "__main__":
    main()
