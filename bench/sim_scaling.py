#!/usr/bin/env python3
"""How the fleet's protocol grows with N: mrp-sim on one scenario for several fleet sizes.

For each N it runs `mrp-sim SCENARIO --agents N` (plus any extra mrp-sim flags) and prints, from
the JSON report: the outcome (arrived, collisions, sum of costs against the planned one), the
convergence before GO (virtual seconds until every plan was acknowledged, plans each robot
published before the start, replans), the traffic (samples sent and delivered per robot, by
topic) and the cost (planning CPU time per robot, the process's user time and peak memory).

  bench/sim_scaling.py --mrp-sim build/runner/mrp-sim scenarios/berlin-1000.yaml \
      --sizes 10,100,1000 --out-dir /tmp/scaling [--reuse] [-- --loss 0.1 ...]

Reports are kept in --out-dir as n<N>.json (with n<N>.time for user time and memory); --reuse
reads a kept report instead of running again. The summary goes to stdout as a table and to
--out-dir/summary.json.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys


def run(args, n, extra):
    report = os.path.join(args.out_dir, f"n{n}.json")
    timing = os.path.join(args.out_dir, f"n{n}.time")
    if not (args.reuse and os.path.exists(report) and os.path.exists(timing)):
        cmd = ["/usr/bin/time", "-o", timing, "-f", "%U %M", args.mrp_sim, args.scenario,
               "--agents", str(n), "--quiet", "--report", report] + extra
        print("running", " ".join(cmd[5:]), file=sys.stderr, flush=True)
        proc = subprocess.run(cmd, stdout=subprocess.DEVNULL)
        if proc.returncode not in (0, 1):
            sys.exit(f"mrp-sim exited with {proc.returncode} for N = {n}")
    with open(report) as f:
        rep = json.load(f)
    with open(timing) as f:
        user_s, max_kb = f.read().split()[-2:]
    return rep, float(user_s), int(max_kb)


def summarize(n, rep, user_s, max_kb):
    robots = rep["robots"]
    plans = [r["plans_before_start"] for r in robots]
    return {
        "n": n,
        "arrived": rep["arrived"],
        "collisions": rep["collisions"],
        "success": rep["success"],
        "sum_of_costs": rep["sum_of_costs"],
        "planned_sum_of_costs": rep["planned_sum_of_costs"],
        "makespan": rep["makespan"],
        "acknowledged_after_s": rep["planned_s"],
        "plans_before_start_mean": statistics.mean(plans),
        "plans_before_start_max": max(plans),
        "replans_mean": statistics.mean(r["replans"] for r in robots),
        "samples_per_robot": rep["messages_sent"] / n,
        "deliveries_per_robot": rep["deliveries"] / n,
        "by_topic_per_robot": {k: v / n for k, v in rep["messages_by_topic"].items()},
        "transmissions_lost": rep["transmissions_lost"],
        "planning_s_per_robot": rep["planning_time_s"] / n,
        "user_s": user_s,
        "max_rss_mb": max_kb / 1024,
    }


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("scenario")
    p.add_argument("--mrp-sim", default="build/runner/mrp-sim")
    p.add_argument("--sizes", default="10,100,1000")
    p.add_argument("--out-dir", required=True)
    p.add_argument("--reuse", action="store_true")
    p.add_argument("extra", nargs="*", help="flags passed to mrp-sim (after --)")
    args = p.parse_args()
    os.makedirs(args.out_dir, exist_ok=True)
    rows = [summarize(n, *run(args, n, args.extra)) for n in map(int, args.sizes.split(","))]
    with open(os.path.join(args.out_dir, "summary.json"), "w") as f:
        json.dump(rows, f, indent=1)
    print("| N | arrived | collisions | SoC (planned) | acked after (virtual s) | plans/robot "
          "before GO (max) | samples/robot | deliveries/robot | planning s/robot | user s | "
          "RSS MB |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['n']} | {r['arrived']} | {r['collisions']} | {r['sum_of_costs']} "
              f"({r['planned_sum_of_costs']}) | {r['acknowledged_after_s']:.2f} | "
              f"{r['plans_before_start_mean']:.1f} ({r['plans_before_start_max']}) | "
              f"{r['samples_per_robot']:.0f} | {r['deliveries_per_robot']:.0f} | "
              f"{r['planning_s_per_robot']:.4f} | {r['user_s']:.1f} | {r['max_rss_mb']:.0f} |")


if __name__ == "__main__":
    main()
